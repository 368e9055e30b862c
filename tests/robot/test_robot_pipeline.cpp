// The robot-side pipeline on its own (no simulator): a standing biped's CoM on the floor, the
// re-anchoring policy, the commanded robot, and every bad input getting a status and never a NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "biped.hpp"
#include "ow/estimator/kinematics/center_of_mass.hpp"
#include "ow/robot/robot_pipeline.hpp"

namespace ow {
namespace {

RobotPipelineConfig bipedConfig(BaseOrientationSource source = BaseOrientationSource::kFused,
                                bool com_offset = false, bool level_floor = true) {
  RobotPipelineConfig c;
  c.base_orientation = source;
  c.level_floor = level_floor;
  c.com_offset.enabled = com_offset;
  c.comm.estimator.nominal_com_height = 0.85;
  // 12-bit encoders: LSB²/12, finite differences at 1 kHz
  const double lsb = 2.0 * 3.14159265358979323846 / 4096.0;
  c.joint_angle_variance = lsb * lsb / 12.0;
  c.joint_velocity_variance = 2.0 * c.joint_angle_variance / 1e-6;
  return c;
}

/// A biped standing still on both feet, IMU level: the pipeline, its input and the tick count.
struct Standing {
  explicit Standing(BaseOrientationSource source = BaseOrientationSource::kFused,
                    bool com_offset = false, bool level_floor = true)
      : model(test::bipedModel(), test::bipedDescription(), test::bipedJoints(),
              bipedConfig(source, com_offset, level_floor)),
        pipeline(model),
        in(model.makeInput()) {
    setLoads(0.5, 0.5);
  }
  void setLoads(double left, double right) {
    const double w = test::bipedMass() * 9.81;
    // at the soles' centres (2 cm ahead of the sensors): no compliance tilt
    in.ankle_wrench = {test::ankleWrench(left * w, 0.02), test::ankleWrench(right * w, 0.02)};
  }
  const RobotOutput& tick() {
    in.stamp = 1e-3 * static_cast<double>(++ticks);
    return pipeline.update(in);
  }
  void run(int n, const std::function<void()>& each = {}) {
    for (int k = 0; k < n; ++k) {
      if (each) each();
      tick();
    }
  }
  RobotPipelineModel model;
  RobotPipeline pipeline;
  RobotInput in;
  int ticks = 0;
};

/// The standing biped's CoM in W: the base 0.98 m above the floor, origin midway between the
/// sole centres (0.02 m ahead of the ankles).
Eigen::Vector3d standingCom() {
  const RobotModel& robot = *test::bipedModel();
  KinematicsData data(robot);
  Eigen::Matrix4d W_T_B = Eigen::Matrix4d::Identity();
  W_T_B.topRightCorner<3, 1>() = Eigen::Vector3d(-0.02, 0.0, 0.98);
  return centerOfMass(robot, data, W_T_B, Eigen::VectorXd::Zero(robot.nq()));
}

/// Every output and every piece of state that could hold a NaN is finite.
void expectFinite(const RobotPipeline& p) {
  const RobotOutput& o = p.output();
  EXPECT_TRUE(o.W_T_B.allFinite() && o.W_v_B.allFinite() && o.W_T_M.allFinite() &&
              o.W_v_M.allFinite() && o.W_T_Mc.allFinite() && o.W_v_Mc.allFinite());
  ASSERT_NE(o.real, nullptr);
  EXPECT_TRUE(o.real->pose.allFinite() && o.real->dcm.allFinite() &&
              o.real->dcm_covariance.allFinite() && o.real->twist.allFinite());
  EXPECT_TRUE(o.commanded->dcm.allFinite() && o.commanded->dcm_covariance.allFinite());
  for (const FootState& f : o.feet) {
    EXPECT_TRUE(std::isfinite(f.load) && f.F_p_cop.allFinite() && f.W_p_cop.allFinite() &&
                f.F_tilt.allFinite());
  }
  EXPECT_TRUE(p.attitude().baseOrientation().allFinite());
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(p.realOdometry().footPosition(i).allFinite());
    EXPECT_TRUE(p.realOdometry().footOrientation(i).allFinite());
  }
}

TEST(RobotPipeline, StandingBipedPutsItsFeetOnTheFloorAndItsCoMAboveThem) {
  for (BaseOrientationSource source : {BaseOrientationSource::kFused, BaseOrientationSource::kImu,
                                       BaseOrientationSource::kStanceFoot}) {
    Standing s(source);
    const RobotOutput& first = s.tick();
    EXPECT_TRUE(first.status.has(RobotFlag::kFeetPlaced));
    // soles on z = 0: the foot origins 0.08 m above, 0.1 m either side, 0.02 m behind the origin
    EXPECT_LT(
        (s.pipeline.realOdometry().footPosition(0) - Eigen::Vector3d(-0.02, 0.1, 0.08)).norm(),
        1e-12);
    EXPECT_LT(
        (s.pipeline.realOdometry().footPosition(1) - Eigen::Vector3d(-0.02, -0.1, 0.08)).norm(),
        1e-12);
    s.run(1000);
    const RobotOutput& o = s.pipeline.output();
    const Eigen::Vector3d c = standingCom();
    // exact joints and a level IMU: the kinematic CoM to rounding, the filtered one and the DCM
    // to the filter's convergence (1 s)
    EXPECT_LT((o.W_T_M.topRightCorner<3, 1>() - c).norm(), 1e-12);
    EXPECT_LT((o.real->pose.head<3>() - c).norm(), 1e-4);
    EXPECT_LT((o.real->dcm - c).head<2>().norm(), 1e-4);
    EXPECT_LT((o.W_T_Mc.topRightCorner<3, 1>() - c).norm(), 1e-12);
    EXPECT_TRUE(o.feet[0].flat && o.feet[1].flat);
    EXPECT_NEAR(o.feet[0].W_p_cop.z(), 0.0, 1e-12);  // the CoP lies on the floor
    EXPECT_TRUE(o.status.bits() == 0) << o.status.bits();
    EXPECT_TRUE(o.real_status.clean()) << o.real_status.bits();
    expectFinite(s.pipeline);
  }
}

TEST(RobotPipeline, CommandedRobotFollowsTheCommandedJoints) {
  Standing s;
  s.in.q_cmd[0] = 0.2;  // right hip pitched forward in the command only
  s.run(10);
  const RobotOutput& o = s.pipeline.output();
  const RobotModel& robot = *test::bipedModel();
  // the commanded CoM through the same anchoring: a swung leg moves it, the real one stays
  EXPECT_GT((o.W_T_Mc.topRightCorner<3, 1>() - o.W_T_M.topRightCorner<3, 1>()).norm(), 1e-3);
  EXPECT_LT((o.W_T_M.topRightCorner<3, 1>() - standingCom()).norm(), 1e-12);
  EXPECT_GT(robot.total_mass, 0.0);
}

TEST(RobotPipeline, EveryBadInputGetsAStatusAndNeverANan) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Standing s;
  s.run(300);
  const Eigen::Vector3d c0 = s.pipeline.output().real->pose.head<3>();
  struct Case {
    const char* what;
    std::function<void(RobotInput&)> spoil;
    RobotFlag flag;
  };
  const Case cases[] = {
      {"NaN joint angle", [&](RobotInput& in) { in.q[1] = nan; },
       RobotFlag::kJointPositionRejected},
      {"Inf joint velocity", [&](RobotInput& in) { in.dq[5] = INFINITY; },
       RobotFlag::kJointVelocityRejected},
      {"NaN commanded joint", [&](RobotInput& in) { in.q_cmd[2] = nan; },
       RobotFlag::kCommandedRejected},
      {"NaN left wrench", [&](RobotInput& in) { in.ankle_wrench[0][2] = nan; },
       RobotFlag::kWrenchRejected},
      // finite but corrupt: an exponent bit flipped (beyond the sensor's range or full scale)
      {"left wrench beyond its range", [&](RobotInput& in) { in.ankle_wrench[0][2] = -1.4e306; },
       RobotFlag::kWrenchRejected},
      {"gyro bit flip", [&](RobotInput& in) { in.imu.angular_velocity.x() = 1.4e306; },
       RobotFlag::kGyroMissing},
      {"both feet unloaded",
       [&](RobotInput& in) {
         in.ankle_wrench = {Wrench::Zero(), Wrench::Zero()};
       },
       RobotFlag::kNoStanceFoot},
      {"torque on an unloaded foot",
       [&](RobotInput& in) {
         in.ankle_wrench[1] = Wrench::Zero();
         in.ankle_wrench[1][3] = 15.0;
         in.ankle_wrench[0] = test::ankleWrench(test::bipedMass() * 9.81);
       },
       RobotFlag::kTimestampRejected /* no flag of its own: checked below */},
      {"IMU dropout",
       [&](RobotInput& in) {
         in.imu.angular_velocity.setConstant(nan);
         in.imu.linear_acceleration.setConstant(nan);
         in.imu.orientation = Quaternion(nan, nan, nan, nan);
       },
       RobotFlag::kGyroMissing},
  };
  for (const Case& bad : cases) {
    SCOPED_TRACE(bad.what);
    const RobotInput good = s.in;
    for (int k = 0; k < 20; ++k) {
      bad.spoil(s.in);
      const RobotOutput& o = s.tick();
      if (bad.flag != RobotFlag::kTimestampRejected) {
        EXPECT_TRUE(o.status.has(bad.flag)) << o.status.bits();
      } else {
        EXPECT_FALSE(o.feet[1].loaded);
        EXPECT_EQ(o.feet[1].F_p_cop, Eigen::Vector3d::Zero());
      }
      EXPECT_FALSE(o.status.has(RobotFlag::kFootReanchored));
      expectFinite(s.pipeline);
    }
    s.in = good;
    s.run(300);  // the good inputs again: back to standing
    EXPECT_LT((s.pipeline.output().real->pose.head<3>() - c0).norm(), 2e-3);
    EXPECT_FALSE(s.pipeline.output().status.has(RobotFlag::kFootReanchored));
  }
}

