#include "static_binding.hpp"

#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "ancat/core/atomic_file.hpp"
#include "ancat/core/error.hpp"
#include "ancat/damping/damping_spec.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/catenary_output.hpp"
#include "ancat/io/damping_output.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/io/run_config.hpp"
#include "json_to_python.hpp"

namespace py = pybind11;

namespace ancat::python {

namespace {

/// {"summary": dict, "tables": {name without .csv: text}}, the files also into `out` if given.
py::dict result(const nlohmann::json& summary, const std::string& summary_name,
                const std::vector<std::pair<std::string, std::string>>& tables, const std::string& out) {
  if (!out.empty()) {
    io::write_json(std::filesystem::path(out) / summary_name, summary);
    for (const auto& [name, text] : tables) core::write_file_atomically(std::filesystem::path(out) / name, text);
  }
  py::dict texts;
  for (const auto& [name, text] : tables) texts[py::str(name.substr(0, name.size() - 4))] = py::str(text);
  py::dict dict;
  dict["summary"] = to_python(summary);
  dict["tables"] = texts;
  return dict;
}

void check(const std::string& file, const std::vector<std::string>& overrides) {
  const io::ConfigDocument document = io::ConfigDocument::load(file, overrides);
  io::read_catenary_case(document);
}

py::dict shape(const std::string& file, const std::vector<std::string>& overrides, const std::string& out) {
  const io::ConfigDocument document = io::ConfigDocument::load(file, overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  std::optional<simulation::ShapedCatenary> shaped;
  {
    py::gil_scoped_release release;
    shaped.emplace(simulation::shape_catenary(input.spec, input.shape));
  }
  const nlohmann::json summary = io::shape_summary(document, input, *shaped);
  if (!shaped->shape.converged) {
    if (!out.empty()) io::write_json(std::filesystem::path(out) / "shape.json", summary);
    throw core::NumericalError(shaped->shape.message);
  }
  return result(summary, "shape.json",
                {{"droppers.csv", io::dropper_table(shaped->report)}, {"geometry.csv", io::geometry_table(*shaped)}},
                out);
}

py::dict elasticity(const std::string& file, const std::vector<std::string>& overrides, int span, double force_N,
                    double step_m, const std::string& out, const py::object& progress) {
  const io::ConfigDocument document = io::ConfigDocument::load(file, overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  std::optional<io::ElasticityStudy> study;
  {
    py::gil_scoped_release release;
    // progress(fraction) after each load position, with the GIL; Ctrl-C unwinds the sweep.
    study.emplace(io::elasticity_study(input, span, force_N, step_m, [&progress](double fraction) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!progress.is_none()) progress(fraction);
    }));
  }
  return result(io::elasticity_summary(document, *study), "elasticity.json",
                {{"elasticity.csv", io::elasticity_table(*study)}}, out);
}

py::dict damping_tables(const std::string& file, const std::vector<std::string>& overrides, const std::string& out) {
  const io::ConfigDocument document = io::ConfigDocument::load(file, overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const damping::DampingSpec spec = io::read_damping_spec(document);
  const damping::DampingProfile profile = damping::make_model(spec, input.spec)->profile();
  const auto tables = io::damping_tables(spec, input.spec, profile);
  if (!out.empty())
    for (const auto& [name, text] : tables) core::write_file_atomically(std::filesystem::path(out) / name, text);
  py::dict texts;
  for (const auto& [name, text] : tables)
    texts[py::str(name.substr(std::string("damping_").size(), name.size() - 12))] = py::str(text);
  return texts;
}

}  // namespace

void add_static_bindings(py::module_& m) {
  m.def("check", &check, py::arg("file"), py::arg("overrides") = std::vector<std::string>{},
        "Reads and validates a catenary file (ConfigError naming file, line and key).");
  m.def("shape", &shape, py::arg("file"), py::arg("overrides"), py::arg("out") = std::string(),
        "Shape finding: {\"summary\": shape.json, \"tables\": droppers, geometry CSV texts}.");
  m.def("elasticity", &elasticity, py::arg("file"), py::arg("overrides"), py::arg("span"), py::arg("force_N"),
        py::arg("step_m"), py::arg("out") = std::string(), py::arg("progress") = py::none(),
        "Static elasticity of a span: {\"summary\": elasticity.json, \"tables\": {\"elasticity\": CSV text}}; "
        "`progress(fraction)` after each load position.");
  m.def("damping_tables", &damping_tables, py::arg("file"), py::arg("overrides"), py::arg("out") = std::string(),
        "`ancat damping`'s tables as CSV texts: profile, elements, ratio and (measured models) points.");
}

}  // namespace ancat::python
