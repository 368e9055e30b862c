"""The harness through Python: the same metrics as `owcomm run`, the time series, the sweep,
errors, and the GIL released while simulating."""

import csv
import json
import math
import os
import subprocess
import threading

import numpy as np
import pytest

import owcomm

SHORT = {"duration_s": 1.5}  # the push of push_forward_small at 1.0-1.1 s is inside


def scenario(source_dir, name):
    return os.path.join(source_dir, "scenarios", name + ".yaml")


def same_metric(a, b):
    if a is None or b is None:
        return a is None and b is None
    return a == b  # the same computation: equal bit for bit, not approximately


def test_run_equals_the_cli_and_its_timeseries_csv(source_dir, cli, tmp_path):
    path = scenario(source_dir, "push_forward_small")
    r = owcomm.run(path, seed=2, overrides=SHORT)
    out = tmp_path / "run"
    done = subprocess.run([cli, "run", path, "--seed", "2", "--set", "duration_s=1.5", "--json",
                           "--no-trajectory", "--out", str(out)],
                          capture_output=True, text=True, check=True)
    expected = json.loads(done.stdout)
    assert r.summary["seed"] == 2 and r.summary["scenario"] == "push_forward_small"
    assert set(r.metrics) == set(expected["metrics"])
    for k, v in expected["metrics"].items():
        assert same_metric(r.metrics[k], v), k
    assert r.summary["all_passed"] == expected["all_passed"]
    assert math.isfinite(r.metrics["dcm_est_rmse_m"])
    # the data frame is timeseries.csv at full precision (the file has 9 significant digits)
    with open(out / "timeseries.csv") as f:
        rows = list(csv.reader(f))
    assert list(r.timeseries.columns) == rows[0] == owcomm.timeseries_columns()
    table = np.array([[float(x) for x in row] for row in rows[1:]])
    assert table.shape == r.timeseries.shape
    assert np.allclose(table, r.timeseries.to_numpy(), rtol=1e-8, atol=1e-12, equal_nan=True)
    # the status flags: integers, exactly the file's; the first tick initializes both CoMMs
    for column in ("status_est", "status_cmd"):
        assert r.timeseries[column].dtype == np.uint32
        assert [int(row[rows[0].index(column)]) for row in rows[1:]] == list(r.timeseries[column])
        assert r.timeseries[column].iloc[0] & int(owcomm.UpdateFlag.initialized) != 0


def test_a_walk_returns_footsteps_csv_as_a_data_frame(source_dir, cli, tmp_path):
    path = scenario(source_dir, "walk_in_place")
    r = owcomm.run(path, timeseries=False)
    out = tmp_path / "walk"
    subprocess.run([cli, "run", path, "--no-trajectory", "--out", str(out)],
                   capture_output=True, text=True, check=True)
    with open(out / "footsteps.csv") as f:
        rows = list(csv.reader(f))
    assert list(r.footsteps.columns) == rows[0]
    assert len(r.footsteps) == len(rows) - 1 == 2 + r.summary["walk"]["footsteps_planned"]
    assert list(r.footsteps["kind"]) == [row[0] for row in rows[1:]]
    assert list(r.footsteps["foot"]) == [row[2] for row in rows[1:]]
    for name in ("plan_x_m", "landed_y_m", "error_m"):
        k = rows[0].index(name)
        assert np.allclose(r.footsteps[name], [float(row[k]) for row in rows[1:]], equal_nan=True)
    assert r.footsteps["error_m"].max() == pytest.approx(r.metrics["walk_landing_error_max_m"],
                                                         rel=1e-8)
    # standing: no footsteps
    assert owcomm.run(scenario(source_dir, "push_forward_small"), overrides=SHORT,
                      timeseries=False).footsteps is None


def test_sweep_points_are_the_runs(source_dir):
    path = scenario(source_dir, "push_forward_small")
    frame = owcomm.sweep(path, grid={"seed": [1, 3]}, overrides=SHORT, jobs=2)
    assert list(frame["point"]) == [0, 1] and list(frame["seed"]) == [1, 3]
    assert frame["error"].isna().all()
    single = owcomm.run(path, seed=3, overrides=SHORT, timeseries=False)
    assert single.timeseries is None
    assert frame.loc[1, "dcm_est_rmse_m"] == single.metrics["dcm_est_rmse_m"]
    assert frame.loc[0, "dcm_est_rmse_m"] != frame.loc[1, "dcm_est_rmse_m"]


