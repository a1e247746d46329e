#pragma once
/// \file
/// The declarations of the identification input (`ancat identify`) — [identify],
/// [[identify.channel]], [[identify.passage]] — as parameter tables (parameter_table.hpp).

#include <set>
#include <string>

#include "ancat/io/parameter_table.hpp"

namespace ancat::io {

/// [identify]: method, preprocessing, orders, stabilisation criteria.
const ParameterTable& identify_parameters();
/// [[identify.channel]]: one entry per measured point.
const ParameterTable& identify_channel_parameters();
/// [[identify.passage]]: one entry per record.
const ParameterTable& identify_passage_parameters();
/// The three tables as Markdown (the identification part of the key reference).
std::string identify_reference();

}  // namespace ancat::io
