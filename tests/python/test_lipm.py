"""The LIPM tools through Python against their closed forms."""

import math

import numpy as np
import pytest

from owcomm import lipm


def test_capture_point_and_dcm_motion():
    model = lipm.Lipm(mass=74.2, height=0.87)
    w = model.omega
    assert w == pytest.approx(math.sqrt(9.81 / 0.87))
    x, v = np.array([0.01, 0.0]), np.array([0.2, -0.1])
    xi = lipm.capture_point(x, v, w)
    assert np.allclose(xi, x + v / w)
    p = np.array([0.05, 0.0])
    assert np.allclose(lipm.dcm_at(0.3, xi, p, w), p + (xi - p) * math.exp(w * 0.3))
    assert np.allclose(lipm.push_dcm_jump_impulse(np.array([15.0, 0.0]), 74.2, w),
                       [15.0 / (74.2 * w), 0.0])


def test_support_polygon_and_capture_regions():
    foot = lipm.ConvexPolygon.rectangle(-0.09, 0.13, -0.15, 0.15)
    assert foot.contains([0.0, 0.0]) and not foot.contains([0.2, 0.0])
    assert foot.margin([0.0, 0.0]) == pytest.approx(0.09)
    assert lipm.recoverable_impulse_in(foot, [0.2, 0.0], [1.0, 0.0], 74.2, 3.36) is None
    limits = lipm.SteppingLimits(step_time=0.3, max_step_length=0.4, cop_radius=0.05)
    w = 3.36
    d1 = lipm.capture_region_radius(1, limits, w)
    assert d1 == pytest.approx(0.05 + 0.4 * math.exp(-w * 0.3))
    assert lipm.steps_to_capture(np.array([0.01, 0.0]), limits, w, 5) == 0
    assert lipm.steps_to_capture(np.array([10.0, 0.0]), limits, w, 5) is None
    with pytest.raises(ValueError, match="step_time"):
        lipm.SteppingLimits(step_time=-1.0)
