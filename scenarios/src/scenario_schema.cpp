// The scenario schema: one table per section (schema_table.hpp), the few structured readers
// (pushes, faults, expect, initial.joints, model_mismatch.link_mass_scale, M_q_I), readScenario()
// with the cross-field checks, and the docs' rendering of the same tables.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "ow/scenarios/metrics.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "ow/scenarios/scenario_schema.hpp"
#include "schema_table.hpp"

namespace ow::scenarios {

using Node = YAML::Node;

namespace {

/// The identity accessor: a section whose keys set fields of the enclosing target.
constexpr auto self = [](auto& target) -> auto& {
  return target;
};

std::string vectorText(const Eigen::Vector3d& v) {
  return "[" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) + "]";
}

// ---------------------------------------------------------------------------------------------
// initial, controller

void readJoints(Reader& r, const Node& node, const std::string& path, InitialPosture& init) {
  const Range range = Range::closed(-2.0 * std::numbers::pi, 2.0 * std::numbers::pi);
  r.forEach(node, path, {}, [&](const std::string& joint, const Node& v, const std::string& p) {
    init.joints[joint] = r.number(v, p, range);
  });
}

const Table<InitialPosture>& initialTable() {
  static const Table<InitialPosture> t = [] {
    Table<InitialPosture> t;
    t.text("keyframe", &InitialPosture::keyframe, "an MJCF keyframe (checked by the harness)")
        .defaultText("the robot's `keyframe`")
        .custom("joints", "map joint name → number", "rad", "`{}`",
                Range::closed(-2.0 * std::numbers::pi, 2.0 * std::numbers::pi).interval(),
                "joint angles set on top of the keyframe (joints checked by the harness)",
                readJoints);
    return t;
  }();
  return t;
}

/// PD gains {kp, kd} of one limb group: the two ControllerConfig members `kp` and `kd`.
template <class Kp, class Kd>
Table<ow::sim::ControllerConfig> gainsTable(Kp kp, Kd kd) {
  Table<ow::sim::ControllerConfig> t;
  t.number("kp", kp, Range::closed(0.0, 1e5), "N·m/rad", "stiffness")
      .number("kd", kd, Range::closed(0.0, 1e4), "N·m·s/rad", "damping");
  return t;
}

const Table<ScenarioSpec>& controllerTable() {
  using C = ow::sim::ControllerConfig;
  const auto c = [](auto m) { return member(&ScenarioSpec::controller, m); };
  static const Table<ScenarioSpec> t = [&] {
    Table<ScenarioSpec> t;
    t.choice("dcm_source", &ScenarioSpec::dcm_source,
             std::vector<std::pair<std::string, DcmSource>>{{"true", DcmSource::kTrue},
                                                            {"estimated", DcmSource::kEstimated},
                                                            {"raw", DcmSource::kRaw}},
             "the DCM fed to the balancer: ground truth, the CoMM estimate, or raw kinematics")
        .number("dcm_gain", c(&C::dcm_gain), Range::closed(0.0, 100.0), "1/s",
                "DCM feedback ξ̇ = −k (ξ − ξ_ref); 0 = posture PD only")
        .number("hip_gain", c(&C::hip_gain), Range::closed(0.0, 10.0), "1",
                "torso pitch torque per N·m of CoP demand beyond the feet; 0 = ankle strategy only")
        .number("cop_margin", c(&C::cop_margin), Range::closed(0.0, 0.05), "m",
                "the desired CoP is kept this far inside the feet's rectangle")
        .number("velocity_cutoff_hz", c(&C::velocity_cutoff_hz), Range::openClosed(0.0, 1e4), "Hz",
                "low-pass on the encoder velocities of the D terms")
        .section("legs", member(&ScenarioSpec::controller), gainsTable(&C::leg_kp, &C::leg_kd),
                 "PD gains of the hip, knee and torso joints", true)
        .section("ankles", member(&ScenarioSpec::controller),
                 gainsTable(&C::ankle_kp, &C::ankle_kd), "PD gains of the ankle joints", true)
        .section("arms", member(&ScenarioSpec::controller), gainsTable(&C::arm_kp, &C::arm_kd),
                 "PD gains of the shoulder and elbow joints", true);
    return t;
  }();
  return t;
}

// ---------------------------------------------------------------------------------------------
// pushes

/// A push while it is read: force_n and impulse_ns are kept apart until the duration is known.
struct PushRead {
  Push push;
  std::optional<Eigen::Vector3d> force, impulse;
  std::string second_path;  // the later of force_n / impulse_ns, where a conflict is reported
};

const Table<PushRead>& pushTable() {
  const auto push = [](auto m) { return member(&PushRead::push, m); };
  const Range force = Range::closed(-1e5, 1e5), impulse = Range::closed(-1e4, 1e4);
  static const Table<PushRead> t = [&] {
    Table<PushRead> t;
    t.text("body", push(&Push::body), "an MJCF body (`pelvis`, `torso`, …; checked by the harness)")
        .vector3("point", push(&Push::point), Range::closed(-2.0, 2.0), "m",
                 "point of application in the body frame")
        .number("start_s", push(&Push::start), Range::atLeast(0.0), "s", "< `duration_s`")
        .defaultText("**required**")
        .number("duration_s", push(&Push::duration), Range::openClosed(0.0, 10.0), "s",
                "≥ `timestep_s`")
        .custom("force_n", "[x, y, z]", "N", "—", "each " + force.interval(),
                "force in W; exactly one of `force_n` and `impulse_ns`",
                [force](Reader& r, const Node& v, const std::string& p, PushRead& in) {
                  in.force = r.vector3(v, p, force);
                  if (in.impulse) in.second_path = p;
                })
        .custom("impulse_ns", "[x, y, z]", "N·s", "—", "each " + impulse.interval(),
                "impulse J in W: force = J / duration_s",
                [impulse](Reader& r, const Node& v, const std::string& p, PushRead& in) {
                  in.impulse = r.vector3(v, p, impulse);
                  if (in.force) in.second_path = p;
                });
    return t;
  }();
  return t;
}

Push readPush(Reader& r, const Node& node, const std::string& path) {
  PushRead in;
  readSection(r, node, path, pushTable(), in);
  if (!node.IsMap()) r.ctx().fail(node, path, "a map {body, point, start_s, ...}", describe(node));
  if (in.force && in.impulse) {
    r.ctx().fail(r.keyAt(in.second_path), in.second_path, "exactly one of force_n and impulse_ns",
                 "both", true);
  }
  if (!in.force && !in.impulse) {
    r.ctx().fail(node, path, "one of force_n [fx, fy, fz] or impulse_ns [Jx, Jy, Jz]",
                 "a push with neither");
  }
  if (!r.has(child(path, "start_s")))
    r.ctx().fail(node, path, "a start_s key", "a push without it");
  if (in.force) in.push.force = *in.force;
  if (in.impulse) setImpulse(in.push, *in.impulse);
  return in.push;
}

void readPushes(Reader& r, const Node& node, const std::string& path, ScenarioSpec& s) {
  if (node.IsNull()) return;
  if (!node.IsSequence()) r.ctx().fail(node, path, "a sequence of pushes", describe(node));
  for (std::size_t i = 0; i < node.size(); ++i)
    s.pushes.push_back(readPush(r, node[i], item(path, i)));
}

// ---------------------------------------------------------------------------------------------
// sensors

const Table<ImuSpec>& imuTable() {
  using ow::sim::ImuConfig;
  using Channel = ow::sim::InertialChannelConfig;
  const auto accel = [](auto m) { return member(&ImuSpec::config, &ImuConfig::accelerometer, m); };
  const auto gyro = [](auto m) { return member(&ImuSpec::config, &ImuConfig::gyroscope, m); };
  namespace presets = ow::sim::imu_presets;
  static const Table<ImuSpec> t = [&] {
    Table<ImuSpec> t;
    t.preset<ImuConfig>({{"bmi088", [] { return presets::bmi088(); }},
                         {"mpu6050", [] { return presets::mpu6050(); }},
                         {"ideal", [] { return presets::ideal(); }}},
                        "sim/sensors/imu_presets.hpp (docs/sensors.md); the keys below override it")
        .number("accel_noise_density", accel(&Channel::noise_density), Range::closed(0.0, 1.0),
                "m/s²/√Hz", "accelerometer white-noise density")
        .presetDefault()
        .number("accel_bias_random_walk", accel(&Channel::bias_random_walk),
                Range::closed(0.0, 1.0), "m/s³/√Hz", "accelerometer bias random walk")
        .presetDefault()
        .number("gyro_noise_density", gyro(&Channel::noise_density), Range::closed(0.0, 1.0),
                "rad/s/√Hz", "gyro white-noise density")
        .presetDefault()
        .number("gyro_bias_random_walk", gyro(&Channel::bias_random_walk), Range::closed(0.0, 1.0),
                "rad/s²/√Hz", "gyro bias random walk")
        .presetDefault()
        .vector3("accel_constant_bias", accel(&Channel::constant_bias), Range::closed(-10.0, 10.0),
                 "m/s²", "IMU frame, added to the drawn bias")
        .presetDefault()
        .vector3("gyro_constant_bias", gyro(&Channel::constant_bias), Range::closed(-1.0, 1.0),
                 "rad/s", "IMU frame, added to the drawn bias")
        .presetDefault()
        .number("rate_hz", member(&ImuSpec::config, &ImuConfig::output_rate_hz),
                Range::openClosed(0.0, 1e4), "Hz", "output data rate, ≤ 1 / timestep_s")
        .presetDefault()
        .integer("latency_steps", member(&ImuSpec::config, &ImuConfig::latency_steps), 0, 1000,
                 "physics steps", "delivery delay")
        .presetDefault();
    return t;
  }();
  return t;
}

const Table<EncoderSpec>& encoderTable() {
  using ow::sim::EncoderConfig;
  const auto c = [](auto m) { return member(&EncoderSpec::config, m); };
  namespace presets = ow::sim::encoder_presets;
  static const Table<EncoderSpec> t = [&] {
    Table<EncoderSpec> t;
    t.preset<EncoderConfig>({{"icub_aea_12bit", [] { return presets::icubAea12bit(); }},
                             {"absolute_19bit", [] { return presets::absolute19bit(); }},
                             {"ideal", [] { return presets::ideal(); }}},
                            "sim/sensors/encoder_model.hpp; the keys below override it")
        .integer("bits", c(&EncoderConfig::bits_per_revolution), 0, 32, "bits/rev",
                 "resolution, 0 = no quantization")
        .presetDefault()
        .number("noise_rad", c(&EncoderConfig::noise_sigma), Range::closed(0.0, 0.1), "rad",
                "white noise on the angle, per sample")
        .presetDefault()
        .number("velocity_filter_cutoff_hz", c(&EncoderConfig::velocity_filter_cutoff_hz),
                Range::closed(0.0, 1e4), "Hz",
                "low-pass on the finite-difference velocity, 0 = off")
        .presetDefault()
        .number("rate_hz", c(&EncoderConfig::output_rate_hz), Range::openClosed(0.0, 1e4), "Hz",
                "output rate, ≤ 1 / timestep_s")
        .presetDefault()
        .integer("latency_steps", c(&EncoderConfig::latency_steps), 0, 1000, "physics steps",
                 "delivery delay")
        .presetDefault();
    return t;
  }();
  return t;
}

const Table<ForceTorqueSpec>& forceTorqueTable() {
  namespace presets = ow::sim::ft_presets;
  static const Table<ForceTorqueSpec> t = [] {
    Table<ForceTorqueSpec> t;
    t.preset<ow::sim::ForceTorqueConfig>(
        {{"ati_axia80_m20", [] { return presets::atiAxia80M20(); }},
         {"ideal", [] { return presets::ideal(); }}},
        "sim/sensors/force_torque_model.hpp, both ankles");
    return t;
  }();
  return t;
}

const Table<ow::sim::SensorFault>& faultTable() {
  using F = ow::sim::SensorFault;
  static const Table<F> t = [] {
    Table<F> t;
    t.choice("type", &F::type, faultTypeNames(), "what is injected: the table below")
        .defaultText("**required**")
        .number("start_s", &F::start, Range::atLeast(0.0), "s", "< `duration_s`")
        .defaultText("**required**")
        .number("duration_s", &F::duration, Range::openClosed(0.0, 3600.0), "s", "")
        .defaultText("0.1; `gyro_bias_step`, `stamp_jump`: to the end; spikes, bit flips: one tick")
        .number("magnitude", &F::magnitude, Range::closed(-100000.0, 100000.0), "by type",
                "unit and range by type: the table below")
        .choice("axis", &F::axis,
                std::vector<std::pair<std::string, int>>{{"x", 0}, {"y", 1}, {"z", 2}},
                "sensor-frame axis of an IMU or F/T fault; the quaternion component of a "
                "`quat_bit_flip`")
        .text("joint", &F::joint,
              "required for, and only allowed with, `encoder_glitch` and `encoder_stuck`")
        .defaultText("—")
        .choice("side", &F::side,
                std::vector<std::pair<std::string, F::Side>>{
                    {"left", F::Side::kLeft}, {"right", F::Side::kRight}, {"both", F::Side::kBoth}},
                "the ankle F/T sensor(s) of `ft_dropout` and `ft_saturation`")
        .integer("bit", &F::bit, 52, 62, "",
                 "the exponent bit of the IEEE-754 double a `*_bit_flip` flips");
    return t;
  }();
  return t;
}

/// The largest |magnitude| a fault type takes (0: magnitude unused), and its unit.
std::pair<double, const char*> magnitudeLimit(FaultType type) {
  switch (type) {
    case FaultType::kGyroBiasStep:
      return {10.0, "rad/s"};
    case FaultType::kEncoderGlitch:
      return {10.0, "rad"};
    case FaultType::kGyroSpike:
      return {10000.0, "rad/s"};
    case FaultType::kAccelSpike:
    case FaultType::kAccelClipping:
      return {100000.0, "m/s²"};
    case FaultType::kFtSaturation:
      return {100000.0, "N"};
    case FaultType::kStampJitter:
      return {1.0, "s"};
    case FaultType::kStampJump:
      return {10.0, "s"};
    default:
      return {0.0, ""};
  }
}

/// Cross-field checks of one fault: the keys its type needs or refuses, its magnitude's range.
void checkFault(Reader& r, const Node& node, const std::string& path, ow::sim::SensorFault& f) {
  const std::string name = toString(f.type);
  const bool on_joint = f.type == FaultType::kEncoderGlitch || f.type == FaultType::kEncoderStuck;
  const std::string joint = child(path, "joint");
  if (on_joint && !r.has(joint)) {
    r.ctx().fail(node, path, "a joint key (" + name + ")", "a fault without it");
  }
  if (!on_joint && r.has(joint)) {
    r.ctx().fail(r.keyAt(joint), joint, "no joint (only encoder_glitch and encoder_stuck)",
                 "a joint", true);
  }
  const std::string side = child(path, "side");
  const bool on_ft = f.type == FaultType::kFtDropout || f.type == FaultType::kFtSaturation;
  if (!on_ft && r.has(side)) {
    r.ctx().fail(r.keyAt(side), side, "no side (only ft_dropout and ft_saturation)", "a side",
                 true);
  }
  const std::string magnitude = child(path, "magnitude");
  const auto [limit, unit] = magnitudeLimit(f.type);
  if (r.has(magnitude) && std::abs(f.magnitude) > limit) {
    char expected[96];
    std::snprintf(expected, sizeof expected, "a number in [%g, %g] %s (%s)", -limit, limit, unit,
                  name.c_str());
    if (limit == 0.0) std::snprintf(expected, sizeof expected, "no magnitude (%s)", name.c_str());
    r.ctx().fail(r.nodeAt(magnitude), magnitude, expected, formatNumber(f.magnitude));
  }
}

ow::sim::SensorFault readFault(Reader& r, const Node& node, const std::string& path) {
  ow::sim::SensorFault f;
  readSection(r, node, path, faultTable(), f);
  if (!node.IsMap()) r.ctx().fail(node, path, "a map {type, start_s, ...}", describe(node));
  if (!r.has(child(path, "type"))) r.ctx().fail(node, path, "a type key", "a fault without it");
  if (!r.has(child(path, "start_s"))) {
    r.ctx().fail(node, path, "a start_s key", "a fault without it");
  }
  if (!r.has(child(path, "duration_s"))) {
    if (f.type == FaultType::kGyroBiasStep || f.type == FaultType::kStampJump)
      f.duration = INFINITY;
    if (ow::sim::SensorFault::isOneTick(f.type)) f.duration = 0.0;
  }
  checkFault(r, node, path, f);
  return f;
}

void readFaults(Reader& r, const Node& node, const std::string& path, SensorsSpec& s) {
  if (node.IsNull()) return;
  if (!node.IsSequence()) r.ctx().fail(node, path, "a sequence of faults", describe(node));
  for (std::size_t i = 0; i < node.size(); ++i) {
    s.faults.push_back(readFault(r, node[i], item(path, i)));
  }
}

/// A sensors key read with readPresetSection(): the preset first, the overrides on top.
template <class U, class At>
Table<SensorsSpec>::Read presetSection(At at, const Table<U>& sub) {
  return [at, &sub](Reader& r, const Node& v, const std::string& p, SensorsSpec& s) {
    readPresetSection(r, v, p, sub, std::invoke(at, s));
  };
}

const Table<SensorsSpec>& sensorsTable() {
  static const Table<SensorsSpec> t = [] {
    Table<SensorsSpec> t;
    t.custom("imu", "map", "", "", "", "the IMU: `sensors.imu` below",
             presetSection(&SensorsSpec::imu, imuTable()))
        .custom("encoders", "map", "", "", "", "the joint encoders: `sensors.encoders` below",
                presetSection(&SensorsSpec::encoders, encoderTable()))
        .custom("ft", "map", "", "", "", "the ankle F/T sensors: `sensors.ft` below",
                presetSection(&SensorsSpec::ft, forceTorqueTable()))
        .custom("faults", "sequence of maps", "", "`[]`", "",
                "injected sensor faults: `sensors.faults[i]` below", readFaults);
    return t;
  }();
  return t;
}

// ---------------------------------------------------------------------------------------------
// estimator, fkm

void readMountingRotation(Reader& r, const Node& v, const std::string& p, ow::ComModuleConfig& c) {
  const std::string expected = "a unit quaternion [w, x, y, z]";
  if (!v.IsSequence() || v.size() != 4) r.ctx().fail(v, p, expected, describe(v));
  double q[4];
  for (std::size_t i = 0; i < 4; ++i) q[i] = r.number(v[i], item(p, i), Range::closed(-1, 1));
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  // 1e-6: what ComEstimatorConfig::validate() accepts
  if (std::abs(norm - 1.0) > 1e-6) r.ctx().fail(v, p, expected, "norm " + formatNumber(norm));
  c.estimator.M_q_I = Quaternion(q[0], q[1], q[2], q[3]);
}

/// The estimator's noise and timing figures (numbers, in the order errors suggest them).
void addEstimatorNumbers(Table<ow::ComModuleConfig>& t) {
  using E = ComEstimatorConfig;
  const auto e = [](auto m) { return member(&ow::ComModuleConfig::estimator, m); };
  t.number("max_period", e(&E::max_period), Range::openClosed(0.0, 10.0), "s",
           "a longer gap is flagged as a timestamp jump")
      .number("reset_timeout", e(&E::reset_timeout), Range::openClosed(0.0, 100.0), "s",
              "a longer gap re-initializes the state")
      .number("accel_noise_density", e(&E::accel_noise_density), Range::openClosed(0.0, 10.0),
              "m/s²/√Hz", "accelerometer white-noise density (BMI088: 175 µg/√Hz)")
      .number("accel_bias_random_walk", e(&E::accel_bias_random_walk), Range::closed(0.0, 10.0),
              "m/s³/√Hz", "accelerometer bias random walk")
      .number("gyro_noise_density", e(&E::gyro_noise_density), Range::openClosed(0.0, 10.0),
              "rad/s/√Hz", "gyro white-noise density (BMI088: 0.014 °/s/√Hz)")
      .number("gyro_bias_random_walk", e(&E::gyro_bias_random_walk), Range::closed(0.0, 10.0),
              "rad/s²/√Hz", "gyro bias random walk")
      .number("unmodeled_accel_density", e(&E::unmodeled_accel_density), Range::closed(0.0, 100.0),
              "m/s²/√Hz", "CoM acceleration the rigid-body IMU model does not explain")
      .number("unmodeled_accel_relative_density", e(&E::unmodeled_accel_relative_density),
              Range::closed(0.0, 10.0), "√s",
              "unmodeled CoM acceleration per m/s² measured, in the reported covariances only")
      .number("initial_accel_bias_stddev", e(&E::initial_accel_bias_stddev),
              Range::openClosed(0.0, 10.0), "m/s²", "initial accelerometer bias")
      .number("initial_gyro_bias_stddev", e(&E::initial_gyro_bias_stddev),
              Range::openClosed(0.0, 10.0), "rad/s", "initial gyro bias")
      .number("kinematic_position_stddev", e(&E::kinematic_position_stddev),
              Range::openClosed(0.0, 1.0), "m", "kinematic CoM position, per axis")
      .number("kinematic_velocity_stddev", e(&E::kinematic_velocity_stddev),
              Range::openClosed(0.0, 10.0), "m/s", "kinematic CoM velocity, per axis")
      .number("kinematic_orientation_stddev", e(&E::kinematic_orientation_stddev),
              Range::openClosed(0.0, 3.2), "rad", "kinematic CoM-frame orientation, per axis")
      .number("imu_orientation_stddev", e(&E::imu_orientation_stddev), Range::openClosed(0.0, 3.2),
              "rad", "IMU attitude output, per axis")
      .number("angular_accel_cutoff_hz", e(&E::angular_accel_cutoff_hz),
              Range::openClosed(0.0, 1e4), "Hz", "low-pass on the differentiated angular velocity")
      .number("relative_motion_cutoff_hz", e(&E::relative_motion_cutoff_hz),
              Range::closed(0.0, 1e4), "Hz",
              "two-pole low-pass on the CoM's motion relative to the IMU (lever-arm rate minus its "
              "rigid part), added to the IMU acceleration; 0 = off")
      .number("accel_input_cutoff_hz", e(&E::accel_input_cutoff_hz), Range::closed(0.0, 1e4), "Hz",
              "two-pole low-pass on the IMU-derived CoM acceleration the filter integrates (the "
              "pelvis's 30–100 Hz vibration is not CoM motion); 0 = off")
      .number("kinematics_only_accel_density", e(&E::kinematics_only_accel_density),
              Range::openClosed(0.0, 1e3), "m/s²/√Hz",
              "constant-velocity model when use_imu is false")
      .number("imu_hold_time", e(&E::imu_hold_time), Range::closed(0.0, 100.0), "s",
              "an IMU channel missing this long is held at its last sample; beyond, the "
              "constant-velocity model below and the kinematic rate")
      .number("imu_dropout_accel_density", e(&E::imu_dropout_accel_density),
              Range::openClosed(0.0, 1e3), "m/s²/√Hz",
              "constant-velocity model during an IMU dropout beyond imu_hold_time")
      .number("nominal_com_height", e(&E::nominal_com_height), Range::openClosed(0.0, 10.0), "m",
              "Δz of b = √(Δz/g) (library default: 0.85 m)")
      .defaultText("the robot's `com_height_m`")
      .number("support_height", e(&E::support_height), Range::closed(-100.0, 100.0), "m",
              "support surface height for `filtered_height`")
      .number("dcm_height_tolerance", e(&E::dcm_height_tolerance), Range::openClosed(0.0, 1.0), "1",
              "`filtered_height`: a height further than this × nominal_com_height from it is "
              "implausible, the nominal one used (`dcm_height_fallback`)")
      .number("gravity", e(&E::gravity), Range::openClosed(0.0, 100.0), "m/s²", "g")
      .number("gate_probability", e(&E::gate_probability), Range::open(0.0, 1.0), "1",
              "probability of the χ² innovation gate")
      .number("gate_downweight_factor", e(&E::gate_downweight_factor), Range::closed(1.0, 1e12),
              "1",
              "NIS between the gate and gate × this: the kinematic group is used with its noise "
              "inflated onto the gate (`position_downweighted` / `velocity_downweighted`), beyond "
              "it rejected; 1 = reject beyond the gate")
      .number("quaternion_norm_tolerance", e(&E::quaternion_norm_tolerance), Range::open(0.0, 1.0),
              "1", "quaternions further from unit norm are rejected")
      .number("rotation_orthonormality_tolerance", e(&E::rotation_orthonormality_tolerance),
              Range::openClosed(0.0, 1.0), "1",
              "rotations with max|RᵀR − I| above it are rejected");
}

const Table<ow::ComModuleConfig>& estimatorTable() {
  using E = ComEstimatorConfig;
  using M = ow::ComModuleConfig;
  const auto e = [](auto m) { return member(&M::estimator, m); };
  static const Table<M> t = [&] {
    Table<M> t;
    addEstimatorNumbers(t);
    const Quaternion q = M{}.estimator.M_q_I;
    t.custom("M_q_I", "[w, x, y, z]", "",
             "[" + formatNumber(q.w) + ", " + formatNumber(q.x) + ", " + formatNumber(q.y) + ", " +
                 formatNumber(q.z) + "]",
             "unit norm (±1e-6)", "IMU orientation in the CoM frame", readMountingRotation)
        .vector3("M_p_I", e(&E::M_p_I), Range::closed(-10.0, 10.0), "m",
                 "IMU position in the CoM frame")
        .boolean("lever_arm_terms", e(&E::lever_arm_terms),
                 "add ω̇×r + ω×(ω×r) to the IMU acceleration")
        .boolean("use_imu", e(&E::use_imu), "false: kinematics only, constant-velocity model")
        .choice("dcm_height_mode", e(&E::dcm_height_mode),
                std::vector<std::pair<std::string, DcmHeightMode>>{
                    {"nominal", DcmHeightMode::kNominal},
                    {"filtered_height", DcmHeightMode::kFilteredHeight}},
                "Δz of the DCM: nominal_com_height, or the filtered CoM height − support_height "
                "(the commanded robot's: its commanded posture's)")
        .integer("max_consecutive_rejections", e(&E::max_consecutive_rejections), 1, 1000000, "",
                 "ticks with a gated kinematic measurement before a reset")
        .boolean("commanded_uses_imu", &M::commanded_uses_imu,
                 "the commanded-robot CoMM uses the IMU too (ow::ComModuleConfig)");
    return t;
  }();
  return t;
}

const Table<ow::RobotPipelineConfig>& fkmTable() {
  using P = ow::RobotPipelineConfig;
  const auto contacts = [](auto m) { return member(&P::contacts, m); };
  static const Table<P> t = [&] {
    Table<P> t;
    t.choice("base_orientation", &P::base_orientation,
             std::vector<std::pair<std::string, BaseOrientation>>{
                 {"stance_foot", BaseOrientation::kStanceFoot},
                 {"imu", BaseOrientation::kImu},
                 {"fused", BaseOrientation::kFused}},
             "where the real robot's leg odometry takes the base orientation from")
        .number("kinematic_orientation_stddev",
                member(&P::attitude, &ow::BaseAttitudeConfig::kinematic_orientation_stddev),
                Range::openClosed(0.0, 1.0), "rad",
                "`fused`: the stance foot's orientation noise as the attitude filter takes it")
        .number("cop_edge_margin", contacts(&ow::ContactConfig::cop_edge_margin),
                Range::closed(0.0, 0.1), "m",
                "`fused`: a foot is flat while its CoP is at least this far inside the sole")
        .number(
            "sole_compliance_roll", [](auto& p) -> auto& { return p.contacts.sole_compliance.x(); },
            Range::closed(0.0, 0.1), "rad/(N·m)",
            "`fused`: a flat foot's tilt about x per N·m of ground moment; 0 = rigid")
        .number(
            "sole_compliance_pitch",
            [](auto& p) -> auto& { return p.contacts.sole_compliance.y(); },
            Range::closed(0.0, 0.1), "rad/(N·m)", "the same about the foot's y axis")
        .number("sole_time_constant_s", contacts(&ow::ContactConfig::sole_time_constant),
                Range::closed(0.0, 10.0), "s", "the tilt follows c·M through this first-order lag")
        .boolean("level_floor", &P::level_floor,
                 "`fused`: a re-anchored foot, once flat, is put on the level floor the feet "
                 "started on; false for stairs, slopes, uneven ground");
    return t;
  }();
  return t;
}

// ---------------------------------------------------------------------------------------------
// model_mismatch, expect, sweep

void readMassScales(Reader& r, const Node& node, const std::string& path, ModelMismatchSpec& m) {
  r.forEach(node, path, {}, [&](const std::string& link, const Node& f, const std::string& p) {
    m.link_mass_scale[link] = r.number(f, p, Range::openClosed(0.0, 10.0));
  });
}

const Table<ow::ComOffsetConfig>& comOffsetTable() {
  using O = ow::ComOffsetConfig;
  static const Table<O> t = [] {
    Table<O> t;
    t.boolean("enabled", &O::enabled,
              "estimate the real robot's CoM offset from the ankle CoP and add it to the CoM and "
              "the DCM")
        .number("initial_stddev", &O::initial_stddev, Range::openClosed(0.0, 1.0), "m",
                "prior standard deviation of the offset per axis")
        .number("random_walk", &O::random_walk, Range::closed(0.0, 1.0), "m/√s",
                "how fast the offset may change")
        .number("observation_time_constant", &O::observation_time_constant,
                Range::openClosed(0.0, 10.0), "s", "time constant of the observation's low-pass")
        .number("observation_stddev", &O::observation_stddev, Range::openClosed(0.0, 1.0), "m",
                "standard deviation of the filtered observation standing")
        .number("quasi_static_speed", &O::quasi_static_speed, Range::openClosed(0.0, 10.0), "m/s",
                "observed only while the CoM is slower than this")
        .number("max_offset", &O::max_offset, Range::openClosed(0.0, 1.0), "m",
                "bound on the offset per axis")
        .number("hold_time", &O::hold_time, Range::closed(0.0, 10.0), "s",
                "frozen this long after a disturbance, a fast CoM or a gated observation")
        .number("load_tolerance", &O::load_tolerance, Range::open(0.0, 1.0), "1",
                "observed while the feet carry (1 ± this) × the robot's weight");
    return t;
  }();
  return t;
}

const Table<ModelMismatchSpec>& mismatchTable() {
  static const Table<ModelMismatchSpec> t = [] {
    Table<ModelMismatchSpec> t;
    t.custom("link_mass_scale", "map link name → number", "1", "`{}`",
             Range::openClosed(0.0, 10.0).interval(), "mass factors, applied first", readMassScales)
        .number("mass_noise_rel", &ModelMismatchSpec::mass_noise_rel, Range::closed(0.0, 0.5), "1",
                "every link mass × (1 + N(0, σ²)), applied second")
        .vector3("com_shift_m", &ModelMismatchSpec::com_shift, Range::closed(-0.1, 0.1), "m",
                 "the whole-body CoM of the robot-side model moved by this much (in "
                 "`com_shift_link`'s frame) by moving that link's CoM, applied last: the URDF "
                 "that misses a payload or a heavier part")
        .text("com_shift_link", &ModelMismatchSpec::com_shift_link,
              "the link whose CoM `com_shift_m` moves")
        .seed("seed", &ModelMismatchSpec::seed, "seed of that noise")
        .defaultText("the scenario `seed`");
    return t;
  }();
  return t;
}

/// The bounds of one numeric expectation while they are read: each key appends its Expectation.
struct ExpectBounds {
  std::string metric;
  std::vector<Expectation>* out = nullptr;
};

/// The keys of a numeric expectation `METRIC: {max: X, mean_max: Y, …}`: the loader's check and
/// the docs' table of `expect.<metric>`.
const Table<ExpectBounds>& expectBoundsTable() {
  const auto bound = [](ExpectOp op) {
    return [op](Reader& r, const Node& v, const std::string& p, ExpectBounds& b) {
      b.out->push_back({b.metric, op, r.number(v, p, Range::any())});
    };
  };
  static const Table<ExpectBounds> t = [&] {
    Table<ExpectBounds> t;
    t.custom("max", "number", "the metric's", "absent", "any",
             "pass iff value ≤ X on every run: in `owcomm check`, on every seed (the worst)",
             bound(ExpectOp::kMax))
        .custom("min", "number", "the metric's", "absent", "any",
                "pass iff value ≥ X on every run (every seed)", bound(ExpectOp::kMin))
        .custom("mean_max", "number", "the metric's", "absent", "any",
                "pass iff the mean of the value over the seeds `owcomm check` runs is ≤ X; a "
                "single run (`owcomm run`, a sweep point) leaves it out",
                bound(ExpectOp::kMeanMax))
        .custom("mean_min", "number", "the metric's", "absent", "any",
                "pass iff that mean is ≥ X; left out of a single run likewise",
                bound(ExpectOp::kMeanMin));
    return t;
  }();
  return t;
}

void readExpect(Reader& r, const Node& node, const std::string& path, ScenarioSpec& s) {
  std::vector<std::string> names;
  for (const MetricInfo& m : metricCatalog()) names.push_back(m.name);
  r.forEach(node, path, names, [&](const std::string& k, const Node& v, const std::string& p) {
    const MetricInfo& info = *std::find_if(metricCatalog().begin(), metricCatalog().end(),
                                           [&](const MetricInfo& m) { return m.name == k; });
    if (info.is_bool) {
      s.expect.push_back({k, ExpectOp::kEquals, r.boolean(v, p) ? 1.0 : 0.0});
      return;
    }
    if (!v.IsMap() || v.size() == 0) {
      r.ctx().fail(v, p, "a map of " + joinKeys(expectBoundsTable().names()), describe(v));
    }
    ExpectBounds bounds{k, &s.expect};
    readSection(r, v, p, expectBoundsTable(), bounds);
  });
}

const Table<SweepSpec>& sweepTable() {
  const Range direction = Range::closed(-1e3, 1e3);
  static const Table<SweepSpec> t = [&] {
    Table<SweepSpec> t;
    t.integer("push", &SweepSpec::push, 0, 1000, "", "an index into `pushes`")
        .custom("direction", "[x, y, z]", "", vectorText(SweepSpec{}.direction),
                "each " + direction.interval() + ", non-zero", "of the impulse in W; normalized",
                [direction](Reader& r, const Node& v, const std::string& p, SweepSpec& s) {
                  s.direction = r.vector3(v, p, direction);
                  if (s.direction.norm() < 1e-9) {
                    r.ctx().fail(v, p, "a non-zero direction", "[0, 0, 0]");
                  }
                  s.direction.normalize();
                })
        .number("min_ns", &SweepSpec::min_ns, Range::closed(0.0, 1e4), "N·s", "assumed recovered")
        .number("max_ns", &SweepSpec::max_ns, Range::openClosed(0.0, 1e4), "N·s", "> min_ns")
        .number("resolution_ns", &SweepSpec::resolution_ns, Range::openClosed(0.0, 1e4), "N·s",
                "stop when the bracket is this narrow, or at double precision: at most "
                "⌈log₂((max_ns − min_ns) / resolution_ns)⌉ ≤ 52 halvings");
    return t;
  }();
  return t;
}

void readSweep(Reader& r, const Node& node, const std::string& path, ScenarioSpec& s) {
  if (node.IsNull()) {  // `sweep: null` (`--set sweep=null`): absent
    s.sweep.reset();
    return;
  }
  SweepSpec sweep;
  readSection(r, node, path, sweepTable(), sweep);
  s.sweep = sweep;
}

// ---------------------------------------------------------------------------------------------
// walk

const Table<WalkSpec>& walkTable() {
  const auto g = [](auto m) { return member(&WalkSpec::generator, m); };
  const auto c = [](auto m) { return member(&WalkSpec::controller, m); };
  using G = ow::walking::WalkGenerator;
  using C = ow::sim::WalkingConfig;
  static const Table<WalkSpec> t = [&] {
    Table<WalkSpec> t;
    t.integer("steps", g(&G::steps), 0, 1000, "", "advancing steps (a closing step is added)")
        .choice("com_command", c(&C::com_command),
                std::vector<std::pair<std::string, ow::sim::ComCommand>>{
                    {"dcm", ow::sim::ComCommand::kDcm}, {"vrp", ow::sim::ComCommand::kVrp}},
                "CoM command: the plan's CoM with a DCM correction (`dcm`), or the DCM law's VRP "
                "through the CoM acceleration (`vrp`)")
        .number("dcm_position_gain", c(&C::dcm_position_gain), Range::closed(0.0, 5.0), "1",
                "`com_command: dcm`: ξ_c = ξ_ref − g (ξ − ξ_ref)")
        .boolean("gravity_feedforward", c(&C::gravity_feedforward),
                 "add the model's gravity and contact feed-forward torques")
        .boolean(
            "swing_from_stance", c(&C::swing_from_stance),
            "aim the swing foot from the stance foot's measured pose, not the commanded pelvis")
        .boolean("dcm_relative_to_feet", c(&C::dcm_relative_to_feet),
                 "feed back the DCM and CoM relative to the standing feet, placed on the plan's "
                 "(the odometry's drift and the landing errors cancel)")
        .number("stride", g(&G::stride), Range::closed(-0.45, 0.45), "m",
                "forward advance per step; 0 = stepping in place")
        .number("lateral", g(&G::lateral), Range::closed(-0.3, 0.3), "m", "sideways per step")
        .number("width", g(&G::width), Range::openClosed(0.0, 0.6), "m",
                "distance between the sole centres across the path")
        .number("turn", g(&G::turn), Range::closed(-0.8, 0.8), "rad", "heading change per step")
        .number("step_time", g(&G::step_time), Range::openClosed(0.0, 5.0), "s",
                "single support (swing) time")
        .number("double_support_time", g(&G::double_support_time), Range::openClosed(0.0, 5.0), "s",
                "double support before every step but the first")
        .number("initial_double_support_time", g(&G::initial_double_support_time),
                Range::openClosed(0.0, 5.0), "s", "the start shift onto the first support foot")
        .number("final_double_support_time", &WalkSpec::final_double_support_s,
                Range::openClosed(0.0, 5.0), "s", "the shift back to the mid-feet point")
        .number("start_s", &WalkSpec::start_s, Range::atLeast(0.0), "s",
                "simulation time the plan starts")
        .number("dcm_gain", c(&C::dcm_gain), Range::closed(0.0, 100.0), "1/s",
                "DCM feedback ξ̇ − ξ̇_ref = −k (ξ − ξ_ref)")
        .number("swing_height", c(&C::swing_height), Range::closed(0.0, 0.2), "m",
                "swing foot apex above the ground")
        .number("cop_margin", c(&C::cop_margin), Range::closed(0.0, 0.05), "m",
                "the VRP is kept this far inside the support rectangle")
        .number("ankle_cop_gain", c(&C::ankle_cop_gain), Range::closed(0.0, 2.0), "1",
                "scale of the stance ankles' CoP torques; 0 = IK and joint PD alone")
        .number("pelvis_height_offset", c(&C::pelvis_height_offset), Range::closed(-0.2, 0.05), "m",
                "pelvis height change from the start while walking")
        .number("pelvis_height_time", c(&C::pelvis_height_time), Range::closed(0.0, 5.0), "s",
                "the height change blended in over this time from the walk's first tick "
                "(0: at once)");
    return t;
  }();
  return t;
}

void readWalk(Reader& r, const Node& node, const std::string& path, ScenarioSpec& s) {
  if (node.IsNull()) {  // `walk: null` (`--set walk=null`): absent
    s.walk.reset();
    return;
  }
  WalkSpec walk;
  readSection(r, node, path, walkTable(), walk);
  s.walk = walk;
}

// ---------------------------------------------------------------------------------------------
// stepping

const Table<ow::walking::SteppingSpec>& steppingTable() {
  using S = ow::walking::SteppingSpec;
  static const Table<S> t = [] {
    Table<S> t;
    t.number("trigger_margin", &S::trigger_margin, Range::closed(-0.1, 0.5), "m",
             "step once the ICP is this far outside the support polygon of both soles "
             "(negative: inside)")
        .number("decision_delay", &S::decision_delay, Range::closed(0.0, 1.0), "s",
                "the balancer goes on this long after the trigger; then the step is chosen for "
                "the ICP then, and the walking controller takes over")
        .number("weight_shift_time", &S::weight_shift_time, Range::openClosed(0.0, 2.0), "s",
                "double support before lift-off")
        .number("swing_time", &S::swing_time, Range::openClosed(0.0, 2.0), "s",
                "single support: the swing")
        .number("final_double_support_time", &S::final_double_support_time,
                Range::openClosed(0.0, 5.0), "s",
                "after the landing the reference DCM decays to the mid-feet point with time "
                "constant half this")
        .number("freeze_time", &S::freeze_time, Range::closed(0.0, 2.0), "s",
                "while the foot swings the landing is re-chosen every tick until this long "
                "before touchdown")
        .number("reach", &S::reach, Range::openClosed(0.0, 1.0), "m",
                "largest distance of the landing sole centre from the stance sole centre")
        .number("min_width", &S::min_width, Range::closed(0.0, 0.5), "m",
                "least distance of the landing sole centre from the stance sole's centre line")
        .integer("max_steps", &S::max_steps, 1, 10, "",
                 "once a step has landed the ICP is watched again on the new stance: at most "
                 "this many steps")
        .number("dcm_gain", member(&S::controller, &ow::sim::WalkingConfig::dcm_gain),
                Range::closed(0.0, 100.0), "1/s", "the walking controller's DCM feedback gain")
        .number("swing_height", member(&S::controller, &ow::sim::WalkingConfig::swing_height),
                Range::closed(0.0, 0.2), "m", "swing foot apex above the ground");
    return t;
  }();
  return t;
}

void readStepping(Reader& r, const Node& node, const std::string& path, ScenarioSpec& s) {
  if (node.IsNull()) {  // `stepping: null` (`--set stepping=null`): absent
    s.stepping.reset();
    return;
  }
  ow::walking::SteppingSpec stepping;
  readSection(r, node, path, steppingTable(), stepping);
  s.stepping = stepping;
}

// ---------------------------------------------------------------------------------------------
// the whole document

void readDescription(Reader& r, const Node& v, const std::string& p, ScenarioSpec& s) {
  if (!v.IsScalar()) r.ctx().fail(v, p, "a string", describe(v));
  s.description = v.Scalar();
}

void readRobot(Reader& r, const Node& v, const std::string& p, ScenarioSpec& s) {
  s.robot_file = r.text(v, p);
  s.robot_location = r.ctx().where(v, p, false);
}

void readModel(Reader& r, const Node& v, const std::string& p, ScenarioSpec& s) {
  s.model = r.text(v, p);
  s.model_location = r.ctx().where(v, p, false);
}

/// The top level's plain keys, up to initial.
void addRunKeys(Table<ScenarioSpec>& t) {
  using S = ScenarioSpec;
  t.text("name", &S::name, "short name for reports")
      .defaultText("file name without extension")
      .custom("description", "string", "", "`\"\"`", "", "one sentence for reports",
              readDescription)
      .custom("robot", "string (path)", "", "`" + S{}.robot_file + "`", "non-empty",
              "the robot description (docs/robots.md); see *Model path*", readRobot)
      .custom("model", "string (path)", "", "the robot's `model`", "non-empty",
              "MJCF of the world, replacing the robot description's; see *Model path*", readModel)
      .number("duration_s", &S::duration_s, Range::openClosed(0.0, 3600.0), "s", "run length")
      .number("timestep_s", &S::timestep_s, Range::closed(1e-4, 0.01), "s", "physics step")
      .number("control_period_s", &S::control_period_s, Range::closed(1e-4, 0.1), "s",
              "must equal `timestep_s` (the harness runs the controller and both CoMMs at the "
              "physics rate)")
      .defaultText("= `timestep_s`")
      .number("settle_s", &S::settle_s, Range::atLeast(0.0), "s",
              "< `duration_s`; metrics use samples with t ≥ settle_s")
      .number("max_lag_s", &S::max_lag_s, Range::openClosed(0.0, 1.0), "s",
              "the lag search range ±");
}

const Table<ScenarioSpec>& topTable() {
  using S = ScenarioSpec;
  static const Table<S> t = [] {
    Table<S> t;
    addRunKeys(t);
    t.section("initial", &S::initial, initialTable(), "the start posture: `initial` below")
        .section("controller", self, controllerTable(), "the balancer: `controller` below")
        .custom("pushes", "sequence of maps", "", "`[]`", "", "external pushes: `pushes[i]` below",
                readPushes)
        .section("sensors", &S::sensors, sensorsTable(), "sensor models: `sensors` below")
        .section("estimator", member(&S::robot, &ow::RobotPipelineConfig::comm), estimatorTable(),
                 "both CoMMs (ow::ComEstimatorConfig): `estimator` below")
        .section("fkm", &S::robot, fkmTable(), "robot-side kinematics: `fkm` below")
        .section("com_offset", member(&S::robot, &ow::RobotPipelineConfig::com_offset),
                 comOffsetTable(), "the real robot's CoM offset estimate: `com_offset` below")
        .section("model_mismatch", &S::model_mismatch, mismatchTable(),
                 "robot-side model errors: `model_mismatch` below")
        .number("lpf_cutoff_hz", &S::lpf_cutoff_hz, Range::positive(), "Hz",
                "< ½ / control_period_s; the low-pass baseline's cut-off")
        .integer("lpf_order", &S::lpf_order, 2, 2, "", "only 2 (the OpenWalker baseline's order)")
        .seed("seed", &S::seed, "master seed of every random stream")
        .custom("expect", "map metric → threshold", "", "`{}`", "",
                "checked after the run: `expect` below", readExpect)
        .integer("check_seeds", &S::check_seeds, 1, 64, "",
                 "`owcomm check` runs the scenario on seeds 1..N when N > 1 (`max`/`min` gate each "
                 "seed, `mean_max`/`mean_min` their mean)")
        .custom("sweep", "map", "", "absent", "",
                "present = the run is a sweep: `sweep` below; null = absent", readSweep)
        .custom(
            "walk", "map", "", "absent", "",
            "present = the robot walks (walking controller, DCM plan): `walk` below; null = absent",
            readWalk)
        .custom("stepping", "map", "", "absent", "not with `walk`",
                "present = the standing robot steps once its ICP leaves the support: `stepping` "
                "below; null = absent",
                readStepping);
    return t;
  }();
  return t;
}

// ---------------------------------------------------------------------------------------------
// cross-field checks, each reported at the later-read key

void failAt(const Reader& r, const std::string& path, const std::string& expected,
            const std::string& got) {
  r.ctx().fail(r.nodeAt(path), path, expected, got);
}

void checkTiming(const Reader& r, const ScenarioSpec& s) {
  // the harness steps control at the physics rate; 1e-12 s absorbs decimal rounding only
  if (std::abs(s.control_period_s - s.timestep_s) > 1e-12) {
    failAt(r, "control_period_s",
           "timestep_s = " + formatNumber(s.timestep_s) +
               " (the harness runs the controller at the physics rate)",
           formatNumber(s.control_period_s));
  }
  if (s.settle_s >= s.duration_s) {
    failAt(r, "settle_s", "a time before duration_s = " + formatNumber(s.duration_s),
           formatNumber(s.settle_s));
  }
  const double control_nyquist = 0.5 / s.control_period_s;
  if (s.lpf_cutoff_hz >= control_nyquist) {
    failAt(r, "lpf_cutoff_hz",
           "a cut-off below the control Nyquist frequency " + formatNumber(control_nyquist) + " Hz",
           formatNumber(s.lpf_cutoff_hz));
  }
  const double physics_rate = 1.0 / s.timestep_s;
  for (const auto& [p, rate] :
       {std::pair{std::string("sensors.imu.rate_hz"), s.sensors.imu.config.output_rate_hz},
        std::pair{std::string("sensors.encoders.rate_hz"),
                  s.sensors.encoders.config.output_rate_hz}}) {
    // only a rate the scenario gives (a preset's is the harness's to reject); 1e-9 relative: 1 /
    // 0.001 is not exactly 1000 in binary
    if (r.has(p) && rate > physics_rate * (1.0 + 1e-9)) {
      failAt(r, p, "a rate at most the physics rate " + formatNumber(physics_rate) + " Hz",
             formatNumber(rate));
    }
  }
}

void checkEvents(const Reader& r, const ScenarioSpec& s) {
  for (std::size_t i = 0; i < s.pushes.size(); ++i) {
    const Push& push = s.pushes[i];
    if (push.start >= s.duration_s) {
      failAt(r, child(item("pushes", i), "start_s"),
             "a time before duration_s = " + formatNumber(s.duration_s), formatNumber(push.start));
    }
    if (push.duration < s.timestep_s * (1.0 - 1e-9)) {
      failAt(r, child(item("pushes", i), "duration_s"),
             "at least one timestep_s = " + formatNumber(s.timestep_s),
             formatNumber(push.duration));
    }
  }
  for (std::size_t i = 0; i < s.sensors.faults.size(); ++i) {
    const double t = s.sensors.faults[i].start;
    if (t >= s.duration_s) {
      failAt(r, child(item("sensors.faults", i), "start_s"),
             "a time before duration_s = " + formatNumber(s.duration_s), formatNumber(t));
    }
  }
}

void checkSweep(const Reader& r, const ScenarioSpec& s) {
  if (!s.sweep) return;
  if (static_cast<std::size_t>(s.sweep->push) >= s.pushes.size()) {
    failAt(r, "sweep.push", "an index into pushes (" + std::to_string(s.pushes.size()) + " pushes)",
           std::to_string(s.sweep->push));
  }
  if (s.sweep->min_ns >= s.sweep->max_ns) {
    failAt(r, r.has("sweep.max_ns") ? "sweep.max_ns" : "sweep.min_ns", "min_ns < max_ns",
           formatNumber(s.sweep->min_ns) + " and " + formatNumber(s.sweep->max_ns));
  }
}

void checkStepping(const Reader& r, const ScenarioSpec& s) {
  // a recovery step while walking (the plan re-made around it) is not built
  if (s.stepping && s.walk) {
    failAt(r, "stepping", "no `walk` (a recovery step is taken from standing)", "both");
  }
}

/// The estimator's own validation, with nominal_period from the control period.
void checkEstimator(const Reader& r, const ScenarioSpec& s) {
  ComEstimatorConfig c = s.robot.comm.estimator;
  c.nominal_period = s.control_period_s;
  const std::string error = c.validate();
  if (!error.empty()) r.ctx().failMessage(r.nodeAt("estimator"), "estimator", error);
}

// ---------------------------------------------------------------------------------------------
// docs

std::string escapeCell(const std::string& cell) {
  std::string out;
  for (const char ch : cell) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

}  // namespace

ScenarioSpec readScenario(Reader& r, const Node& root, const std::string& default_name) {
  ScenarioSpec s;
  s.name = default_name;
  r.setRoot(root);
  if (!root.IsNull() && !root.IsMap()) {
    r.ctx().fail(root, "", "a map of scenario keys", describe(root));
  }
  // the sections, in document order
  readSection(r, root, "", topTable(), s);
  // defaults that are other keys' values
  if (s.model_location.empty()) s.model_location = r.ctx().file();
  if (s.robot_location.empty()) s.robot_location = r.ctx().file();
  s.nominal_com_height_given = r.has("estimator.nominal_com_height");
  if (!r.has("control_period_s")) s.control_period_s = s.timestep_s;
  if (!r.has("model_mismatch.seed")) s.model_mismatch.seed = s.seed;
  // then the checks across keys
  checkTiming(r, s);
  checkEvents(r, s);
  checkSweep(r, s);
  checkStepping(r, s);
  checkEstimator(r, s);
  return s;
}

const std::vector<SectionDoc>& scenarioSchema() {
  static const std::vector<SectionDoc> sections = [] {
    const ScenarioSpec d;
    return std::vector<SectionDoc>{
        topTable().doc("(document)", d),
        initialTable().doc("initial", d.initial),
        controllerTable().doc("controller", d),
        pushTable().doc("pushes[i]", PushRead{}),
        sensorsTable().doc("sensors", d.sensors),
        imuTable().doc("sensors.imu", d.sensors.imu),
        encoderTable().doc("sensors.encoders", d.sensors.encoders),
        forceTorqueTable().doc("sensors.ft", d.sensors.ft),
        faultTable().doc("sensors.faults[i]", ow::sim::SensorFault{}),
        estimatorTable().doc("estimator", d.robot.comm),
        fkmTable().doc("fkm", d.robot),
        comOffsetTable().doc("com_offset", d.robot.com_offset),
        mismatchTable().doc("model_mismatch", d.model_mismatch),
        expectBoundsTable().doc("expect.<metric>", ExpectBounds{}),
        sweepTable().doc("sweep", SweepSpec{}),
        walkTable().doc("walk", WalkSpec{}),
        steppingTable().doc("stepping", ow::walking::SteppingSpec{}),
    };
  }();
  return sections;
}

std::string markdownTable(const SectionDoc& section) {
  std::string out =
      "| key | type | unit | default | range | description |\n"
      "| --- | --- | --- | --- | --- | --- |\n";
  for (const KeyDoc& k : section.keys) {
    out.append("| `").append(k.key).append("` |");
    for (const std::string* cell : {&k.type, &k.unit, &k.default_value, &k.range, &k.description}) {
      out.append(" ").append(escapeCell(*cell)).append(" |");
    }
    out += "\n";
  }
  return out;
}

}  // namespace ow::scenarios
