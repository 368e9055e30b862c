"""The robot pipeline through Python: a still humanoid on both feet."""

import numpy as np
import pytest

import owcomm

G = 9.81


def still_inputs(humanoid):
    imu = np.array([0.0, 0.0, G, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    weight = humanoid.total_mass * G / 2
    wrench = np.zeros((2, 6))
    wrench[:, 2] = -weight  # each leg pushes its foot down with half the weight
    return imu, wrench


def test_still_robot_com_is_the_kinematic_com_of_its_base_pose(humanoid):
    pipeline = owcomm.RobotPipeline(humanoid)
    assert pipeline.joint_names == humanoid.joint_names
    imu, wrench = still_inputs(humanoid)
    q = np.zeros(humanoid.nq)
    out = None
    for k in range(300):
        out = pipeline.update(k * 1e-3, q, np.zeros(humanoid.nq), imu, wrench)
    assert out.status.accepted()
    assert out.feet[0].loaded and out.feet[1].loaded
    assert out.real_status.accepted() and out.commanded_status.accepted()
    # cross-check: the pipeline's CoM is the kinematics' CoM at the pipeline's base pose
    kin = owcomm.Kinematics(humanoid)
    assert np.allclose(out.W_T_M[:3, 3], kin.com(out.W_T_B, q), atol=1e-9)
    # soles on the floor z = 0: the CoM stands at its height above them; still, DCM = CoM
    assert out.W_T_M[2, 3] == pytest.approx(0.87, abs=0.03)
    assert np.allclose(out.real.dcm[:2], out.W_T_M[:2, 3], atol=1e-3)
    assert np.allclose(out.commanded.dcm[:2], out.W_T_Mc[:2, 3], atol=1e-3)


def test_bad_joint_sample_gets_a_status_and_bad_sizes_an_error(humanoid):
    pipeline = owcomm.RobotPipeline(humanoid)
    imu, wrench = still_inputs(humanoid)
    q = np.zeros(humanoid.nq)
    for k in range(50):
        pipeline.update(k * 1e-3, q, np.zeros(humanoid.nq), imu, wrench)
    bad = q.copy()
    bad[0] = np.nan
    out = pipeline.update(0.05, bad, np.zeros(humanoid.nq), imu, wrench)
    assert out.status.has(owcomm.RobotFlag.joint_position_rejected)
    assert np.all(np.isfinite(out.real.dcm))
    with pytest.raises(ValueError, match="q: expected %d values" % humanoid.nq):
        pipeline.update(0.06, np.zeros(3), np.zeros(humanoid.nq), imu, wrench)
    with pytest.raises(ValueError, match="nope"):
        owcomm.RobotPipeline(humanoid, description=owcomm.RobotDescription(imu_link="nope"))


def test_com_offset_from_the_ankle_cop_is_added_to_the_real_estimate(humanoid):
    # the ankle CoPs 10 mm ahead of the soles' centres while standing still: the model's CoM
    # is behind the weight by about that much, and the estimate's DCM moves with the offset
    config = owcomm.RobotPipelineConfig(com_offset=owcomm.ComOffsetConfig(enabled=True))
    assert config.com_offset.enabled and not owcomm.RobotPipelineConfig().com_offset.enabled
    outs = []
    for shift in (0.0, 0.01):
        pipeline = owcomm.RobotPipeline(humanoid, config=config)
        imu, wrench = still_inputs(humanoid)
        wrench[:, 4] = -shift * wrench[:, 2]  # τ_y = −x f_z moves the CoP by x
        for k in range(2000):
            out = pipeline.update(k * 1e-3, np.zeros(humanoid.nq), np.zeros(humanoid.nq), imu, wrench)
        outs.append(out)
    d = outs[1].com_offset - outs[0].com_offset
    assert abs(d[1]) < 1e-3 and 0.008 < d[0] < 0.011  # the feet's weight dilutes it slightly
    assert outs[1].com_offset_covariance[0, 0] > 0.0
    assert np.allclose(outs[1].zmp - outs[0].zmp, [d[0], 0.0], atol=1e-3)