def test_errors_name_what_is_wrong(source_dir, tmp_path):
    path = scenario(source_dir, "push_forward_small")
    with pytest.raises(owcomm.ScenarioError, match=r"<--set duration_s=-1>.*duration_s"):
        owcomm.run(path, overrides=["duration_s=-1"])
    with pytest.raises(ValueError, match="owcomm sweep"):
        owcomm.run(scenario(source_dir, "capturability"))
    bad = tmp_path / "bad.yaml"
    bad.write_text("duration_s: 1.0\npushes: 3\n")
    with pytest.raises(owcomm.ScenarioError, match=r"bad\.yaml:2:"):
        owcomm.run(str(bad))
    with pytest.raises(TypeError, match="seed"):
        owcomm.run(path, seed=1.5)


def test_the_gil_is_released_while_simulating(source_dir):
    """A Python loop in this thread keeps running while another thread simulates: with the GIL
    held for the whole run it could not advance until the run returned."""
    path = scenario(source_dir, "standing")
    done = threading.Event()
    during = [0]

    def simulate():
        owcomm.run(path, overrides={"duration_s": 2.0}, timeseries=False)
        done.set()

    worker = threading.Thread(target=simulate)
    worker.start()
    while not done.is_set():
        during[0] += 1
    worker.join()
    assert during[0] > 10000


def test_covariance_consistency_metrics_match_the_time_series(source_dir):
    """dcm_est_{1,2}sigma_fraction and dcm_est_nees, computed here again from the data frame
    (error and reported variance per tick after settle_s = 0.5 s): an independent computation."""
    r = owcomm.run(scenario(source_dir, "push_forward_small"), overrides=SHORT)
    ts = r.timeseries[r.timeseries["t"] >= 0.5]
    for axis in "xy":
        nees = (ts["dcm_est_" + axis] - ts["dcm_true_" + axis]) ** 2 / ts["dcm_est_var_" + axis]
        assert r.metrics["dcm_est_nees_" + axis] == pytest.approx(nees.mean(), rel=1e-9)
        assert r.metrics["dcm_est_1sigma_fraction_" + axis] == pytest.approx((nees <= 1).mean())
        assert r.metrics["dcm_est_2sigma_fraction_" + axis] == pytest.approx((nees <= 4).mean())


def test_com_metrics_match_the_time_series(source_dir):
    """com_S_rmse_m, com_S_z_rmse_m, comvel_S_rmse_mps and comvel_S_z_rmse_mps (S = est, raw,
    lpf), computed here again from the data frame after settle_s = 0.5 s; and the true DCM from
    the true CoM height, ζ = c + √(c_z / g) ċ (the CSV's %.9g: 1e-6 relative)."""
    r = owcomm.run(scenario(source_dir, "push_forward_small"), overrides=SHORT)
    ts = r.timeseries[r.timeseries["t"] >= 0.5]
    for s in ("est", "raw", "lpf"):
        for quantity, unit in (("com", "m"), ("comvel", "mps")):
            e = np.stack([ts[f"{quantity}_{s}_{a}"] - ts[f"{quantity}_true_{a}"] for a in "xyz"])
            rms = np.sqrt((e**2).sum(axis=0).mean())
            rms_z = np.sqrt((e[2] ** 2).mean())
            assert r.metrics[f"{quantity}_{s}_rmse_{unit}"] == pytest.approx(rms, rel=1e-4)
            assert r.metrics[f"{quantity}_{s}_z_rmse_{unit}"] == pytest.approx(rms_z, rel=1e-4)
    m = r.metrics
    assert m["com_est_to_raw_rmse_ratio"] == pytest.approx(m["com_est_rmse_m"] / m["com_raw_rmse_m"])
    assert m["comvel_est_to_lpf_z_rmse_ratio"] == pytest.approx(
        m["comvel_est_z_rmse_mps"] / m["comvel_lpf_z_rmse_mps"]
    )
    b = np.sqrt(ts["com_true_z"] / 9.81)
    for a in "xyz":
        dcm = ts[f"com_true_{a}"] + b * ts[f"comvel_true_{a}"]
        assert np.allclose(ts[f"dcm_true_{a}"], dcm, rtol=0, atol=1e-6)
