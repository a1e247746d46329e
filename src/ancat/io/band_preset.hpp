#pragma once
/// \file
/// Settings presets per frequency band (`run.band`, issue #14 item 3): the element lengths and the
/// time step the convergence study of docs/validation.md found adequate for the contact-force
/// statistics of that band (0–20 Hz: 0.25 m, 5e-4 s; 0–200 Hz: contact wire 0.1 m, the other wires
/// 0.25 m, 1e-4 s). Keys given explicitly (mesh.*, run.time_step_s) still override a preset.

#include <optional>
#include <string>

#include "ancat/io/toml_config.hpp"

namespace ancat::io {

/// The settings of one band.
struct BandPreset {
  std::string name;                       ///< "20Hz" or "200Hz"
  double element_length_m = 0.25;         ///< messenger and stitch wires (m)
  double contact_element_length_m = 0.25; ///< contact wire (m)
  double time_step_s = 5e-4;              ///< nominal time step (s)
};

/// The preset named by `run.band` of `document`, or none when the key is absent; a ConfigError
/// (file, line, key) for an unknown band.
std::optional<BandPreset> band_preset(const ConfigDocument& document);

}  // namespace ancat::io
