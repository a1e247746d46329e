#pragma once
/// \file
/// The declarations of the catenary's configuration sections — top level, [layout], [[span]],
/// [supports], [[support]], [stitch], [wires.*], [droppers], [mesh], [shape] — as parameter tables
/// (parameter_table.hpp): read_catenary_case, the unknown-key check, the template and the key
/// reference all come from them.

#include <set>
#include <string>
#include <vector>

#include "ancat/io/parameter_table.hpp"

namespace ancat::io {

/// Top level: name, gravity (and the [[span]], [[support]] arrays).
const ParameterTable& catenary_root_parameters();
/// [layout]: spans, droppers, pre-sag.
const ParameterTable& layout_parameters();
/// [[span]]: per-span overrides.
const ParameterTable& span_parameters();
/// [supports]: every support unless overridden.
const ParameterTable& supports_parameters();
/// [[support]]: per-support overrides.
const ParameterTable& support_parameters();
/// [stitch]: stitch wires at the intermediate supports.
const ParameterTable& stitch_parameters();
/// [wires.contact], [wires.messenger], [wires.stitch] (`wire` is "contact", "messenger" or "stitch").
const ParameterTable& wire_parameters(const std::string& wire);
/// [droppers].
const ParameterTable& dropper_parameters();
/// [mesh].
const ParameterTable& mesh_parameters();
/// [shape]: shape-finding settings.
const ParameterTable& shape_parameters();
/// The catenary tables in template order.
std::vector<const ParameterTable*> catenary_tables();
/// Every dotted key of the catenary tables.
std::set<std::string> catenary_dotted_keys();

}  // namespace ancat::io
