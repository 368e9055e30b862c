"""docs/python.md's example runs and writes its plot."""

import os
import runpy


def test_plot_example_writes_a_png(source_dir, tmp_path):
    example = runpy.run_path(os.path.join(source_dir, "python", "examples", "plot_dcm_error.py"))
    png = tmp_path / "dcm_error.png"
    r = example["main"](os.path.join(source_dir, "scenarios", "push_forward_small.yaml"), str(png))
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert os.path.getsize(png) > 10000
    assert r.metrics["dcm_est_rmse_m"] < 0.008  # the scenario's own expect: bound