TEST(RobotPipeline, TimestampGoingBackIsRejectedAndChangesNothing) {
  Standing a, b;
  a.run(100);
  b.run(100);
  // b sees a tick stamped before its last one, with different measurements: rejected whole
  RobotInput stale = b.in;
  stale.stamp = 0.05;
  stale.q.setConstant(0.3);
  stale.imu.angular_velocity.setConstant(1.0);
  const RobotOutput before = b.pipeline.output();
  const RobotOutput& o = b.pipeline.update(stale);
  EXPECT_TRUE(o.status.has(RobotFlag::kTimestampRejected));
  EXPECT_FALSE(o.status.accepted());
  EXPECT_TRUE(o.real_status.has(UpdateFlag::kTimestampNotIncreasing));
  EXPECT_EQ(o.W_T_M, before.W_T_M);
  stale.stamp = nan("");
  EXPECT_TRUE(b.pipeline.update(stale).real_status.has(UpdateFlag::kTimestampInvalid));
  stale.stamp = b.in.stamp;  // a repeat of the last stamp
  EXPECT_TRUE(b.pipeline.update(stale).status.has(RobotFlag::kTimestampRejected));
  // afterwards both pipelines give the same outputs to the bit
  a.in.q[0] = b.in.q[0] = 0.01;
  a.run(50);
  b.run(50);
  EXPECT_EQ(a.pipeline.output().real->dcm, b.pipeline.output().real->dcm);
  EXPECT_EQ(a.pipeline.output().real->pose_covariance, b.pipeline.output().real->pose_covariance);
  EXPECT_EQ(a.pipeline.attitude().baseOrientation(), b.pipeline.attitude().baseOrientation());
}

