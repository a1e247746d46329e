#pragma once
/// \file
/// Reads a catenary description (TOML) into model::CatenarySpec. Every key is documented in the
/// template printed by `ancat config --print-defaults` (io/configuration_keys.hpp).

#include <string_view>

#include "ancat/io/toml_config.hpp"
#include "ancat/model/catenary_spec.hpp"
#include "ancat/statics/shape_finding.hpp"

namespace ancat::io {

/// A catenary with its shape-finding settings.
struct CatenaryCase {
  model::CatenarySpec spec;     ///< the design
  statics::ShapeOptions shape;  ///< shape-finding settings
};

/// Reads and validates; throws core::ConfigError naming file, line and key.
CatenaryCase read_catenary_case(const ConfigDocument& document);

}  // namespace ancat::io
