// owcomm._owcomm: the robot side (CoMM, kinematics, the robot pipeline), the LIPM tools and the
// MuJoCo harness for Python (docs/python.md). The package's __init__.py wraps it.
#include "bindings.hpp"

PYBIND11_MODULE(_owcomm, m) {
  m.doc() = "OpenWalker CoMM: CoM/DCM estimation, kinematics, LIPM tools and the MuJoCo harness";
  ow::python::bindEstimator(m);
  ow::python::bindKinematics(m);
  ow::python::bindRobot(m);
  ow::python::bindLipm(m);
  ow::python::bindHarness(m);
}