// Found by fuzz/robot_tick (full mode): one sample stamped 1e300 s was accepted (finite,
// increasing) and the fused attitude propagated over 1e300 s was not finite; every later (true)
// stamp was then behind it and rejected for ever. Now the gap is not propagated over (one
// nominal period), and after the CoMM's max_consecutive_rejections (100) increasing stamps behind
// it the clock is taken as restarted: the CoM estimators start again and the pipeline is back on
// the kinematics.
TEST(RobotPipeline, StampFarAheadIsNotPropagatedOverAndTheTrueClockComesBack) {
  Standing b;
  b.run(200);
  RobotInput far = b.in;
  far.stamp = 1e300;
  const RobotOutput& o = b.pipeline.update(far);
  EXPECT_TRUE(o.status.has(RobotFlag::kTimestampGap));
  expectFinite(b.pipeline);
  int restarted_at = -1;
  for (int k = 1; k <= 300; ++k) {
    const RobotOutput& t = b.tick();
    expectFinite(b.pipeline);
    if (t.status.has(RobotFlag::kClockRestarted)) restarted_at = k;
    if (k < 100) {
      EXPECT_TRUE(t.real_status.has(UpdateFlag::kTimestampNotIncreasing)) << k;
    }
  }
  EXPECT_EQ(restarted_at, 100);
  const RobotOutput& last = b.pipeline.output();
  EXPECT_TRUE(last.status.accepted());
  EXPECT_TRUE(last.real_status.accepted());
  EXPECT_LT((last.real->pose.head<3>() - last.W_T_M.topRightCorner<3, 1>()).norm(), 1e-3);
  EXPECT_LT((last.W_T_M.topRightCorner<3, 1>() - standingCom()).norm(), 1e-3);
}

