// The robot pipeline for Python: encoders, IMU and ankle F/T in → contacts, base pose, the CoMM
// inputs and both CoMMs' estimates out (robot_pipeline.hpp, docs/robot.md). Joint vectors follow
// the joint order given at construction (the URDF's movable joints by default).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings.hpp"
#include "ow/robot/robot_pipeline.hpp"

namespace ow::python {
namespace {

using ImuVector = Eigen::Matrix<double, 10, 1>;
using WrenchPair = Eigen::Matrix<double, 2, 6, Eigen::RowMajor>;

void bindDescription(py::module_& m) {
  py::class_<FootDescription>(m, "FootDescription", "One foot: link, sole rectangle, F/T origin")
      .def(py::init(&configFromKwargs<FootDescription>))
      .def_readwrite("link", &FootDescription::link)
      .def_readwrite("x_min", &FootDescription::x_min)
      .def_readwrite("x_max", &FootDescription::x_max)
      .def_readwrite("y_min", &FootDescription::y_min)
      .def_readwrite("y_max", &FootDescription::y_max)
      .def_readwrite("z", &FootDescription::z)
      .def_readwrite("F_p_S", &FootDescription::F_p_S);
  py::class_<RobotDescription>(m, "RobotDescription",
                               "What the robot side needs beyond the URDF (default: the humanoid)")
      .def(py::init(&configFromKwargs<RobotDescription>))
      .def_readwrite("feet", &RobotDescription::feet)
      .def_readwrite("imu_link", &RobotDescription::imu_link)
      .def_readwrite("wrench_range", &RobotDescription::wrench_range);
  py::enum_<BaseOrientationSource>(m, "BaseOrientationSource")
      .value("stance_foot", BaseOrientationSource::kStanceFoot)
      .value("imu", BaseOrientationSource::kImu)
      .value("fused", BaseOrientationSource::kFused);
  py::class_<ContactConfig>(m, "ContactConfig")
      .def(py::init(&configFromKwargs<ContactConfig>))
      .def_readwrite("stance_load_threshold", &ContactConfig::stance_load_threshold)
      .def_readwrite("cop_edge_margin", &ContactConfig::cop_edge_margin)
      .def_readwrite("sole_compliance", &ContactConfig::sole_compliance)
      .def_readwrite("sole_time_constant", &ContactConfig::sole_time_constant);
  py::class_<ComOffsetConfig>(m, "ComOffsetConfig")
      .def(py::init(&configFromKwargs<ComOffsetConfig>))
      .def_readwrite("enabled", &ComOffsetConfig::enabled)
      .def_readwrite("initial_stddev", &ComOffsetConfig::initial_stddev)
      .def_readwrite("random_walk", &ComOffsetConfig::random_walk)
      .def_readwrite("observation_time_constant", &ComOffsetConfig::observation_time_constant)
      .def_readwrite("observation_stddev", &ComOffsetConfig::observation_stddev)
      .def_readwrite("quasi_static_speed", &ComOffsetConfig::quasi_static_speed)
      .def_readwrite("max_offset", &ComOffsetConfig::max_offset)
      .def_readwrite("gate_probability", &ComOffsetConfig::gate_probability)
      .def_readwrite("hold_time", &ComOffsetConfig::hold_time)
      .def_readwrite("load_tolerance", &ComOffsetConfig::load_tolerance);
  py::class_<RobotPipelineConfig>(m, "RobotPipelineConfig")
      .def(py::init(&configFromKwargs<RobotPipelineConfig>))
      .def_readwrite("base_orientation", &RobotPipelineConfig::base_orientation)
      .def_readwrite("contacts", &RobotPipelineConfig::contacts)
      .def_readwrite("comm", &RobotPipelineConfig::comm)
      .def_readwrite("joint_angle_variance", &RobotPipelineConfig::joint_angle_variance)
      .def_readwrite("joint_velocity_variance", &RobotPipelineConfig::joint_velocity_variance)
      .def_readwrite("joint_limit_margin", &RobotPipelineConfig::joint_limit_margin)
      .def_readwrite("level_floor", &RobotPipelineConfig::level_floor)
      .def_readwrite("com_offset", &RobotPipelineConfig::com_offset);
}

/// One tick's output, copied out with both estimates (the C++ output points into the pipeline).
struct RobotTick {
  RobotOutput out;
  ComEstimate real, commanded;
};

void bindOutput(py::module_& m) {
  py::class_<FootState>(m, "FootState")
      .def_readonly("load", &FootState::load)
      .def_readonly("weight", &FootState::weight)
      .def_readonly("loaded", &FootState::loaded)
      .def_readonly("flat", &FootState::flat)
      .def_readonly("F_p_cop", &FootState::F_p_cop)
      .def_readonly("W_p_cop", &FootState::W_p_cop)
      .def_readonly("F_tilt", &FootState::F_tilt);
  const auto field = [](auto member) {
    return [member](const RobotTick& t) { return t.out.*member; };
  };
  py::class_<RobotTick>(m, "RobotOutput", "One pipeline tick (W frame)")
      .def_property_readonly("stamp", field(&RobotOutput::stamp))
      .def_property_readonly("status", field(&RobotOutput::status))
      .def_property_readonly("feet", field(&RobotOutput::feet))
      .def_property_readonly("stance_foot", field(&RobotOutput::stance_foot))
      .def_property_readonly("stance_foot_flat", field(&RobotOutput::stance_foot_flat))
      .def_property_readonly("W_T_B", field(&RobotOutput::W_T_B))
      .def_property_readonly("W_v_B", field(&RobotOutput::W_v_B))
      .def_property_readonly("W_T_M", field(&RobotOutput::W_T_M))
      .def_property_readonly("W_v_M", field(&RobotOutput::W_v_M))
      .def_property_readonly("kinematic_covariance", field(&RobotOutput::kinematic_covariance))
      .def_property_readonly("W_r_IM", field(&RobotOutput::W_r_IM))
      .def_property_readonly("com_offset", field(&RobotOutput::com_offset))
      .def_property_readonly("com_offset_covariance", field(&RobotOutput::com_offset_covariance))
      .def_property_readonly("zmp", field(&RobotOutput::zmp))
      .def_property_readonly("W_T_Mc", field(&RobotOutput::W_T_Mc))
      .def_property_readonly("W_v_Mc", field(&RobotOutput::W_v_Mc))
      .def_readonly("real", &RobotTick::real)
      .def_readonly("commanded", &RobotTick::commanded)
      .def_property_readonly("real_status", field(&RobotOutput::real_status))
      .def_property_readonly("commanded_status", field(&RobotOutput::commanded_status));
}

/// The model, its workspace and a reused input: one Python object owns all three.
class PyRobotPipeline {
 public:
  PyRobotPipeline(std::shared_ptr<const RobotModel> robot,
                  std::optional<std::vector<std::string>> joint_names,
                  const RobotDescription& description, const RobotPipelineConfig& config)
      : model_(robot, description, joint_names ? *joint_names : robot->jointNames(), config),
        pipeline_(model_),
        in_(model_.makeInput()) {}

