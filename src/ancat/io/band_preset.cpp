#include "ancat/io/band_preset.hpp"

#include <algorithm>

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

namespace {

/// band_adequacy with the contact wire's element length described as `contact_what`.
BandAdequacy adequacy(double cutoff_hz, double element_length_m, double contact_element_length_m,
                      double time_step_s, const std::string& contact_what) {
  if (cutoff_hz > 200.0) return {false, "no convergence study above 200 Hz"};
  const BandPreset need = cutoff_hz <= 20.0 ? BandPreset{"20Hz", 0.25, 0.25, 5e-4} : BandPreset{"200Hz", 0.25, 0.1, 1e-4};
  constexpr double slack = 1.0 + 1e-9;  // the preset's own values pass
  std::string reason;
  const auto too_coarse = [&](double value, double limit, const std::string& what, const char* unit) {
    if (value <= limit * slack) return;
    reason += (reason.empty() ? "" : ", ") + fmt::format("{} {:g} {} > {:g} {}", what, value, unit, limit, unit);
  };
  too_coarse(contact_element_length_m, need.contact_element_length_m, contact_what, "m");
  too_coarse(element_length_m, need.element_length_m, "other elements", "m");
  too_coarse(time_step_s, need.time_step_s, "time step", "s");
  if (reason.empty()) return {true, ""};
  return {false, reason + " (run.band = \"" + need.name + "\" sets adequate values)"};
}

}  // namespace

BandAdequacy band_adequacy(double cutoff_hz, double element_length_m, double contact_element_length_m,
                           double time_step_s) {
  return adequacy(cutoff_hz, element_length_m, contact_element_length_m, time_step_s, "contact-wire elements");
}

BandAdequacy band_adequacy(double cutoff_hz, const model::MeshSpec& mesh, double line_length_m,
                           double analysis_start_m, double analysis_end_m, double time_step_s) {
  if (!mesh.contact_fine_range_m)
    return band_adequacy(cutoff_hz, mesh.element_length_m, mesh.contact_element_length_m, time_step_s);
  const auto [x0, x1] = *mesh.contact_fine_range_m;
  const double need0 = std::max(0.0, analysis_start_m - contact_fine_margin_m);
  const double need1 = std::min(line_length_m, analysis_end_m + contact_fine_margin_m);
  constexpr double slack = 1e-6;  // m
  const bool covered = x0 <= need0 + slack && x1 >= need1 - slack;
  if (covered)
    return adequacy(cutoff_hz, mesh.element_length_m, mesh.contact_element_length_m, time_step_s,
                    "contact-wire elements");
  const std::string what = fmt::format(
      "contact-wire elements within {:g} m of the analysis section, [{:g}, {:g}] m, where mesh.contact_fine_range_m "
      "[{:g}, {:g}] m does not reach,",
      contact_fine_margin_m, need0, need1, x0, x1);
  return adequacy(cutoff_hz, mesh.element_length_m, std::max(mesh.contact_element_length_m, mesh.element_length_m),
                  time_step_s, what);
}

}  // namespace ancat::io
