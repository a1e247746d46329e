#pragma once
/// \file
/// The declarations of the single-wire input of `ancat static` (the verification case of the core)
/// — [wire], [mesh], [load], [analysis], [modal], [solver] — as parameter tables
/// (parameter_table.hpp).

#include <string>
#include <vector>

#include "ancat/io/parameter_table.hpp"

namespace ancat::io {

/// The six tables, in file order.
std::vector<const ParameterTable*> wire_static_tables();
/// The table of `section` ("wire", "mesh", "load", "analysis", "modal", "solver").
const ParameterTable& wire_static_parameters(const std::string& section);
/// The tables as Markdown (the `ancat static` part of the key reference).
std::string wire_static_reference();

}  // namespace ancat::io