// Found by fuzz/robot_tick (full mode): a first sample whose joints are NaN returned before the
// CoM estimators ran, with null estimate pointers (a caller reading *out.real crashed) and
// clean CoMM statuses. The estimates exist from construction, flagged not_initialized.
TEST(RobotPipeline, FirstSampleWithoutJointsHasEstimatesFlaggedNotInitialized) {
  Standing b;
  ASSERT_NE(b.pipeline.output().real, nullptr);
  b.in.q[1] = nan("");
  const RobotOutput& o = b.tick();
  EXPECT_TRUE(o.status.has(RobotFlag::kJointPositionRejected));
  ASSERT_NE(o.real, nullptr);
  ASSERT_NE(o.commanded, nullptr);
  EXPECT_TRUE(o.real_status.has(UpdateFlag::kNotInitialized));
  EXPECT_TRUE(o.commanded_status.has(UpdateFlag::kNotInitialized));
  b.in.q[1] = 0.0;
  b.run(100);
  EXPECT_TRUE(b.pipeline.output().real_status.clean());
  EXPECT_LT((b.pipeline.output().real->pose.head<3>() - standingCom()).norm(), 1e-3);
}

// fault_stamp_jump (seed 5): the clock jumped 50 ms ahead while the robot stood, and the fused
// attitude integrated one gyro sample (here 0.18 rad/s) over the 51 ms with that sample's own
// noise: 9 mrad off with 0.1 mrad of standard deviation, the flat foot gated for good. Over a
// gap the rate between is unknown (kGapRateStddev): the foot pulls the attitude back.
TEST(RobotPipeline, ClockJumpDoesNotLockTheFusedAttitudeOut) {
  Standing b;
  b.run(300);
  b.ticks += 50;  // the next stamp 51 ms after the last
  b.in.imu.angular_velocity = Eigen::Vector3d(0.0, 0.18, 0.0);
  b.tick();
  b.in.imu.angular_velocity.setZero();
  b.run(200);
  // without the gap's rate uncertainty: 9.2 mrad off after 0.2 s, every foot measurement gated
  const double after = Eigen::AngleAxisd(b.pipeline.attitude().baseOrientation()).angle();
  EXPECT_LT(after, 1e-3) << "still " << after << " rad off after 0.2 s";
  EXPECT_FALSE(b.pipeline.output().status.has(RobotFlag::kAttitudeRestarted));
}

// A knee reading beyond its URDF range [-0.1, 2.5] rad by more than joint_limit_margin (0.1 rad)
// is no measurement: the tick's kinematics are rejected and flagged, the outputs hold; a reading
// within the margin (MuJoCo's soft limits overshoot a little) is used.
TEST(RobotPipeline, JointAngleFarBeyondItsLimitsIsRejected) {
  Standing b;
  b.run(100);
  const Eigen::Matrix4d held = b.pipeline.output().W_T_M;
  b.in.q[1] = 2.7;  // r_knee
  const RobotOutput& o = b.tick();
  EXPECT_TRUE(o.status.has(RobotFlag::kJointPositionImplausible));
  EXPECT_FALSE(o.status.has(RobotFlag::kJointPositionRejected));
  EXPECT_EQ(o.W_T_M, held);
  // back to clean: the kinematic velocity after the skipped tick is downweighted for a while
  // (69 ticks measured, as after a NaN joint)
  b.in.q[1] = 0.0;
  int k = 0;
  while (k < 1000 && !b.tick().real_status.clean()) ++k;
  EXPECT_LT(k, 200);
  EXPECT_LT((b.pipeline.output().real->pose.head<3>() - standingCom()).norm(), 1e-3);
  b.in.q[1] = -0.15;  // within the margin below -0.1
  EXPECT_FALSE(b.tick().status.has(RobotFlag::kJointPositionImplausible));
  RobotPipelineConfig bad = bipedConfig();
  bad.joint_limit_margin = -1.0;
  EXPECT_THROW(
      RobotPipelineModel(test::bipedModel(), test::bipedDescription(), test::bipedJoints(), bad),
      std::invalid_argument);
}

// A stalled clock (the same stamp 300 times) is never taken for a restarted one.
TEST(RobotPipeline, StalledClockIsRejectedWithoutARestart) {
  Standing b;
  b.run(100);
  for (int k = 0; k < 300; ++k) {
    const RobotOutput& o = b.pipeline.update(b.in);
    EXPECT_TRUE(o.status.has(RobotFlag::kTimestampRejected));
    EXPECT_FALSE(o.status.has(RobotFlag::kClockRestarted));
  }
  EXPECT_TRUE(b.tick().status.accepted());
}

