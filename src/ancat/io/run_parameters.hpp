#pragma once
/// \file
/// The declarations of the run's configuration sections — [run], [[run.pantograph]], [damping],
/// [analysis] — as parameter tables (parameter_table.hpp): read_run_case, the unknown-key check,
/// the template and the key reference all come from them.

#include <set>
#include <string>

#include "ancat/io/parameter_table.hpp"

namespace ancat::io {

/// [run]: the dynamic run.
const ParameterTable& run_parameters();
/// [[run.pantograph]]: one entry per pantograph.
const ParameterTable& pantograph_parameters();
/// [damping]: the catenary damping model.
const ParameterTable& damping_parameters();
/// [analysis]: the contact-force statistics.
const ParameterTable& analysis_parameters();
/// Every dotted key of the four sections (for the unknown-key check of a whole file).
std::set<std::string> run_dotted_keys();
/// The four sections as commented TOML (the run part of `ancat config --print-defaults`).
std::string run_template();
/// The four sections as Markdown tables (the run part of the key reference).
std::string run_reference();
}  // namespace ancat::io
