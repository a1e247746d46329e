#pragma once
/// \file
/// Every key of an ancat input file (a catenary and its run), from the parameter tables of
/// catenary_parameters.hpp and run_parameters.hpp: the unknown-key set, the commented template of
/// `ancat config --print-defaults` and the reference of `ancat config --reference`
/// (docs/use/configuration-keys.md).

#include <set>
#include <string>

namespace ancat::io {

/// Every dotted key of a catenary input with its run ("layout.span_count", "run.time_step_s", …).
std::set<std::string> configuration_dotted_keys();
/// The input template with every key: the catenary sections, then the run's.
std::string configuration_template();
/// The key reference as Markdown: one table per section.
std::string configuration_reference();

}  // namespace ancat::io
