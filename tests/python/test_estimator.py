"""The CoMM through Python: numpy in, numpy out, statuses as flags."""

import math

import numpy as np
import pytest

import owcomm

G = 9.81


def standing_imu():
    """A still IMU, level: specific force +g up, identity attitude, no rate."""
    return np.array([0.0, 0.0, G, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])


def com_pose(c):
    T = np.eye(4)
    T[:3, 3] = c
    return T


def test_flag_names_are_the_status_names():
    s = owcomm.UpdateStatus(int(owcomm.UpdateFlag.position_gated) | int(owcomm.UpdateFlag.reset))
    assert s.has(owcomm.UpdateFlag.reset)
    assert not s.has(owcomm.UpdateFlag.velocity_gated)
    assert s.names == "reset,position_gated"
    assert owcomm.UpdateStatus().names == "ok"
    assert len(owcomm.UpdateFlag.__members__) == 30  # bits 0..29 of status.hpp


def test_config_from_keywords_and_unknown_keyword():
    c = owcomm.ComEstimatorConfig(nominal_com_height=0.9, max_period=0.05)
    assert c.nominal_com_height == 0.9 and c.max_period == 0.05
    assert c.validate() == ""
    c.M_q_I = [0.0, 1.0, 0.0, 0.0]
    assert list(c.M_q_I) == [0.0, 1.0, 0.0, 0.0]
    with pytest.raises(AttributeError):
        owcomm.ComEstimatorConfig(nominal_com_heigth=0.9)
    with pytest.raises(ValueError, match="nominal_period"):
        owcomm.ComEstimator(owcomm.ComEstimatorConfig(nominal_period=-1.0))


def test_still_com_gives_its_dcm_and_a_moving_one_its_capture_point():
    """An independent check: for a CoM moving at constant velocity v the DCM is c + b v,
    b = sqrt(Δz / g), Δz the filtered CoM height (the estimator's default DCM height mode)."""
    config = owcomm.ComEstimatorConfig(nominal_com_height=0.85, gravity=G)
    est = owcomm.ComEstimator(config)
    v = np.array([0.1, -0.05, 0.0])
    c0 = np.array([0.02, 0.0, 0.85])
    status = None
    for k in range(2000):
        t = k * 1e-3
        c = c0 + v * t
        status = est.update(t, com_pose(c), np.r_[v, 0, 0, 0], standing_imu())
    assert status.accepted()
    e = est.estimate
    b = math.sqrt(e.pose[2] / G)
    assert e.dcm_time_constant == pytest.approx(b, rel=1e-12)
    assert np.allclose(e.pose[:3], c, atol=2e-3)
    assert np.allclose(e.twist[:3], v, atol=2e-2)
    assert np.allclose(e.dcm[:2], (c + b * v)[:2], atol=5e-3)
    assert e.dcm_covariance.shape == (3, 3)
    assert np.all(np.linalg.eigvalsh(e.dcm_covariance) > 0)


def test_a_nan_sample_is_flagged_and_leaves_no_nan():
    est = owcomm.ComEstimator()
    c = np.array([0.0, 0.0, 0.85])
    for k in range(100):
        est.update(k * 1e-3, com_pose(c), np.zeros(6), standing_imu())
    bad = standing_imu()
    bad[9] = math.nan
    status = est.update(0.1, com_pose(c), np.zeros(6), bad)
    assert status.has(owcomm.UpdateFlag.imu_gyro_rejected)
    assert "imu_gyro_rejected" in status.names
    e = est.estimate
    assert np.all(np.isfinite(e.dcm)) and np.all(np.isfinite(e.pose_covariance))
    late = est.update(0.05, com_pose(c), np.zeros(6), standing_imu())
    assert not late.accepted() and late.has(owcomm.UpdateFlag.timestamp_not_increasing)


def test_translate_moves_the_estimate_with_the_kinematics_frame():
    est = owcomm.ComEstimator()
    c = np.array([0.0, 0.0, 0.85])
    for k in range(300):
        est.update(k * 1e-3, com_pose(c), np.zeros(6), standing_imu())
    d = np.array([0.0, 0.0, -0.014])
    est.translate(d)
    assert np.allclose(est.estimate.pose[:3], c + d, atol=1e-6)
    # the kinematics in the moved frame are not an outlier
    status = est.update(0.3, com_pose(c + d), np.zeros(6), standing_imu())
    assert status.bits == 0, status.names


def test_module_outputs_both_robots():
    module = owcomm.ComModule(owcomm.ComModuleConfig())
    c, cc = np.array([0.0, 0.0, 0.85]), np.array([0.01, 0.0, 0.85])
    out = None
    for k in range(200):
        out = module.update(k * 1e-3, com_pose(c), np.zeros(6), com_pose(cc), np.zeros(6),
                            standing_imu())
    assert out.real_status.accepted() and out.commanded_status.accepted()
    assert np.allclose(out.real.dcm[:2], c[:2], atol=1e-3)
    assert np.allclose(out.commanded.dcm[:2], cc[:2], atol=1e-3)
    with pytest.raises(TypeError):
        module.update(0.3, np.eye(3), np.zeros(6), com_pose(cc), np.zeros(6), standing_imu())


def test_filter_of_a_recording_is_the_tick_by_tick_update():
    """The batch path (numpy arrays, GIL released) gives exactly the per-tick estimates."""
    n = 500
    t = np.arange(n) * 1e-3
    rng = np.random.default_rng(7)
    T = np.tile(np.eye(4), (n, 1, 1))
    T[:, :3, 3] = [0.0, 0.0, 0.85] + 1e-3 * rng.standard_normal((n, 3))
    v = np.zeros((n, 6))
    v[:, :3] = 0.01 * rng.standard_normal((n, 3))
    imu = np.tile(standing_imu(), (n, 1))
    imu[250, 0] = math.inf  # one corrupt sample: its status, the same in both paths
    batch = owcomm.ComEstimator().filter(t, T, v, imu)
    one = owcomm.ComEstimator()
    for k in range(n):
        status = one.update(t[k], T[k], v[k], imu[k])
        e = one.estimate
        assert batch["status"][k] == status.bits
        assert np.array_equal(batch["dcm"][k], e.dcm)
        assert np.array_equal(batch["pose"][k], e.pose)
        assert np.array_equal(batch["twist"][k], e.twist)
        assert np.array_equal(batch["dcm_covariance"][k], e.dcm_covariance)
    assert owcomm.UpdateStatus(int(batch["status"][250])).has(owcomm.UpdateFlag.imu_accel_rejected)
    with pytest.raises(ValueError, match=r"W_v_M: expected an array of shape \(N, 6\)"):
        owcomm.ComEstimator().filter(t, T, v[:, :3], imu)
    with pytest.raises(ValueError, match="same number of rows"):
        owcomm.ComEstimator().filter(t[:-1], T, v, imu)
