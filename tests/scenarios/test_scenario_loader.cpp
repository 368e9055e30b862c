// Scenario loader: a full example is read with every value in place and the defaults filled in;
// every class of error (unknown key at depth, wrong type, out of range, force_n with impulse_ns,
// missing keys, YAML syntax) names the exact SOURCE:LINE:COLUMN and key path; --set overrides
// change the tree before validation and bad ones are reported with the override as the source.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ow/scenarios/scenario_loader.hpp"
#include "scratch_dir.hpp"

namespace {

using ow::scenarios::DcmSource;
using ow::scenarios::ExpectOp;
using ow::scenarios::FaultType;
using ow::scenarios::loadScenarioString;
using ow::scenarios::ScenarioError;
using ow::scenarios::ScenarioSpec;

// the complete example of docs/scenarios.md (keep the two in step)
const char* const kFullExample = R"(name: push_forward_40ns
description: 40 N s forward shove on the pelvis, estimated DCM in the loop
model: models/owcomm_humanoid.xml
duration_s: 4.0
timestep_s: 0.001
control_period_s: 0.001
settle_s: 0.5
max_lag_s: 0.05
initial:
  keyframe: stand
  joints: {torso_pitch: 0.05}
controller:
  dcm_source: estimated
  dcm_gain: 3.0
  hip_gain: 0.5
  cop_margin: 0.02
  velocity_cutoff_hz: 25
  legs: {kp: 3000, kd: 50}
  ankles: {kp: 2500, kd: 40}
  arms: {kp: 100, kd: 2}
pushes:
  - body: pelvis
    point: [0, 0, 0.05]
    start_s: 1.0
    duration_s: 0.1
    impulse_ns: [40, 0, 0]
  - body: torso
    start_s: 2.5
    force_n: [0, -150, 0]
sensors:
  imu:
    preset: mpu6050
    accel_noise_density: 0.004
    gyro_constant_bias: [0.001, 0, 0]
    rate_hz: 500
    latency_steps: 2
  encoders: {preset: absolute_19bit, noise_rad: 1.0e-5}
  ft: {preset: ideal}
  faults:
    - {type: imu_dropout, start_s: 3.0, duration_s: 0.05}
    - {type: gyro_bias_step, start_s: 3.2, magnitude: 0.01, axis: y}
    - {type: encoder_glitch, start_s: 3.5, duration_s: 0.01, magnitude: 0.02, joint: l_knee}
estimator:
  accel_noise_density: 0.004
  unmodeled_accel_density: 0.08
  nominal_com_height: 0.87
  dcm_height_mode: filtered_height
  M_q_I: [1, 0, 0, 0]
  M_p_I: [0.0, 0.0, 0.05]
  lever_arm_terms: true
  max_consecutive_rejections: 50
  commanded_uses_imu: false
model_mismatch:
  link_mass_scale: {torso: 1.05, l_foot: 0.95}
  mass_noise_rel: 0.02
lpf_cutoff_hz: 5
lpf_order: 2
seed: 7
expect:
  dcm_est_rmse_m: {max: 0.003}
  dcm_est_lag_s: {min: -0.005, max: 0.02}
  fell: false
)";

