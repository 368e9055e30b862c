"""OpenWalker CoMM for Python: the robot side (CoM estimator, module, kinematics, robot pipeline),
the LIPM tools and the MuJoCo harness (docs/python.md).

    import owcomm
    r = owcomm.run("scenarios/push_forward_small.yaml", seed=2)
    r.summary["metrics"]["dcm_est_rmse_m"], r.timeseries["dcm_est_x"]

Everything heavy is C++ (owcomm._owcomm); this file turns its results into a dict and pandas data
frames and finds the data (scenarios, the humanoid's models) that ``owcomm run`` uses.
"""

import io
import json
import os
import sys

from . import _paths


def _lend_build_site():
    """numpy and pandas from the interpreter the package was built for (Debian's python3-numpy,
    python3-pandas) when this one is another of the same version without them, e.g. a pyenv
    python3 ahead of /usr/bin/python3 on PATH. The site folders go last on sys.path: nothing this
    interpreter has is replaced."""
    try:
        import numpy  # noqa: F401
        import pandas  # noqa: F401
    except ImportError:
        if sys.version_info[:2] == _paths.PYTHON_VERSION:
            sys.path.extend(d for d in _paths.PYTHON_SITE if d not in sys.path and os.path.isdir(d))


_lend_build_site()

from ._owcomm import *  # noqa: E402,F401,F403 (the bound classes and functions)
from ._owcomm import _run, _sweep, _sweep_points, lipm  # noqa: E402,F401

__all__ = [name for name in dir() if not name.startswith("_")] + ["run", "sweep", "data_dir"]


def data_dir():
    """The folder with scenarios/ and models/: $OWCOMM_DATA_DIR, else the one beside this package
    (the build tree's or the installed share/owcomm)."""
    env = os.environ.get("OWCOMM_DATA_DIR")
    if env:
        return env
    return os.path.normpath(os.path.join(os.path.dirname(__file__), _paths.DATA_RELPATH))


def _pandas():
    try:
        import pandas
    except ImportError as e:  # a python3 other than the one the package was built for
        raise ImportError(
            "owcomm.run and owcomm.sweep return pandas data frames, and this interpreter ("
            + sys.executable
            + ") has no pandas: use the python3 the package was built with (Debian's "
            "/usr/bin/python3 with python3-pandas, see docs/python.md)"
        ) from e
    return pandas


def _override_texts(overrides):
    """--set texts from a dict {key.path: value} (a value that is not a str is written as JSON,
    which YAML reads) or from a list of "KEY.PATH=VALUE" strings."""
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [
            k + "=" + (v if isinstance(v, str) else json.dumps(v)) for k, v in overrides.items()
        ]
    return [str(o) for o in overrides]


def _with_seed(seed, overrides):
    texts = _override_texts(overrides)
    if seed is not None:
        if isinstance(seed, bool) or not isinstance(seed, int):
            raise TypeError("seed: expected an int in [0, 2^64 - 1], got %r" % (seed,))
        texts.insert(0, "seed=%d" % seed)  # first, as `owcomm run --seed` puts it
    return texts


class RunResult:
    """One run: ``summary`` (summary.json's document as a dict), ``timeseries`` (a pandas
    DataFrame with timeseries.csv's columns at full precision, one row per control tick) and
    ``footsteps`` (footsteps.csv as a pandas DataFrame for a run that walks or took a recovery
    step, else None)."""

    def __init__(self, summary, timeseries, footsteps=None):
        self.summary = summary
        self.timeseries = timeseries
        self.footsteps = footsteps

    @property
    def metrics(self):
        return self.summary["metrics"]

    def __repr__(self):
        return "RunResult(%s, seed %s, %d ticks)" % (
            self.summary["scenario"],
            self.summary["seed"],
            len(self.timeseries),
        )


def run(scenario, seed=None, overrides=None, timeseries=True):
    """Runs a scenario file as ``owcomm run SCENARIO [--seed N] [--set K=V]...`` does, without
    writing files: returns a RunResult. ``overrides``: {"pushes[0].impulse_ns": [30, 0, 0]} or
    ["pushes[0].impulse_ns=[30,0,0]"]. Raises ScenarioError (ValueError) for a malformed scenario,
    SimulationError (RuntimeError) when MuJoCo fails. The GIL is released while simulating."""
    pandas = _pandas() if timeseries else None
    summary, columns, table, footsteps_csv = _run(
        os.fspath(scenario), _with_seed(seed, overrides), data_dir(), timeseries
    )
    frame = pandas.DataFrame(table, columns=columns) if timeseries else None
    if frame is not None:
        # the CoMMs' status flags (docs/scenarios.md, "Status flags") as the integers they are
        for column in ("status_est", "status_cmd"):
            frame[column] = frame[column].astype("uint32")
    footsteps = None
    if footsteps_csv:  # the file's own text (docs/scenarios.md, "footsteps.csv")
        footsteps = _pandas().read_csv(io.StringIO(footsteps_csv))
    return RunResult(json.loads(summary), frame, footsteps)


def sweep(scenario, grid=None, uniform=None, samples=1, sweep_seed=1, seed=None, overrides=None,
          jobs=1):
    """A sweep as ``owcomm sweep SCENARIO --grid ... --uniform ... --jobs N`` runs it: ``grid``
    {key.path: [values]} or ["KEY.PATH=[v1,v2]" | "KEY.PATH=A..B"], ``uniform`` {key.path:
    (low, high)} or ["KEY.PATH=LOW:HIGH"] with ``samples`` draws per grid point. Returns a pandas
    DataFrame, one row per point in point order: ``point``, one column per swept key, every metric,
    ``all_passed`` and ``error`` (None unless the simulation failed)."""
    pandas = _pandas()
    if isinstance(grid, dict):
        grid = [k + "=" + json.dumps(list(v)) for k, v in grid.items()]
    if isinstance(uniform, dict):
        uniform = ["%s=%r:%r" % (k, float(lo), float(hi)) for k, (lo, hi) in uniform.items()]
    points = _sweep_points(list(grid or []), list(uniform or []), samples, sweep_seed)
    results = _sweep(os.fspath(scenario), _with_seed(seed, overrides), points, jobs, data_dir())
    rows = []
    for index, (point, summary, error) in enumerate(results):
        row = {"point": index}
        for text in point:
            key, _, value = text.partition("=")
            row[key] = _json_or_text(value)
        if summary:
            s = json.loads(summary)
            row.update(s["metrics"])
            row["all_passed"] = s["all_passed"]
        row["error"] = error or None
        rows.append(row)
    return pandas.DataFrame(rows)


def _json_or_text(text):
    """A point's override value as JSON reads it ([10, 0, 0], 3), else the text as given."""
    try:
        return json.loads(text)
    except ValueError:
        return text
