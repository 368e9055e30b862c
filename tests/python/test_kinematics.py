"""The URDF kinematics through Python, cross-checked by finite differences."""

import numpy as np
import pytest

import owcomm


def test_humanoid_loads_with_its_mass(humanoid):
    assert humanoid.total_mass == pytest.approx(74.2, abs=0.05)
    assert humanoid.nq == len(humanoid.joint_names) > 10
    assert "pelvis" in humanoid.link_names


def test_com_jacobian_matches_finite_differences(humanoid):
    """∂c/∂q against central differences of com(q): an independent computation."""
    kin = owcomm.Kinematics(humanoid)
    rng = np.random.default_rng(3)
    q = rng.uniform(-0.3, 0.3, humanoid.nq)
    T = np.eye(4)
    T[:3, 3] = [0.1, -0.2, 0.9]
    J = kin.com_jacobian(T, q)
    assert J.shape == (3, humanoid.nq)
    h = 1e-6
    for i in range(humanoid.nq):
        dq = np.zeros(humanoid.nq)
        dq[i] = h
        fd = (kin.com(T, q + dq) - kin.com(T, q - dq)) / (2 * h)
        assert np.allclose(J[:, i], fd, atol=1e-7), humanoid.joint_names[i]
    W_T_M, twist = kin.com_state(T, np.zeros(6), q, np.ones(humanoid.nq))
    assert np.allclose(W_T_M[:3, 3], kin.com(T, q))
    assert np.allclose(twist[:3], J @ np.ones(humanoid.nq))


def test_wrong_joint_count_is_a_value_error(humanoid):
    kin = owcomm.Kinematics(humanoid)
    with pytest.raises(ValueError, match="expected %d joint values" % humanoid.nq):
        kin.com(np.eye(4), np.zeros(humanoid.nq + 1))


def test_malformed_urdf_names_file_and_line(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text('<robot name="r">\n  <link name="a"/>\n  <joint name="j" type="revolute">\n'
                   '  </joint>\n</robot>\n')
    with pytest.raises(owcomm.ModelLoadError, match=r"bad\.urdf:3:"):
        owcomm.load_urdf(str(bad))
    with pytest.raises(ValueError):  # ModelLoadError is a ValueError
        owcomm.load_urdf(str(tmp_path / "missing.urdf"))
