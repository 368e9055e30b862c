// The URDF kinematics for Python: load a URDF (ModelLoadError → owcomm.ModelLoadError with file
// and line), the whole-body CoM, its Jacobian and the CoM state of a floating-base pose.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "ow/estimator/kinematics/kinematics.hpp"
#include "ow/estimator/kinematics/urdf_loader.hpp"

namespace ow::python {
namespace {

/// A model and its workspace: the C++ functions take both.
class Kinematics {
 public:
  explicit Kinematics(std::shared_ptr<const RobotModel> model)
      : model_(std::move(model)), data_(*model_) {}

  Eigen::Vector3d com(const HomogeneousTransformation& W_T_B, const Eigen::VectorXd& q) {
    checkSize(q, "q");
    return centerOfMass(*model_, data_, W_T_B, q);
  }
  Eigen::MatrixXd jacobian(const HomogeneousTransformation& W_T_B, const Eigen::VectorXd& q) {
    checkSize(q, "q");
    return comJacobian(*model_, data_, W_T_B, q);
  }
  py::tuple comState(const HomogeneousTransformation& W_T_B, const CartesianVelocity& base_velocity,
                     const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
    checkSize(q, "q");
    checkSize(qdot, "qdot");
    computeComState(*model_, data_, W_T_B, base_velocity, q, qdot);
    return py::make_tuple(HomogeneousTransformation(data_.W_T_M),
                          CartesianVelocity(data_.W_twist_M));
  }
  const std::shared_ptr<const RobotModel>& model() const { return model_; }

 private:
  void checkSize(const Eigen::VectorXd& v, const char* name) const {
    if (v.size() != model_->nq()) {
      throw py::value_error(std::string(name) + ": expected " + std::to_string(model_->nq()) +
                            " joint values (the model's nq), got " + std::to_string(v.size()));
    }
  }
  std::shared_ptr<const RobotModel> model_;
  KinematicsData data_;
};

void bindModel(py::module_& m) {
  py::class_<RobotModel, std::shared_ptr<RobotModel>>(m, "RobotModel",
                                                      "A URDF's kinematic tree (robot_model.hpp)")
      .def_readonly("name", &RobotModel::name)
      .def_readonly("source", &RobotModel::source)
      .def_readonly("total_mass", &RobotModel::total_mass)
      .def_property_readonly("nq", &RobotModel::nq)
      .def_property_readonly("joint_names", &RobotModel::jointNames)
      .def_property_readonly("link_names",
                             [](const RobotModel& r) {
                               std::vector<std::string> names;
                               for (const Link& l : r.links) names.push_back(l.name);
                               return names;
                             })
      .def_readonly("notes", &RobotModel::notes)
      .def("__repr__", [](const RobotModel& r) {
        return "RobotModel('" + r.name + "', nq=" + std::to_string(r.nq()) +
               ", mass=" + std::to_string(r.total_mass) + " kg)";
      });
  m.def(
      "load_urdf",
      [](const std::string& path) { return std::make_shared<RobotModel>(loadUrdfFile(path)); },
      py::arg("path"), "URDF file → RobotModel; ModelLoadError names the file and line");
  m.def(
      "load_urdf_string",
      [](const std::string& xml, const std::string& source) {
        return std::make_shared<RobotModel>(loadUrdfString(xml, source));
      },
      py::arg("xml"), py::arg("source_name") = "<string>");
}

}  // namespace

void bindKinematics(py::module_& m) {
  // what() reads "FILE:LINE: what was expected"
  py::register_exception<ModelLoadError>(m, "ModelLoadError", PyExc_ValueError);
  bindModel(m);
  py::class_<Kinematics>(m, "Kinematics", "Forward kinematics and CoM of a RobotModel")
      .def(py::init<std::shared_ptr<const RobotModel>>(), py::arg("model"))
      .def_property_readonly("model", &Kinematics::model)
      .def("com", &Kinematics::com, py::arg("W_T_B"), py::arg("q"), "whole-body CoM in W (m)")
      .def("com_jacobian", &Kinematics::jacobian, py::arg("W_T_B"), py::arg("q"),
           "∂c/∂q (3 × nq) at fixed base")
      .def("com_state", &Kinematics::comState, py::arg("W_T_B"), py::arg("base_velocity"),
           py::arg("q"), py::arg("qdot"), "(W_T_M (4×4), W_v_M [ċ; ω] (6))");
}

}  // namespace ow::python
