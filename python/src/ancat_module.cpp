// ancat._ancat: the compiled part of the Python package. Runs and campaigns call the library
// (run_binding.hpp); the other commands run the command line in-process (the same commands and
// messages as the executable); library errors become Python exceptions
// (ConfigError ⊂ ValueError, IoError ⊂ OSError, NumericalError ⊂ RuntimeError) carrying the
// CLI's message; the damping profile comes back as NumPy arrays directly.

#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/damping/spatial_damping.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/run_config.hpp"
#include "cli.hpp"
#include "run_binding.hpp"
#include "static_binding.hpp"

namespace py = pybind11;

namespace {

py::array_t<double> array(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

/// α(η), β(η) of the three wires at `points` positions in [0, 1] for a config file.
py::dict damping_profile(const std::string& file, const std::vector<std::string>& overrides, int points) {
  if (points < 2) throw std::invalid_argument("points must be >= 2");
  const ancat::io::ConfigDocument document = ancat::io::ConfigDocument::load(file, overrides);
  const ancat::io::CatenaryCase input = ancat::io::read_catenary_case(document);
  const ancat::damping::DampingSpec spec = ancat::io::read_damping_spec(document);
  const ancat::damping::DampingProfile profile = ancat::damping::make_model(spec, input.spec)->profile();
  py::dict out;
  std::vector<double> eta;
  for (int i = 0; i < points; ++i) eta.push_back(static_cast<double>(i) / (points - 1));
  out["eta"] = array(eta);
  for (ancat::damping::Wire wire :
       {ancat::damping::Wire::contact, ancat::damping::Wire::messenger, ancat::damping::Wire::stitch}) {
    std::vector<double> alpha, beta;
    for (double e : eta) {
      alpha.push_back(profile.of(wire).at(e).alpha);
      beta.push_back(profile.of(wire).at(e).beta);
    }
    out[("alpha_" + ancat::damping::to_string(wire)).c_str()] = array(alpha);
    out[("beta_" + ancat::damping::to_string(wire)).c_str()] = array(beta);
  }
  out["model"] = ancat::damping::to_string(spec.kind);
  return out;
}

}  // namespace

PYBIND11_MODULE(_ancat, m) {
  m.doc() = "Compiled core of the ancat package: the command line in-process and direct queries.";
  m.attr("version") = ancat::version_string;
  static py::exception<ancat::core::ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  static py::exception<ancat::core::IoError> io_error(m, "IoError", PyExc_OSError);
  static py::exception<ancat::core::NumericalError> numerical_error(m, "NumericalError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const ancat::core::ConfigError& e) {
      config_error(e.what());
    } catch (const ancat::core::IoError& e) {
      io_error(e.what());
    } catch (const ancat::core::NumericalError& e) {
      numerical_error(e.what());
    }
  });
  m.def(
      "cli",
      [](const std::vector<std::string>& args) {
        std::vector<std::string> argv{"ancat"};
        argv.insert(argv.end(), args.begin(), args.end());
        py::gil_scoped_release release;  // campaigns run threads; nothing here touches Python
        return ancat::app::run_cli(argv, true);
      },
      py::arg("args"),
      "Runs `ancat <args>` in this process; returns the exit code, raises ConfigError, IoError or "
      "NumericalError with the command line's message.");
  ancat::python::add_run_bindings(m);
  ancat::python::add_static_bindings(m);
  m.def("damping_profile", &damping_profile, py::arg("file"), py::arg("overrides") = std::vector<std::string>{},
        py::arg("points") = 201,
        "alpha(eta), beta(eta) of the contact, messenger and stitch wires (1/s, s) on `points` positions of "
        "the span, as the [damping] section of `file` defines them; a dict of NumPy arrays.");
}
