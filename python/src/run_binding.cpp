#include "run_binding.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "ancat/campaign/campaign.hpp"
#include "ancat/campaign/campaign_identity.hpp"
#include "ancat/core/error.hpp"
#include "ancat/identification/identification_study.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/identify_config.hpp"
#include "ancat/io/identify_output.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/run_summary.hpp"
#include "ancat/io/series_output.hpp"
#include "ancat/io/vtk_output.hpp"
#include "ancat/simulation/interaction_run.hpp"
#include "json_to_python.hpp"

namespace py = pybind11;

namespace ancat::python {

namespace {

py::array_t<double> to_numpy(const io::SeriesArray& array) {
  if (!array.matrix) {
    py::array_t<double> out(static_cast<py::ssize_t>(array.values.size()));
    std::copy(array.values.begin(), array.values.end(), out.mutable_data());
    return out;
  }
  py::array_t<double> out({static_cast<py::ssize_t>(array.rows), static_cast<py::ssize_t>(array.columns)});
  std::copy(array.values.begin(), array.values.end(), out.mutable_data());
  return out;
}

/// series.h5's layout as nested dicts: root arrays, "events" and "pantographs" (a list).
py::dict series_dict(const std::vector<io::SeriesArray>& arrays) {
  py::dict series, events;
  py::list pantographs;
  for (const io::SeriesArray& array : arrays) {
    if (array.group.empty()) {
      series[py::str(array.name)] = to_numpy(array);
    } else if (array.group == "events") {
      events[py::str(array.name)] = to_numpy(array);
    } else {
      const std::size_t k = std::stoul(array.group.substr(std::string("pantograph_").size()));
      while (pantographs.size() <= k) pantographs.append(py::dict());
      pantographs[k][py::str(array.name)] = to_numpy(array);
    }
  }
  series["events"] = events;
  series["pantographs"] = pantographs;
  return series;
}

/// Calls `callback(fraction)` (if not None) with the GIL held and raises a pending Ctrl-C or the
/// callback's exception as py::error_already_set, which unwinds the run.
void report_progress(const py::object& callback, double fraction) {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  if (!callback.is_none()) callback(fraction);
}

py::dict run(const std::string& file, const std::vector<std::string>& overrides, double speed_kmh,
             const std::string& out, const py::object& progress) {
  const io::ConfigDocument document = io::ConfigDocument::load(file, overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const io::RunCase run_case = io::read_run_case(document, input.spec, speed_kmh);
  simulation::RunResult result;
  std::optional<simulation::ShapedCatenary> shaped;
  {
    py::gil_scoped_release release;
    shaped.emplace(simulation::shape_catenary(input.spec, input.shape));
    if (!shaped->shape.converged) throw core::NumericalError(shaped->shape.message);
    // ParaView snapshots, as `ancat run` writes them (only into a results folder).
    io::VtkRecorder vtk(out, *shaped, out.empty() ? 0.0 : run_case.vtk_every_s, run_case.vtk_scale);
    result = simulation::run_interaction(
        *shaped, run_case.run, [&progress](double fraction) { report_progress(progress, fraction); },
        [&vtk](const dynamics::State& state, const simulation::RunResult& so_far) { vtk.observe(state, so_far); });
  }
  // Failed before its first step (the static lift of the pantographs): no series to summarise.
  if (result.t_s.empty()) throw core::NumericalError(result.message);
  const nlohmann::json summary = io::run_summary(document, input, run_case, *shaped, result);
  const std::vector<io::SeriesArray> series = io::run_series(result, run_case.run.time_step_s,
                                                             run_case.analysis.cutoffs_hz,
                                                             run_case.analysis.filter_order);
  if (!out.empty()) {  // the same files as `ancat run --out`
    io::write_series_hdf5(out + "/series.h5", result, run_case.run.time_step_s, run_case.analysis.cutoffs_hz,
                          run_case.analysis.filter_order);
    if (run_case.output_csv) io::write_series_csv(out + "/series.csv", result);
    io::write_json(out + "/summary.json", summary);
  }
  if (!result.completed) throw core::NumericalError(result.message);
  py::dict dict;
  dict["summary"] = to_python(summary);
  dict["series"] = series_dict(series);
  return dict;
}

py::dict campaign(const std::string& file, const std::vector<std::string>& overrides, int samples,
                  std::uint64_t seed, const std::vector<double>& speeds, int threads, const std::string& out,
                  bool resume, const py::object& progress) {
  const io::ConfigDocument document = io::ConfigDocument::load(file, overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  campaign::CampaignSpec spec{input.spec, input.shape, io::read_run_case(document, input.spec), speeds, samples,
                              seed, document.source_name(), {}};
  if (spec.speeds_kmh.empty()) spec.speeds_kmh = {spec.run.run.speed_kmh};
  spec.identity = campaign::campaign_identity(document, file, spec.run, input.spec, seed);
  // The callback runs on the worker threads (with the GIL); its first exception is raised when
  // the campaign has finished (a worker must not throw).
  std::size_t total = 0;
  std::optional<py::error_already_set> failure;
  const campaign::CampaignSink sink{
      [&total](const campaign::CampaignStarted& s) { total = s.to_do; },
      [&](const campaign::RunFinished& r) {
        py::gil_scoped_acquire gil;
        if (failure || progress.is_none()) return;
        try {
          progress(total > 0 ? static_cast<double>(r.finished) / static_cast<double>(total) : 1.0);
        } catch (py::error_already_set& error) {
          failure.emplace(std::move(error));
        }
      }};
  nlohmann::json summary;
  {
    py::gil_scoped_release release;
    summary = campaign::run_campaign(spec, {out, threads, resume}, sink);
  }
  if (failure) throw std::move(*failure);
  py::dict dict;
  dict["campaign"] = to_python(summary);
  return dict;
}

py::dict identify(const std::string& file, const std::vector<std::string>& overrides, const std::string& out) {
  const io::ConfigDocument document = io::ConfigDocument::load(file, overrides);
  const identification::IdentifySpec spec = io::read_identify_spec(document);
  std::vector<std::string> columns;
  for (const identification::IdentifyChannel& c : spec.channels) columns.push_back(c.column);
  std::vector<identification::GroupIdentification> groups;
  {
    py::gil_scoped_release release;
    for (const identification::IdentifyPassage& passage : spec.passages) {
      const identification::UpliftRecord record = io::read_uplift_record(passage.file, spec.time_column, columns);
      for (identification::GroupIdentification& g : identification::identify_passage(spec, passage, record))
        groups.push_back(std::move(g));
    }
  }
  const std::vector<identification::PointSummary> points = identification::summarise_points(spec, groups);
  if (!out.empty()) io::write_identification(out, document.source_name(), spec, groups, points);
  const io::IdentificationFiles files = io::identification_files(document.source_name(), spec, groups, points);
  if (!files.fitted) throw core::NumericalError("no point and passage gave a Rayleigh fit");
  py::dict tables;
  for (const auto& [name, text] : files.csv) tables[py::str(name.substr(0, name.size() - 4))] = py::str(text);
  py::dict dict;
  dict["summary"] = to_python(files.summary);
  dict["tables"] = tables;
  return dict;
}

}  // namespace

void add_run_bindings(py::module_& m) {
  m.def("run", &run, py::arg("file"), py::arg("overrides") = std::vector<std::string>{},
        py::arg("speed_kmh") = 0.0, py::arg("out") = std::string(), py::arg("progress") = py::none(),
        "A dynamic run of `file`: {\"summary\": summary.json as a dict, \"series\": series.h5's arrays}; "
        "writes summary.json and series.h5 into `out` when given. `progress(fraction)` is called every 1 % "
        "of the distance; Ctrl-C stops the run with KeyboardInterrupt.");
  m.def("campaign", &campaign, py::arg("file"), py::arg("overrides"), py::arg("samples"), py::arg("seed"),
        py::arg("speeds"), py::arg("threads"), py::arg("out"), py::arg("resume"), py::arg("progress") = py::none(),
        "`ancat mc` through the library: {\"campaign\": campaign.json as a dict}; samples.jsonl in `out`. "
        "`progress(fraction)` after each finished run (its exception is raised when the campaign ends).");
  m.def("identify", &identify, py::arg("file"), py::arg("overrides") = std::vector<std::string>{},
        py::arg("out") = std::string(),
        "`ancat identify` through the library: {\"summary\": summary.json as a dict, \"tables\": the CSV "
        "files' texts by name (modes, stabilisation, damping, rayleigh, zeta_curve)}; the files also in `out`.");
}

}  // namespace ancat::python