  RobotTick update(double stamp, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                   const ImuVector& imu, const WrenchPair& ankle_wrench,
                   const std::optional<Eigen::VectorXd>& q_cmd,
                   const std::optional<Eigen::VectorXd>& dq_cmd) {
    in_.stamp = stamp;
    assign(in_.q, q, "q");
    assign(in_.dq, dq, "dq");
    assign(in_.q_cmd, q_cmd ? *q_cmd : q, "q_cmd");
    assign(in_.dq_cmd, dq_cmd ? *dq_cmd : dq, "dq_cmd");
    in_.imu = ImuSensor::fromVector(imu);
    for (int i = 0; i < 2; ++i) in_.ankle_wrench[static_cast<std::size_t>(i)] = ankle_wrench.row(i);
    const RobotOutput& o = pipeline_.update(in_);
    RobotTick t{o, *o.real, *o.commanded};
    t.out.real = t.out.commanded = nullptr;
    return t;
  }
  void setFootPoses(const Eigen::Vector3d& p_l, const Eigen::Matrix3d& R_l,
                    const Eigen::Vector3d& p_r, const Eigen::Matrix3d& R_r) {
    pipeline_.setFootPoses(p_l, R_l, p_r, R_r);
  }
  const std::vector<std::string>& jointNames() const { return model_.jointNames(); }

 private:
  void assign(Eigen::VectorXd& to, const Eigen::VectorXd& from, const char* name) const {
    if (from.size() != to.size()) {
      throw py::value_error(std::string(name) + ": expected " + std::to_string(to.size()) +
                            " values (joint_names' order), got " + std::to_string(from.size()));
    }
    to = from;
  }
  RobotPipelineModel model_;
  RobotPipeline pipeline_;
  RobotInput in_;
};

}  // namespace

void bindRobot(py::module_& m) {
  bindFlags<RobotFlag>(m, "RobotFlag", &toString);
  bindStatus<RobotStatus, RobotFlag>(m, "RobotStatus", &describe);
  bindDescription(m);
  bindOutput(m);
  py::class_<PyRobotPipeline>(m, "RobotPipeline",
                              "Encoders, IMU, ankle F/T → contacts, base pose and both CoMMs")
      .def(py::init<std::shared_ptr<const RobotModel>, std::optional<std::vector<std::string>>,
                    const RobotDescription&, const RobotPipelineConfig&>(),
           py::arg("model"), py::arg("joint_names") = py::none(),
           py::arg("description") = RobotDescription{}, py::arg("config") = RobotPipelineConfig{})
      .def_property_readonly("joint_names", &PyRobotPipeline::jointNames)
      .def("set_foot_poses", &PyRobotPipeline::setFootPoses, py::arg("W_p_left"),
           py::arg("W_R_left"), py::arg("W_p_right"), py::arg("W_R_right"))
      .def("update", &PyRobotPipeline::update, py::arg("stamp"), py::arg("q"), py::arg("dq"),
           py::arg("imu"), py::arg("ankle_wrench"), py::arg("q_cmd") = py::none(),
           py::arg("dq_cmd") = py::none(),
           "one tick: joints (rad, rad/s), IMU [f; w, x, y, z; ω] (10), ankle wrenches (2 × 6: "
           "left, right [f; τ] in S), the commanded joints (default: the measured ones)");
}

}  // namespace ow::python