/// Lifts the right foot for 300 ticks, swinging it 0.2 rad forward at the hip and 0.1 rad at the
/// knee (the left foot carries the robot), then lands it there; `glitch` adds a knee encoder
/// glitch of that size from 3 ticks before the landing to 5 after; from `left_lifts` ticks after
/// the landing on (if ≥ 0) the left foot carries nothing. Returns the tick the foot was
/// re-anchored at (relative to the landing) and the right foot's anchor then.
struct Landing {
  int reanchored_at = -1000;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  Eigen::Vector3d kinematic = Eigen::Vector3d::Zero();  // where the kinematics put it on landing
  // at the end: the right sole's centre in W and its anchored orientation
  Eigen::Vector3d sole_centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
  bool gated_after_landing = false;  // the real CoMM gated the kinematic position after landing
};

Landing landRightFoot(double glitch, bool level_floor = true, int left_lifts = -1) {
  Standing s(BaseOrientationSource::kFused, false, level_floor);
  s.run(300);
  const int land = 300, swing_ticks = 200;
  Landing out;
  for (int k = 0; k < land + 200; ++k) {
    // a smooth swing (half a cosine over 0.2 s) with its joint rates, then held
    const double x = std::min(1.0, static_cast<double>(k) / swing_ticks);
    const double phase = 0.5 * (1.0 - std::cos(M_PI * x));
    const double rate =
        k < swing_ticks ? 0.5 * M_PI / (1e-3 * swing_ticks) * std::sin(M_PI * x) : 0;
    s.in.q[0] = -0.2 * phase;  // right hip pitch, foot forward
    s.in.q[1] = 0.1 * phase;   // right knee
    s.in.dq[0] = -0.2 * rate;
    s.in.dq[1] = 0.1 * rate;
    const bool left_lifted = left_lifts >= 0 && k >= land + left_lifts;
    s.setLoads(left_lifted ? 0.0 : 1.0, k < land ? 0.0 : 0.4);
    if (k >= land - 3 && k <= land + 5) s.in.q[1] += glitch;
    const RobotOutput& o = s.tick();
    if (o.status.has(RobotFlag::kFootReanchored) && out.reanchored_at == -1000) {
      out.reanchored_at = k - land;
      out.anchor = s.pipeline.realOdometry().footPosition(1);
    }
    if (k > land && o.real_status.has(UpdateFlag::kPositionGated)) out.gated_after_landing = true;
    if (k == land + 10) {
      const Eigen::Matrix4d& T = o.W_T_B;
      out.kinematic = T.topLeftCorner<3, 3>() * s.pipeline.realOdometry().B_p_foot(1) +
                      T.topRightCorner<3, 1>();
    }
    expectFinite(s.pipeline);
  }
  const LegOdometry& odometry = s.pipeline.realOdometry();
  out.orientation = odometry.footOrientation(1);
  out.sole_centre =
      odometry.footPosition(1) + out.orientation * test::bipedDescription().feet[1].soleCentre();
  return out;
}

TEST(RobotPipeline, LandedFootIsReanchoredWhereTheKinematicsPutIt) {
  // without level_floor: the re-anchoring alone (the next test puts the foot on the floor)
  const Landing l = landRightFoot(0.0, false);
  EXPECT_EQ(l.reanchored_at, 0);
  // it landed 0.2 rad of hip and 0.1 of knee ahead of where it lifted (≈ 12 cm): there it is
  // anchored
  EXPECT_GT(l.anchor.x(), 0.05);
  EXPECT_LT((l.anchor - l.kinematic).norm(), 1e-6);
}

TEST(RobotPipeline, LandedFootIsLevelledOntoTheFloorItStartedOn) {
  // the foot lands where the swung leg puts it, tilted and off the floor; once it is flat it is
  // levelled and, with level_floor, its sole put back on the floor (z = 0); without, the height
  // it was re-anchored with stays
  const Landing on_floor = landRightFoot(0.0, true);
  const Landing kept = landRightFoot(0.0, false);
  EXPECT_NEAR(on_floor.orientation.col(2).z(), 1.0, 1e-12);
  EXPECT_NEAR(kept.orientation.col(2).z(), 1.0, 1e-12);
  EXPECT_NEAR(on_floor.sole_centre.z(), 0.0, 1e-12);
  EXPECT_GT(std::abs(kept.sole_centre.z()), 2e-3);
  // only the height changes
  EXPECT_LT((on_floor.sole_centre - kept.sole_centre).head<2>().norm(), 1e-12);
  // the CoMM's estimate moved with the anchor: the kinematic CoM's jump was not gated
  EXPECT_FALSE(on_floor.gated_after_landing);
  EXPECT_FALSE(kept.gated_after_landing);
}

