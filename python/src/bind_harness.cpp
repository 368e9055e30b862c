// The MuJoCo harness for Python: one run of a scenario file (summary.json's document and the
// timeseries.csv columns at full precision, nothing written), and a grid / Monte Carlo sweep on
// threads. The GIL is released while simulating. The package's __init__.py turns the results into
// a dict and pandas data frames.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>

#include "bindings.hpp"
#include "ow/scenarios/runner.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "ow/scenarios/sweep.hpp"

namespace ow::python {
namespace {

namespace sc = ow::scenarios;

/// A scenario with a sweep: block is refused (as `owcomm run` does): one run of it would be its
/// push at the impulse in the file, not its result.
void refuseSweepBlock(const sc::ScenarioSpec& spec, const std::string& path) {
  if (spec.sweep) {
    throw py::value_error(path +
                          ": has a sweep: block, a bisection over many runs: the command "
                          "`owcomm sweep " +
                          path + "` runs it");
  }
}

/// One run: (summary.json text, column names, rows × columns array, footsteps.csv's text or "" for
/// a run that did not step).
py::tuple run(const std::string& path, const std::vector<std::string>& overrides,
              const std::string& data_dir, bool timeseries) {
  const sc::ScenarioSpec spec = sc::loadScenarioFile(path, overrides);
  refuseSweepBlock(spec, path);
  sc::RunOptions options;
  options.repo_root = data_dir;
  std::vector<double> values;
  if (timeseries) {
    const auto ticks = static_cast<std::size_t>(spec.duration_s / spec.timestep_s) + 2;
    values.reserve(ticks * sc::timeseriesColumns().size());
    options.on_row = [&values](const sc::TimeseriesRow& row) {
      sc::appendTimeseriesValues(row, values);
    };
  }
  std::string summary, footsteps;
  {
    py::gil_scoped_release release;
    const sc::RunResult r = sc::runScenario(spec, options);
    summary = sc::jsonText(sc::summaryToJson(r.summary));
    if (!r.footsteps.empty()) footsteps = sc::footstepsCsv(r.footsteps);
  }
  const std::size_t cols = sc::timeseriesColumns().size();
  py::array_t<double> table({values.size() / cols, cols});
  std::copy(values.begin(), values.end(), table.mutable_data());
  return py::make_tuple(summary, sc::timeseriesColumns(), table, footsteps);
}

/// The points of a sweep: their --set overrides, in point order.
std::vector<std::vector<std::string>> plan(const std::vector<std::string>& grid,
                                           const std::vector<std::string>& uniform, int samples,
                                           std::uint64_t seed) {
  sc::SweepPlan p;
  for (const std::string& g : grid) p.grid.push_back(sc::parseGridAxis(g));
  for (const std::string& u : uniform) p.uniform.push_back(sc::parseUniformAxis(u));
  p.samples = samples;
  p.seed = seed;
  return sc::sweepPoints(p);
}

/// A sweep: per point (its overrides, summary.json text or "" on a simulation error, the error).
py::list sweep(const std::string& path, const std::vector<std::string>& overrides,
               const std::vector<std::vector<std::string>>& points, int jobs,
               const std::string& data_dir) {
  if (jobs < 1)
    throw py::value_error("jobs: expected an integer >= 1, got " + std::to_string(jobs));
  // every point is loaded (validated) before anything runs, as `owcomm sweep` does
  std::vector<sc::ScenarioSpec> specs;
  for (const std::vector<std::string>& point : points) {
    specs.push_back(sc::loadSweepPoint(path, overrides, point, data_dir));
    refuseSweepBlock(specs.back(), path);
  }
  sc::RunOptions options;
  options.repo_root = data_dir;
  std::vector<std::string> summaries(specs.size()), errors(specs.size());
  {
    py::gil_scoped_release release;
    sc::parallelFor(specs.size(), jobs, [&](std::size_t k) {
      try {
        summaries[k] = sc::jsonText(sc::summaryToJson(sc::runScenario(specs[k], options).summary));
      } catch (const sc::SimulationError& e) {
        errors[k] = e.what();
      }
    });
  }
  py::list out;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    out.append(py::make_tuple(points[k], summaries[k], errors[k]));
  }
  return out;
}

}  // namespace

void bindHarness(py::module_& m) {
  // what() reads "SOURCE:LINE:COLUMN: KEY.PATH: expected WHAT, got WHAT"
  py::register_exception<sc::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  py::register_exception<sc::SimulationError>(m, "SimulationError", PyExc_RuntimeError);
  m.def("_run", &run, py::arg("path"), py::arg("overrides"), py::arg("data_dir"),
        py::arg("timeseries") = true);
  m.def("_sweep_points", &plan, py::arg("grid"), py::arg("uniform"), py::arg("samples"),
        py::arg("seed"));
  m.def("_sweep", &sweep, py::arg("path"), py::arg("overrides"), py::arg("points"), py::arg("jobs"),
        py::arg("data_dir"));
  m.def("timeseries_columns", &sc::timeseriesColumns, "timeseries.csv's columns, in file order");
}

}  // namespace ow::python
