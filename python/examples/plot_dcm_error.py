"""Plots the horizontal DCM error of the CoMM estimate, raw kinematics and the low-pass baseline
over a pushed run, from Python (docs/python.md):

    python3 python/examples/plot_dcm_error.py scenarios/push_forward_small.yaml dcm_error.png
"""

import sys

import matplotlib

matplotlib.use("Agg")  # off-screen: a PNG, no window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import owcomm  # noqa: E402


def horizontal_error(ts, source):
    return np.hypot(ts["dcm_%s_x" % source] - ts["dcm_true_x"],
                    ts["dcm_%s_y" % source] - ts["dcm_true_y"])


def main(scenario, png, seed=1):
    r = owcomm.run(scenario, seed=seed)
    ts = r.timeseries
    fig, ax = plt.subplots(figsize=(8, 4))
    for source, label in [("raw", "raw kinematics"), ("lpf", "low-pass baseline"),
                          ("est", "CoMM estimate")]:
        ax.plot(ts["t"], 1e3 * horizontal_error(ts, source), label=label)
    pushed = ts["push_fx"].abs() + ts["push_fy"].abs() > 0
    if pushed.any():
        ax.axvspan(ts["t"][pushed].min(), ts["t"][pushed].max(), color="0.9", label="push")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("horizontal DCM error (mm)")
    ax.set_title("%s, seed %d: estimate RMS %.2f mm" % (
        r.summary["scenario"], seed, 1e3 * r.metrics["dcm_est_rmse_m"]))
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    return r


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_dcm_error.py SCENARIO.yaml OUT.png")
    main(sys.argv[1], sys.argv[2])