TEST(RobotPipeline, ReanchoringWaitsUntilTheCoMMAcceptsTheKinematics) {
  // a 0.3 rad knee glitch across the landing: the CoMM doubts the kinematics, the foot is
  // re-anchored only once it accepts them again, and then where the true angles put it
  const Landing clean = landRightFoot(0.0);
  const Landing glitched = landRightFoot(0.3);
  EXPECT_GT(glitched.reanchored_at, 5);
  EXPECT_LT((glitched.anchor - clean.anchor).norm(), 1e-3);
}

TEST(RobotPipeline, SwungFootLeftAloneIsReanchoredThoughTheKinematicsAreDoubted) {
  // the same glitched landing, then the left foot lifts 7 ticks after it, the glitch over (the
  // re-anchoring uses the last tick's kinematics) but the CoMM still doubting: the right foot,
  // which swung 0.3 s, is re-anchored at once, where the true angles put it. Before, its anchor from before the swing (12 cm back) carried the base
  // alone, the CoMM gated the jump, and the doubt kept the re-anchoring waiting (walk_forward
  // seed 10 fell so)
  const Landing clean = landRightFoot(0.0);
  const Landing waiting = landRightFoot(0.3);
  ASSERT_GT(waiting.reanchored_at, 7);  // still doubted when the left foot lifts
  const Landing alone = landRightFoot(0.3, true, 7);
  EXPECT_EQ(alone.reanchored_at, 7);
  EXPECT_LT((alone.anchor - clean.anchor).norm(), 1e-3);
}

TEST(RobotPipelineModel, BadDescriptionOrSettingIsNamed) {
  auto expectThrow = [](const std::function<void(RobotDescription&, RobotPipelineConfig&,
                                                 std::vector<std::string>&)>& spoil,
                        const std::string& needle) {
    RobotDescription d = test::bipedDescription();
    RobotPipelineConfig c = bipedConfig();
    std::vector<std::string> joints = test::bipedJoints();
    spoil(d, c, joints);
    try {
      RobotPipelineModel m(test::bipedModel(), d, joints, c);
      ADD_FAILURE() << "no exception for " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  using D = RobotDescription;
  using C = RobotPipelineConfig;
  using J = std::vector<std::string>;
  expectThrow([](D& d, C&, J&) { d.feet[1].link = "r_shoe"; }, "r_shoe");
  expectThrow([](D& d, C&, J&) { d.imu_link = "head"; }, "imu_link");
  expectThrow([](D& d, C&, J&) { d.feet[0].x_max = d.feet[0].x_min; }, "feet[left]");
  expectThrow([](D& d, C&, J&) { d.feet[0].F_p_S.z() = -0.1; }, "F_p_S");
  expectThrow([](D& d, C&, J&) { d.wrench_range[2] = 0.0; }, "wrench_range");
  expectThrow([](D&, C& c, J&) { c.contacts.stance_load_threshold = -1.0; },
              "stance_load_threshold");
  expectThrow([](D&, C& c, J&) { c.joint_angle_variance = nan(""); }, "joint_angle_variance");
  expectThrow([](D&, C& c, J&) { c.comm.estimator.gravity = 0.0; }, "gravity");
  expectThrow([](D&, C&, J& j) { j.pop_back(); }, "l_ankle_roll");
  EXPECT_THROW(
      RobotPipelineModel(nullptr, test::bipedDescription(), test::bipedJoints(), bipedConfig()),
      std::invalid_argument);
}

TEST(RobotStatusNames, EveryFlagHasAName) {
  char buf[512];
  for (std::uint32_t bit = 1;
       bit <= static_cast<std::uint32_t>(RobotFlag::kJointPositionImplausible); bit <<= 1) {
    EXPECT_STRNE(toString(static_cast<RobotFlag>(bit)), "unknown") << bit;
  }
  RobotStatus s;
  s.set(RobotFlag::kWrenchRejected);
  s.set(RobotFlag::kGyroMissing);
  EXPECT_STREQ(describe(s, buf, sizeof buf), "wrench_rejected,gyro_missing");
  EXPECT_STREQ(describe(RobotStatus{}, buf, sizeof buf), "ok");
}

}  // namespace
}  // namespace ow