// what() of the ScenarioError that loading `text` (with `overrides`) throws; "" if none
std::string errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    loadScenarioString(text, "s.yaml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// true if `s` starts with `prefix` (prints both otherwise)
::testing::AssertionResult startsWith(const std::string& s, const std::string& prefix) {
  if (s.rfind(prefix, 0) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\n  message: " << s << "\n  expected prefix: " << prefix;
}

TEST(ScenarioLoader, FullExampleIsReadCompletely) {
  const ScenarioSpec s = loadScenarioString(kFullExample, "example.yaml");
  EXPECT_EQ(s.name, "push_forward_40ns");
  EXPECT_EQ(s.model, "models/owcomm_humanoid.xml");
  EXPECT_EQ(s.model_location, "example.yaml:3:8");
  EXPECT_DOUBLE_EQ(s.duration_s, 4.0);
  EXPECT_DOUBLE_EQ(s.control_period_s, 0.001);
  EXPECT_DOUBLE_EQ(s.max_lag_s, 0.05);
  EXPECT_DOUBLE_EQ(s.initial.joints.at("torso_pitch"), 0.05);
  EXPECT_EQ(s.dcm_source, DcmSource::kEstimated);
  EXPECT_DOUBLE_EQ(s.controller.hip_gain, 0.5);
  EXPECT_DOUBLE_EQ(s.controller.cop_margin, 0.02);
  EXPECT_DOUBLE_EQ(s.controller.velocity_cutoff_hz, 25.0);
  EXPECT_DOUBLE_EQ(s.controller.ankle_kp, 2500.0);
  EXPECT_DOUBLE_EQ(s.controller.arm_kd, 2.0);

  ASSERT_EQ(s.pushes.size(), 2u);
  // impulse → force = J / duration: 40 N s over 0.1 s = 400 N (exact in binary to 1 ulp)
  EXPECT_NEAR(s.pushes[0].force.x(), 400.0, 1e-12);
  EXPECT_NEAR(s.pushes[0].impulse().x(), 40.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.pushes[0].point.z(), 0.05);
  EXPECT_EQ(s.pushes[1].body, "torso");
  EXPECT_DOUBLE_EQ(s.pushes[1].duration, 0.1);  // default
  EXPECT_DOUBLE_EQ(s.pushes[1].force.y(), -150.0);

  EXPECT_EQ(s.sensors.imu.preset, "mpu6050");
  EXPECT_DOUBLE_EQ(s.sensors.imu.config.accelerometer.noise_density, 0.004);
  EXPECT_DOUBLE_EQ(s.sensors.imu.config.gyroscope.noise_density,  // unset = preset value
                   ow::sim::imu_presets::mpu6050().gyroscope.noise_density);
  EXPECT_DOUBLE_EQ(s.sensors.imu.config.gyroscope.constant_bias.x(), 0.001);
  EXPECT_EQ(s.sensors.imu.config.latency_steps, 2);
  EXPECT_DOUBLE_EQ(s.sensors.encoders.config.noise_sigma, 1.0e-5);
  EXPECT_EQ(s.sensors.encoders.preset, "absolute_19bit");
  EXPECT_EQ(s.sensors.ft.preset, "ideal");
  ASSERT_EQ(s.sensors.faults.size(), 3u);
  EXPECT_EQ(s.sensors.faults[1].type, FaultType::kGyroBiasStep);
  EXPECT_TRUE(std::isinf(s.sensors.faults[1].duration));  // a step lasts to the end
  EXPECT_EQ(s.sensors.faults[1].axis, 1);
  EXPECT_EQ(s.sensors.faults[2].joint, "l_knee");

  EXPECT_DOUBLE_EQ(s.robot.comm.estimator.accel_noise_density, 0.004);
  EXPECT_EQ(s.robot.comm.estimator.dcm_height_mode, ow::DcmHeightMode::kFilteredHeight);
  EXPECT_DOUBLE_EQ(s.robot.comm.estimator.M_p_I.z(), 0.05);
  EXPECT_EQ(s.robot.comm.estimator.max_consecutive_rejections, 50);
  EXPECT_DOUBLE_EQ(s.model_mismatch.link_mass_scale.at("l_foot"), 0.95);
  EXPECT_EQ(s.model_mismatch.seed, 7u);  // defaults to the scenario seed
  EXPECT_EQ(s.seed, 7u);

  ASSERT_EQ(s.expect.size(), 4u);
  EXPECT_EQ(s.expect[0].metric, "dcm_est_rmse_m");
  EXPECT_EQ(s.expect[0].op, ExpectOp::kMax);
  EXPECT_EQ(s.expect[1].op, ExpectOp::kMin);
  EXPECT_DOUBLE_EQ(s.expect[1].threshold, -0.005);
  EXPECT_EQ(s.expect[3].op, ExpectOp::kEquals);
  EXPECT_EQ(s.expect[3].threshold, 0.0);

  const ow::ComEstimatorConfig c = ow::scenarios::toEstimatorConfig(s);
  EXPECT_DOUBLE_EQ(c.nominal_period, 0.001);  // from the control period
  EXPECT_TRUE(c.use_imu);
  EXPECT_FALSE(ow::scenarios::toCommandedEstimatorConfig(s).use_imu);
}

TEST(ScenarioLoader, EmptyDocumentGivesTheDocumentedDefaults) {
  const ScenarioSpec s = loadScenarioString("", "scenarios/idle.yaml");
  const ow::ComEstimatorConfig library_defaults;
  EXPECT_EQ(s.name, "idle");
  EXPECT_EQ(s.robot_file, "robots/owcomm_humanoid.yaml");
  EXPECT_EQ(s.robot_location, "scenarios/idle.yaml");
  EXPECT_EQ(s.model, "");  // the robot description's
  EXPECT_EQ(s.model_location, "scenarios/idle.yaml");
  EXPECT_FALSE(s.nominal_com_height_given);
  EXPECT_DOUBLE_EQ(s.duration_s, 5.0);
  EXPECT_DOUBLE_EQ(s.timestep_s, 0.001);
  EXPECT_DOUBLE_EQ(s.control_period_s, 0.001);
  EXPECT_DOUBLE_EQ(s.settle_s, 0.5);
  EXPECT_DOUBLE_EQ(s.max_lag_s, 0.1);
  EXPECT_EQ(s.initial.keyframe, "");  // the robot description's
  EXPECT_EQ(s.dcm_source, DcmSource::kEstimated);
  EXPECT_DOUBLE_EQ(s.controller.dcm_gain, 3.0);
  EXPECT_DOUBLE_EQ(s.controller.hip_gain, 0.0);
  EXPECT_DOUBLE_EQ(s.controller.velocity_cutoff_hz, 20.0);
  EXPECT_DOUBLE_EQ(s.controller.leg_kp, 3000.0);
  EXPECT_DOUBLE_EQ(s.controller.ankle_kd, 50.0);
  EXPECT_TRUE(s.pushes.empty());
  EXPECT_EQ(s.sensors.imu.preset, "bmi088");
  EXPECT_EQ(s.sensors.encoders.preset, "icub_aea_12bit");
  EXPECT_EQ(s.sensors.ft.preset, "ati_axia80_m20");
  EXPECT_DOUBLE_EQ(s.robot.comm.estimator.accel_noise_density,
                   library_defaults.accel_noise_density);
  EXPECT_DOUBLE_EQ(s.lpf_cutoff_hz, 5.0);
  EXPECT_EQ(s.lpf_order, 2);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_TRUE(s.expect.empty());
  EXPECT_FALSE(s.sweep.has_value());
}

TEST(ScenarioLoader, SensorPresetComesFirstWhateverTheKeyOrder) {
  const ScenarioSpec s = loadScenarioString(
      "sensors:\n  imu: {accel_noise_density: 0.004, preset: mpu6050}\n"
      "  encoders: {bits: 14, preset: ideal}\n",
      "s.yaml");
  EXPECT_EQ(s.sensors.imu.preset, "mpu6050");
  EXPECT_EQ(s.sensors.imu.config.name, ow::sim::imu_presets::mpu6050().name);
  EXPECT_DOUBLE_EQ(s.sensors.imu.config.accelerometer.noise_density, 0.004);
  EXPECT_DOUBLE_EQ(s.sensors.imu.config.gyroscope.noise_density,
                   ow::sim::imu_presets::mpu6050().gyroscope.noise_density);
  EXPECT_EQ(s.sensors.encoders.config.bits_per_revolution, 14);
  // an override of the preset keeps the file's overrides
  const ScenarioSpec t = loadScenarioString("sensors:\n  imu: {gyro_noise_density: 0.001}\n",
                                            "t.yaml", {"sensors.imu.preset=ideal"});
  EXPECT_EQ(t.sensors.imu.config.name, ow::sim::imu_presets::ideal().name);
  EXPECT_DOUBLE_EQ(t.sensors.imu.config.gyroscope.noise_density, 0.001);
}

TEST(ScenarioLoader, MeanBoundsAreReadBesideTheWorstSeedOnes) {
  const ScenarioSpec s = loadScenarioString(
      "expect:\n  dcm_est_rmse_m: {max: 0.006, mean_max: 0.004}\n"
      "  dcm_est_lag_s: {min: -0.007, mean_min: -0.003, mean_max: 0.003}\n",
      "s.yaml");
  ASSERT_EQ(s.expect.size(), 5u);
  EXPECT_EQ(s.expect[0].op, ExpectOp::kMax);
  EXPECT_EQ(s.expect[1].op, ExpectOp::kMeanMax);
  EXPECT_DOUBLE_EQ(s.expect[1].threshold, 0.004);
  EXPECT_EQ(s.expect[3].op, ExpectOp::kMeanMin);
  EXPECT_EQ(s.expect[3].metric, "dcm_est_lag_s");
  EXPECT_DOUBLE_EQ(s.expect[4].threshold, 0.003);
}

TEST(ScenarioLoader, ControlPeriodDefaultsToTheTimestep) {
  EXPECT_DOUBLE_EQ(loadScenarioString("timestep_s: 0.002\n", "s.yaml").control_period_s, 0.002);
}

TEST(ScenarioLoader, SteppingIsReadAndRefusedBesideAWalk) {
  const ow::scenarios::ScenarioSpec s = loadScenarioString(
      "stepping: {swing_time: 0.4, trigger_margin: -0.01, max_steps: 3}\n", "s.yaml");
  ASSERT_TRUE(s.stepping.has_value());
  EXPECT_DOUBLE_EQ(s.stepping->swing_time, 0.4);
  EXPECT_DOUBLE_EQ(s.stepping->trigger_margin, -0.01);
  EXPECT_EQ(s.stepping->max_steps, 3);
  EXPECT_DOUBLE_EQ(s.stepping->reach, ow::walking::SteppingSpec{}.reach);
  EXPECT_FALSE(loadScenarioString("duration_s: 2\n", "s.yaml").stepping.has_value());
  // null is absent, so --set stepping=null turns a file's recovery step off
  EXPECT_FALSE(loadScenarioString("stepping: {}\n", "s.yaml", {"stepping=null"}).stepping);
  EXPECT_FALSE(loadScenarioString("walk: {steps: 2}\n", "s.yaml", {"walk=null"}).walk);
  EXPECT_EQ(errorOf("walk: {steps: 2}\nstepping: {}\n"),
            "s.yaml:2:11: stepping: expected no `walk` (a recovery step is taken from standing), "
            "got both");
  EXPECT_TRUE(startsWith(errorOf("stepping:\n  swing_time: 0\n"),
                         "s.yaml:2:15: stepping.swing_time: expected"));
}

TEST(ScenarioLoader, UnknownKeyAtDepthNamesLineColumnAndPath) {
  const std::string text =
      "duration_s: 2\nsensors:\n  imu:\n    preset: bmi088\n"
      "    acel_noise_density: 0.001\n";
  EXPECT_TRUE(startsWith(errorOf(text),
                         "s.yaml:5:5: sensors.imu.acel_noise_density: expected one of preset, "
                         "accel_noise_density,"));
  // long key lists get a suggestion instead of the list
  EXPECT_EQ(errorOf("estimator:\n  gyro_noise_densty: 1\n"),
            "s.yaml:2:3: estimator.gyro_noise_densty: expected a key of estimator "
            "(docs/scenarios.md), did you mean 'gyro_noise_density'?, got unknown key "
            "'gyro_noise_densty'");
  EXPECT_TRUE(startsWith(errorOf("pushes:\n  - start_s: 1\n    impulse_ns: [1, 0, 0]\n"
                                 "    bodyy: torso\n"),
                         "s.yaml:4:5: pushes[0].bodyy: expected one of body, point,"));
  EXPECT_EQ(errorOf("duration_s: 2\nexpect:\n  dcm_est_rmse_m: {max: 1, mean_maxx: 0.5}\n"),
            "s.yaml:3:28: expect.dcm_est_rmse_m.mean_maxx: expected one of max, min, mean_max, "
            "mean_min, got unknown key 'mean_maxx'");
  EXPECT_EQ(errorOf("expect:\n  dcm_est_rmse_m: 0.004\n"),
            "s.yaml:2:19: expect.dcm_est_rmse_m: expected a map of max, min, mean_max, mean_min, "
            "got 0.004");
  EXPECT_TRUE(
      startsWith(errorOf("expect:\n  dcm_est_lag_s: {mean_min: fast}\n"),
                 "s.yaml:2:29: expect.dcm_est_lag_s.mean_min: expected a finite number, got fast"));
  EXPECT_TRUE(startsWith(errorOf("expect:\n  dcm_est_rmse: {max: 1}\n"),
                         "s.yaml:2:3: expect.dcm_est_rmse: expected a key of expect "
                         "(docs/scenarios.md), did you mean 'dcm_est_rmse_m'?"));
}

TEST(ScenarioLoader, WrongTypeNamesWhatWasExpectedAndFound) {
  EXPECT_EQ(errorOf("estimator:\n  use_imu: maybe\n"),
            "s.yaml:2:12: estimator.use_imu: expected true or false, got maybe");
  EXPECT_EQ(errorOf("duration_s: \"5\"\n"),
            "s.yaml:1:13: duration_s: expected a number in (0, 3600], got \"5\" (a quoted string)");
  EXPECT_EQ(errorOf("pushes: {start_s: 1}\n"),
            "s.yaml:1:9: pushes: expected a sequence of pushes, got a map");
  EXPECT_EQ(errorOf("pushes:\n  - start_s: 1\n    force_n: [1, 2]\n"),
            "s.yaml:3:14: pushes[0].force_n: expected a sequence of 3 numbers [x, y, z], got a "
            "sequence of 2 items");
  EXPECT_EQ(errorOf("seed: 1.5\n"),
            "s.yaml:1:7: seed: expected an integer in [0, 18446744073709551615], got 1.5");
  EXPECT_EQ(errorOf("controller:\n  dcm_source: lpf\n"),
            "s.yaml:2:15: controller.dcm_source: expected one of true, estimated, raw, got lpf");
  EXPECT_EQ(errorOf("expect:\n  fell: {max: 0}\n"),
            "s.yaml:2:9: expect.fell: expected true or false, got a map");
  EXPECT_EQ(errorOf("- a\n- b\n"),
            "s.yaml:1:1: (document): expected a map of scenario keys, got a sequence of 2 items");
}

TEST(ScenarioLoader, OutOfRangeNamesTheRange) {
  EXPECT_EQ(errorOf("duration_s: 4000\n"),
            "s.yaml:1:13: duration_s: expected a number in (0, 3600], got 4000");
  EXPECT_EQ(errorOf("timestep_s: 0.05\n"),
            "s.yaml:1:13: timestep_s: expected a number in [0.0001, 0.01], got 0.05");
  EXPECT_EQ(errorOf("sensors:\n  faults:\n    - {type: imu_dropout, start_s: -1}\n"),
            "s.yaml:3:36: sensors.faults[0].start_s: expected a number >= 0, got -1");
  EXPECT_EQ(errorOf("lpf_order: 4\n"),
            "s.yaml:1:12: lpf_order: expected an integer in [2, 2], got 4");
  // cross-field: reported at the later-read key
  EXPECT_EQ(errorOf("timestep_s: 0.001\ncontrol_period_s: 0.002\n"),
            "s.yaml:2:19: control_period_s: expected timestep_s = 0.001 (the harness runs the "
            "controller at the physics rate), got 0.002");
  EXPECT_EQ(errorOf("duration_s: 2\npushes:\n  - {start_s: 3, impulse_ns: [1, 0, 0]}\n"),
            "s.yaml:3:15: pushes[0].start_s: expected a time before duration_s = 2, got 3");
  EXPECT_EQ(errorOf("estimator:\n  M_q_I: [1, 0, 0, 0.1]\n"),
            "s.yaml:2:10: estimator.M_q_I: expected a unit quaternion [w, x, y, z], got norm "
            "1.00499");
}

TEST(ScenarioLoader, FaultTypesCheckTheirOwnKeysAndMagnitudes) {
  const std::string f = "sensors:\n  faults:\n    - ";
  // defaults by type: a spike or bit flip one tick (duration 0), a clock jump to the end
  ScenarioSpec s = loadScenarioString(
      f + "{type: gyro_spike, start_s: 1, magnitude: 1000}\n    - {type: stamp_jump, start_s: 1, "
          "magnitude: 0.05}\n    - {type: ft_dropout, start_s: 1, side: left}\n",
      "s.yaml");
  ASSERT_EQ(s.sensors.faults.size(), 3u);
  EXPECT_EQ(s.sensors.faults[0].duration, 0.0);
  EXPECT_TRUE(std::isinf(s.sensors.faults[1].duration));
  EXPECT_EQ(s.sensors.faults[2].side, ow::sim::SensorFault::Side::kLeft);
  EXPECT_EQ(s.sensors.faults[2].duration, 0.1);
  // a magnitude beyond its type's range, one given to a type without one
  EXPECT_EQ(errorOf(f + "{type: encoder_glitch, start_s: 1, magnitude: 20, joint: l_knee}\n"),
            "s.yaml:3:53: sensors.faults[0].magnitude: expected a number in [-10, 10] rad "
            "(encoder_glitch), got 20");
  EXPECT_EQ(errorOf(f + "{type: ft_dropout, start_s: 1, magnitude: 2}\n"),
            "s.yaml:3:49: sensors.faults[0].magnitude: expected no magnitude (ft_dropout), got 2");
  // keys only some types take
  EXPECT_EQ(errorOf(f + "{type: encoder_stuck, start_s: 1}\n"),
            "s.yaml:3:7: sensors.faults[0]: expected a joint key (encoder_stuck), got a fault "
            "without it");
  EXPECT_EQ(errorOf(f + "{type: gyro_spike, start_s: 1, side: left}\n"),
            "s.yaml:3:38: sensors.faults[0].side: expected no side (only ft_dropout and "
            "ft_saturation), got a side");
  EXPECT_EQ(errorOf(f + "{type: gyro_bit_flip, start_s: 1, bit: 63}\n"),
            "s.yaml:3:46: sensors.faults[0].bit: expected an integer in [52, 62], got 63");
  EXPECT_EQ(errorOf("check_seeds: 0\n"),
            "s.yaml:1:14: check_seeds: expected an integer in [1, 64], got 0");
}

TEST(ScenarioLoader, ForceAndImpulseTogetherIsOneError) {
  const std::string text =
      "pushes:\n  - body: torso\n    start_s: 1.0\n    force_n: [100, 0, 0]\n"
      "    impulse_ns: [10, 0, 0]\n";
  EXPECT_EQ(errorOf(text),
            "s.yaml:5:5: pushes[0].impulse_ns: expected exactly one of force_n and impulse_ns, "
            "got both");
  EXPECT_EQ(errorOf("pushes:\n  - body: torso\n    start_s: 1.0\n"),
            "s.yaml:2:5: pushes[0]: expected one of force_n [fx, fy, fz] or impulse_ns [Jx, Jy, "
            "Jz], got a push with neither");
  EXPECT_EQ(errorOf("pushes:\n  - {impulse_ns: [1, 0, 0]}\n"),
            "s.yaml:2:5: pushes[0]: expected a start_s key, got a push without it");
}

TEST(ScenarioLoader, DuplicateKeyIsAnError) {
  EXPECT_EQ(errorOf("seed: 1\nseed: 2\n"),
            "s.yaml:2:1: seed: expected each key once, got a duplicate of 'seed'");
}

TEST(ScenarioLoader, YamlSyntaxErrorCarriesTheParserPosition) {
  EXPECT_EQ(errorOf("duration_s: 2\npushes: [1, 2\nseed: 3\n"),
            "s.yaml:3:5: (document): expected valid YAML, got a syntax error: end of sequence "
            "flow not found");
  EXPECT_TRUE(startsWith(errorOf("a: b: c\n"), "s.yaml:1:5: (document): expected valid YAML"));
}

TEST(ScenarioLoader, OverridesChangeTheTreeBeforeValidation) {
  const ScenarioSpec s = loadScenarioString(
      kFullExample, "example.yaml",
      {"pushes[0].impulse_ns=[30,0,0]", "estimator.accel_noise_density=0.002", "seed=4",
       "controller.dcm_source=raw", "pushes[2]={start_s: 3.5, impulse_ns: [0, 5, 0]}",
       "sensors.imu.preset=ideal", "expect.fell=true"});
  EXPECT_NEAR(s.pushes[0].force.x(), 300.0, 1e-12);  // 30 N s / 0.1 s
  EXPECT_DOUBLE_EQ(s.robot.comm.estimator.accel_noise_density, 0.002);
  EXPECT_EQ(s.seed, 4u);
  EXPECT_EQ(s.dcm_source, DcmSource::kRaw);
  ASSERT_EQ(s.pushes.size(), 3u);
  EXPECT_EQ(s.pushes[2].body, "pelvis");  // default
  EXPECT_NEAR(s.pushes[2].force.y(), 50.0, 1e-12);
  EXPECT_EQ(s.sensors.imu.preset, "ideal");
  EXPECT_EQ(s.expect.back().threshold, 1.0);
  EXPECT_EQ(s.overrides.size(), 7u);

  // sections the file does not have are created
  const ScenarioSpec t = loadScenarioString("duration_s: 1\n", "t.yaml",
                                            {"estimator.gravity=9.8", "initial.joints.l_knee=0.6"});
  EXPECT_DOUBLE_EQ(t.robot.comm.estimator.gravity, 9.8);
  EXPECT_DOUBLE_EQ(t.initial.joints.at("l_knee"), 0.6);
}

TEST(ScenarioLoader, BadOverridesAreReportedWithTheOverrideAsSource) {
  const std::string file = "pushes:\n  - {start_s: 1, impulse_ns: [10, 0, 0]}\n";
  // value columns count in the --set argument
  EXPECT_EQ(errorOf(file, {"duration_s=4000"}),
            "<--set duration_s=4000>:1:12: duration_s: expected a number in (0, 3600], got 4000");
  EXPECT_EQ(errorOf(file, {"pushes[0].impulse_ns=[30,0]"}),
            "<--set pushes[0].impulse_ns=[30,0]>:1:22: pushes[0].impulse_ns: expected a sequence "
            "of 3 numbers [x, y, z], got a sequence of 2 items");
  EXPECT_EQ(errorOf(file, {"pushes[0].impulse_ns=[30,0,abc]"}),
            "<--set pushes[0].impulse_ns=[30,0,abc]>:1:28: pushes[0].impulse_ns[2]: expected a "
            "number in [-10000, 10000], got abc");
  // unknown keys point at the key segment
  EXPECT_EQ(errorOf(file, {"estimator.bogus=1"}),
            "<--set estimator.bogus=1>:1:11: estimator.bogus: expected a key of estimator "
            "(docs/scenarios.md), got unknown key 'bogus'");
  // a conflict the override creates is the override's fault
  EXPECT_EQ(errorOf(file, {"pushes[0].force_n=[1,0,0]"}),
            "<--set pushes[0].force_n=[1,0,0]>:1:11: pushes[0].force_n: expected exactly one of "
            "force_n and impulse_ns, got both");
  EXPECT_EQ(errorOf(file, {"pushes[1]={impulse_ns: [1, 0, 0]}"}),
            "<--set pushes[1]={impulse_ns: [1, 0, 0]}>:1:11: pushes[1]: expected a start_s key, "
            "got a push without it");
  // the path itself
  EXPECT_EQ(errorOf(file, {"pushes[5].start_s=1"}),
            "<--set pushes[5].start_s=1>:1:7: pushes[5]: expected an index in [0, 1] (1 appends), "
            "got 5");
  EXPECT_EQ(errorOf(file, {"seed"}), "<--set seed>:1:1: seed: expected KEY.PATH=VALUE, got no '='");
  EXPECT_EQ(errorOf(file, {"pushes.x=1"}),
            "<--set pushes.x=1>:1:8: pushes.x: expected 'pushes' to be a map, got a sequence of 1 "
            "item");
  EXPECT_TRUE(
      startsWith(errorOf(file, {"pushes[0.start_s=1"}), "<--set pushes[0.start_s=1>:1:7: "));
  EXPECT_TRUE(startsWith(errorOf(file, {"seed=[1"}), "<--set seed=[1>:1:"));
  // the file is still checked; its errors keep the file as the source
  EXPECT_EQ(errorOf("duration_s: 4000\n", {"seed=3"}),
            "s.yaml:1:13: duration_s: expected a number in (0, 3600], got 4000");
  // a later override of a whole subtree owns everything in it
  EXPECT_EQ(errorOf(file, {"pushes[0].start_s=2", "pushes[0]={start_s: -1, impulse_ns: [1,0,0]}"}),
            "<--set pushes[0]={start_s: -1, impulse_ns: [1,0,0]}>:1:21: pushes[0].start_s: "
            "expected a number >= 0, got -1");
}

TEST(ScenarioLoader, FileLoaderUsesThePathAndStem) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "owcomm_test_scenario_loader";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "tiny_push.yaml";
  {
    std::ofstream out(file);
    out << "duration_s: 1\nsettle_s: 2\n";
  }
  try {
    ow::scenarios::loadScenarioFile(file);
    ADD_FAILURE() << "settle_s after the end must be rejected";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ":2:11: settle_s: expected a time before duration_s = 1, got 2");
  }
  {
    std::ofstream out(file);
    out << "duration_s: 1\n";
  }
  const ScenarioSpec s = ow::scenarios::loadScenarioFile(file);
  EXPECT_EQ(s.name, "tiny_push");
  EXPECT_EQ(s.source_path, file);
  EXPECT_THROW(ow::scenarios::loadScenarioFile(dir / "missing.yaml"), ScenarioError);
  std::filesystem::remove_all(dir);
}

