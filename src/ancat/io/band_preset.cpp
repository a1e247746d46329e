#include "ancat/io/band_preset.hpp"

#include <fmt/format.h>

#include "ancat/io/run_parameters.hpp"

namespace ancat::io {

std::optional<BandPreset> band_preset(const ConfigDocument& document) {
  const ConfigSection run = document.root().section("run");
  if (!run.contains("band")) return std::nullopt;
  const std::string name = run_parameters().string(run, "band");
  if (name == "20Hz") return BandPreset{name, 0.25, 0.25, 5e-4};
  return BandPreset{name, 0.25, 0.1, 1e-4};  // "200Hz" (the table allows no other)
}

BandAdequacy band_adequacy(double cutoff_hz, double element_length_m, double contact_element_length_m,
                           double time_step_s) {
  if (cutoff_hz > 200.0) return {false, "no convergence study above 200 Hz"};
  const BandPreset need = cutoff_hz <= 20.0 ? BandPreset{"20Hz", 0.25, 0.25, 5e-4} : BandPreset{"200Hz", 0.25, 0.1, 1e-4};
  constexpr double slack = 1.0 + 1e-9;  // the preset's own values pass
  std::string reason;
  const auto too_coarse = [&](double value, double limit, const char* what, const char* unit) {
    if (value <= limit * slack) return;
    reason += (reason.empty() ? "" : ", ") + fmt::format("{} {:g} {} > {:g} {}", what, value, unit, limit, unit);
  };
  too_coarse(contact_element_length_m, need.contact_element_length_m, "contact-wire elements", "m");
  too_coarse(element_length_m, need.element_length_m, "other elements", "m");
  too_coarse(time_step_s, need.time_step_s, "time step", "s");
  if (reason.empty()) return {true, ""};
  return {false, reason + " (run.band = \"" + need.name + "\" sets adequate values)"};
}

}  // namespace ancat::io