namespace ow {
namespace {

/// The standing biped with its CoPs `shift` ahead of the soles' centres: the true CoM is that
/// much ahead of the model's; the pipeline with the CoM offset switched on, after 3 s.
struct OffsetRun {
  explicit OffsetRun(double shift, bool enabled) : s(BaseOrientationSource::kFused, enabled) {
    const double w = test::bipedMass() * 9.81;
    s.in.ankle_wrench = {test::ankleWrench(0.5 * w, 0.02 + shift),
                         test::ankleWrench(0.5 * w, 0.02 + shift)};
    s.run(3000);
  }
  Standing s;
};

TEST(RobotPipeline, ComOffsetFromTheAnkleCopIsAddedToTheRealRobotsCoMAndDcm) {
  const OffsetRun base(0.0, true), shifted(0.015, true), off(0.015, false);
  const RobotOutput& o = shifted.s.pipeline.output();
  // the CoPs 15 mm ahead: the ZMP, which weighs the feet below the sensors at their CoMs too,
  // 15 mm × W / (W + m_feet g) ahead, and the offset with it against the one with the CoPs at
  // the sole centres (to 0.3 mm: the CoPs off the soles' centres tilt the compliant soles, and
  // with them the fused attitude and the kinematic CoM, by 0.16 mm)
  const RobotModel& robot = *test::bipedModel();
  double feet = 0.0;
  for (const FootDescription& f : test::bipedDescription().feet) {
    feet += robot.links[static_cast<std::size_t>(robot.linkIndex(f.link))].mass;
  }
  const double expected = 0.015 * test::bipedMass() / (test::bipedMass() + feet);
  EXPECT_GT(feet, 0.0);
  const Eigen::Vector2d d = o.com_offset - base.s.pipeline.output().com_offset;
  EXPECT_NEAR(d.x(), expected, 3e-4);
  EXPECT_NEAR(d.y(), 0.0, 1e-4);
  // added to the CoMM's own estimate: position and DCM moved, variances grown, velocity kept
  const ComEstimate& comm = shifted.s.pipeline.comm().real().estimate();
  EXPECT_EQ(o.real->pose.head<2>(), comm.pose.head<2>() + o.com_offset);
  EXPECT_EQ(o.real->dcm.head<2>(), comm.dcm.head<2>() + o.com_offset);
  EXPECT_EQ(o.real->twist, comm.twist);
  EXPECT_NEAR(o.real->dcm_covariance(0, 0) - comm.dcm_covariance(0, 0),
              o.com_offset_covariance(0, 0), 1e-18);
  EXPECT_GT(o.com_offset_covariance(0, 0), 0.0);
  // the commanded robot has none
  EXPECT_EQ(o.commanded->dcm, shifted.s.pipeline.comm().commanded().estimate().dcm);
  // switched off (the default): no offset, the CoMM's estimate as it is
  const RobotOutput& n = off.s.pipeline.output();
  EXPECT_EQ(n.com_offset, Eigen::Vector2d::Zero());
  EXPECT_EQ(n.com_offset_covariance, Eigen::Matrix2d::Zero());
  EXPECT_EQ(n.real->dcm, off.s.pipeline.comm().real().estimate().dcm);
  EXPECT_EQ(n.real->dcm_covariance, off.s.pipeline.comm().real().estimate().dcm_covariance);
}

TEST(RobotPipeline, ComOffsetFreezesWhileAFootRolls) {
  OffsetRun r(0.0, true);
  const Eigen::Vector2d before = r.s.pipeline.output().com_offset;
  // the CoPs on the toes' edge (a foot about to roll): not flat, so no observation, flagged
  const double w = test::bipedMass() * 9.81;
  r.s.in.ankle_wrench = {test::ankleWrench(0.5 * w, 0.125), test::ankleWrench(0.5 * w, 0.125)};
  r.s.run(500);
  EXPECT_TRUE(r.s.pipeline.output().status.has(RobotFlag::kComOffsetFrozen));
  EXPECT_EQ(r.s.pipeline.output().com_offset, before);
}

}  // namespace
}  // namespace ow