// The robot description resolves next to the scenario, then under the root; its model relative
// to the description; a scenario's `model` replaces it, resolved like the description.
TEST(ScenarioLoader, RobotAndModelPathsResolveNextToTheFileThenTheRepoRoot) {
  ow::test::ScratchDir root("owcomm_test_model_path");
  std::filesystem::create_directories(root.path() / "models");
  std::filesystem::create_directories(root.path() / "robots");
  std::filesystem::create_directories(root.path() / "scenarios");
  const std::filesystem::path model = root.file("models/robot.xml", "<mujoco/>");
  root.file("robots/r.yaml", "name: r\nmodel: ../models/robot.xml\n");
  ScenarioSpec s = loadScenarioString("robot: robots/r.yaml\n", "s.yaml");
  s.source_path = root.path() / "scenarios" / "s.yaml";
  EXPECT_EQ(ow::scenarios::resolveRobot(s, root.path()).spec.name, "r");
  EXPECT_EQ(ow::scenarios::resolveModelPath(s, root.path()), model);
  const std::filesystem::path local = root.file("scenarios/local.xml", "<mujoco/>");
  s.model = "local.xml";
  EXPECT_EQ(ow::scenarios::resolveModelPath(s, root.path()), std::filesystem::absolute(local));
  s.model = "nowhere.xml";
  s.model_location = "s.yaml:2:8";
  try {
    ow::scenarios::resolveModelPath(s, root.path());
    ADD_FAILURE() << "a missing model must be rejected";
  } catch (const ScenarioError& e) {
    EXPECT_TRUE(startsWith(e.what(), "s.yaml:2:8: model: expected an existing MJCF file"))
        << e.what();
  }
  s.robot_file = "robots/none.yaml";
  try {
    ow::scenarios::resolveRobot(s, root.path());
    ADD_FAILURE() << "a missing robot description must be rejected";
  } catch (const ScenarioError& e) {
    EXPECT_TRUE(startsWith(e.what(), "s.yaml:1:8: robot: expected an existing robot description"))
        << e.what();
  }
}

}  // namespace
