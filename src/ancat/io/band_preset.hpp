#pragma once
/// \file
/// Settings presets per frequency band (`run.band`, issue #14 item 3): the element lengths and the
/// time step the convergence study of docs/validation.md found adequate for the contact-force
/// statistics of that band (0–20 Hz: 0.25 m, 5e-4 s; 0–200 Hz: contact wire 0.1 m, the other wires
/// 0.25 m, 1e-4 s). Keys given explicitly (mesh.*, run.time_step_s) still override a preset.

#include <optional>
#include <string>

#include "ancat/io/toml_config.hpp"
#include "ancat/model/catenary_spec.hpp"

namespace ancat::io {

/// The settings of one band.
struct BandPreset {
  std::string name;                       ///< "20Hz" or "200Hz"
  double element_length_m = 0.25;         ///< messenger and stitch wires (m)
  double contact_element_length_m = 0.25; ///< contact wire (m)
  double time_step_s = 5e-4;              ///< nominal time step (s)
};

/// Whether a run's settings are adequate for the statistics up to a cut-off.
struct BandAdequacy {
  bool adequate = true;  ///< the settings are at least as fine as the study's for that band
  std::string reason;    ///< what is too coarse (empty when adequate)
};

/// Adequacy of element lengths (m) and time step (s) for statistics up to `cutoff_hz`: up to 20 Hz
/// the "20Hz" preset's settings or finer, up to 200 Hz the "200Hz" preset's; above 200 Hz no study.
BandAdequacy band_adequacy(double cutoff_hz, double element_length_m, double contact_element_length_m,
                           double time_step_s);

/// Margin (m) on either side of the analysis section that a contact-wire fine range
/// (model::MeshSpec::contact_fine_range_m) must cover: with 0.1 m on spans 6–8 of the seed case
/// ± 60 m and 0.25 m elsewhere, every 200 Hz statistic and the contact loss stayed within 0.22 % of
/// the fine mesh everywhere; ± 10–30 m moved contact loss by 0.8–1.3 % (docs/validation.md §3.1).
inline constexpr double contact_fine_margin_m = 60.0;

/// Adequacy as above for a mesh whose contact wire may be fine only in `mesh.contact_fine_range_m`:
/// the contact wire counts at `mesh.contact_element_length_m` when that range covers the analysis
/// section [analysis_start_m, analysis_end_m] (m) with contact_fine_margin_m on either side (as far as
/// the line of `line_length_m` reaches), else at the coarser of its two lengths.
BandAdequacy band_adequacy(double cutoff_hz, const model::MeshSpec& mesh, double line_length_m,
                           double analysis_start_m, double analysis_end_m, double time_step_s);

/// The preset named by `run.band` of `document`, or none when the key is absent; a ConfigError
/// (file, line, key) for an unknown band.
std::optional<BandPreset> band_preset(const ConfigDocument& document);

}  // namespace ancat::io