namespace ow {
namespace {

TEST(RobotPipeline, ComOffsetKeepsAFiniteZmpThroughANanJoint) {
  // a NaN joint leaves the feet's poses NaN for the tick: the ZMP keeps the last finite one
  // (robot_tick fuzz finding seed-com-offset-nan-joint-zmp)
  Standing s(BaseOrientationSource::kFused, true);
  s.run(100);
  const Eigen::Vector2d zmp = s.pipeline.output().zmp;
  s.in.q[2] = std::numeric_limits<double>::quiet_NaN();
  const RobotOutput& o = s.tick();
  EXPECT_TRUE(o.status.has(RobotFlag::kJointPositionRejected));
  EXPECT_EQ(o.zmp, zmp);
  EXPECT_TRUE(o.com_offset.allFinite() && o.com_offset_covariance.allFinite());
  expectFinite(s.pipeline);
}

// Without a gyro sample the fused attitude takes the legs' rate of the last tick; a finite but
// absurd joint rate (1.9e306 rad/s) made it a rate the gyro could never have measured, and the
// attitude propagated over it was not finite (robot_tick fuzz finding
// seed-joint-rate-1.9e306-then-gyro-beyond-full-scale). Such a rate is unknown, as over a gap.
TEST(RobotPipeline, LegRateBeyondTheGyrosFullScaleIsNotIntegrated) {
  Standing s;
  s.run(300);
  const RobotInput good = s.in;
  s.in.dq[4] = 1.9e306;
  s.tick();
  s.in = good;
  s.in.imu.angular_velocity.z() = 50.0;  // beyond the 2000 °/s full scale: no gyro sample
  for (int k = 0; k < 6; ++k) {
    const RobotOutput& o = s.tick();
    EXPECT_TRUE(o.status.has(RobotFlag::kGyroMissing));
    expectFinite(s.pipeline);
  }
  s.in = good;
  s.run(300);
  expectFinite(s.pipeline);
  const double angle = Eigen::AngleAxisd(s.pipeline.attitude().baseOrientation()).angle();
  EXPECT_LT(angle, 1e-3) << "the base still " << angle << " rad off level";
}

// Joint angles beyond their limits are no measurement for the CoMM either: a knee read at
// 1000 rad is finite, and its kinematics had initialized the real CoMM 14 cm ahead of the
// robot, after which the CoM offset took in 5.4 cm and gated every observation for good
// (robot_tick fuzz finding seed-first-samples-hip-rate-1000-knee-1000rad-then-period-0.2s).
TEST(RobotPipeline, JointAnglesBeyondTheirLimitsAreNotFedToTheCoMM) {
  Standing b;
  b.in.dq[4] = 1000.0;  // an implausible velocity: the pipeline starts, the CoMM does not
  EXPECT_TRUE(b.tick().real_status.has(UpdateFlag::kNotInitialized));
  b.in.dq[4] = 0.0;
  b.in.q[5] = 1000.0;  // l_knee, limits [-0.1, 2.5] rad
  const RobotOutput& o = b.tick();
  EXPECT_TRUE(o.status.has(RobotFlag::kJointPositionImplausible));
  EXPECT_FALSE(b.pipeline.comm().real().initialized()) << "CoM " << o.real->pose.head<3>();
  b.in.q[5] = 0.0;
  b.run(300);
  EXPECT_LT((b.pipeline.output().real->pose.head<3>() - standingCom()).norm(), 1e-3);
  // started: the tick's kinematics are left out (flagged), not gated against the estimate
  b.in.q[5] = 1000.0;
  EXPECT_TRUE(b.tick().real_status.has(UpdateFlag::kPositionNonFinite));
}

// ... and neither is their lever arm: an ankle read at -6.9e274 rad for 8 ticks, its kinematics
// left out but its lever arm jumping, had driven the real CoMM's velocity to 1.2 m/s; after a
// 0.2 s gap the CoM offset took in 6 cm from it and gated every observation for good (robot_tick
// fuzz finding seed-ankle-roll-6.9e274-8ms-then-period-0.2s).
TEST(RobotPipeline, LeverArmOfJointsBeyondTheirLimitsIsNotUsed) {
  Standing b(BaseOrientationSource::kStanceFoot);
  b.run(300);
  b.in.q[7] = -6.924462103994729e274;  // l_ankle_roll, limits [-1, 1] rad
  for (int k = 0; k < 8; ++k) {
    const RobotOutput& o = b.tick();
    EXPECT_TRUE(o.status.has(RobotFlag::kJointPositionImplausible));
    EXPECT_LT(o.real->twist.head<3>().norm(), 0.05) << "tick " << k;
  }
  b.in.q[7] = 0.0;
  b.ticks += 200;  // the next sample 0.2 s late
  b.run(1000);
  EXPECT_TRUE(b.pipeline.output().real_status.clean());
  EXPECT_LT((b.pipeline.output().real->pose.head<3>() - standingCom()).norm(), 1e-3);
}

}  // namespace
}  // namespace ow
