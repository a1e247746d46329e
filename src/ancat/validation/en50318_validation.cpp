#include "ancat/validation/en50318_validation.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/run_statistics.hpp"
#include "ancat/postprocess/en50318_reference.hpp"
#include "ancat/simulation/interaction_run.hpp"

namespace ancat::validation {

namespace {

SpeedValidation validate_at(double speed, const std::vector<std::string>& overrides,
                            const std::function<void(double)>& progress) {
  const io::ConfigDocument document = io::ConfigDocument::parse(en50318_2002_case(), "<built-in en50318-2002>", overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const double x0 = input.spec.support_x(kFirstSpan), x1 = input.spec.support_x(kLastSpan + 1);
  io::RunCase run_case = io::read_run_case(document, input.spec, speed);
  simulation::RunSpec& run = run_case.run;
  // Run until the pantograph has left the analysis section by one span (boundary effects).
  if (!document.contains("run.distance_m"))
    run.distance_m = std::min(input.spec.support_x(kLastSpan + 2), input.spec.length()) - run.pantographs[0].start_x_m;
  simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
  if (!shaped.shape.converged) throw core::NumericalError(shaped.shape.message);
  const simulation::RunResult result = simulation::run_interaction(shaped, run, progress);
  if (!result.completed) throw core::NumericalError(result.message);
  std::vector<double> window;
  SpeedValidation v;
  v.speed_kmh = speed;
  v.statistics_20Hz = io::filtered_statistics(result, run, 0, x0, x1, window).at("20Hz");
  double uplift = 0.0;
  for (std::size_t k = 0; k < shaped.catenary.supports.size(); ++k) {
    const double xs = shaped.catenary.supports[k].x_m;
    if (xs < x0 - 1e-9 || xs > x1 + 1e-9) continue;
    for (double u : result.support_uplift_m[k]) uplift = std::max(uplift, u);
  }
  v.statistics_20Hz["uplift_max_mm"] = 1e3 * uplift;
  for (const postprocess::ReferenceRange& range : postprocess::en50318_2002_ranges(speed)) {
    const double value = v.statistics_20Hz.at(range.quantity).get<double>();
    v.rows.push_back({range.quantity, range.label, range.tag, range.low, range.high, value,
                      value >= range.low - 1e-9 && value <= range.high + 1e-9});
  }
  v.wall_time_s = result.wall_time_s;
  v.dof = shaped.system.dof_count();
  v.formulation = run.formulation == simulation::Formulation::nonlinear ? "nonlinear" : "linearised";
  v.time_step_s = run.time_step_s;
  return v;
}

}  // namespace

std::vector<SpeedValidation> validate_en50318_2002(const std::vector<std::string>& overrides,
                                                   const std::function<void(const SpeedValidation&)>& on_speed,
                                                   const std::function<void(double)>& progress) {
  std::vector<SpeedValidation> speeds;
  const std::vector<double> list{250.0, 300.0};
  for (std::size_t k = 0; k < list.size(); ++k) {
    std::function<void(double)> part;
    if (progress)
      part = [&progress, k, &list](double f) { progress((static_cast<double>(k) + f) / static_cast<double>(list.size())); };
    speeds.push_back(validate_at(list[k], overrides, part));
    if (on_speed) on_speed(speeds.back());
  }
  return speeds;
}

bool all_pass(const std::vector<SpeedValidation>& speeds) {
  for (const SpeedValidation& v : speeds)
    for (const QuantityCheck& row : v.rows)
      if (!row.pass) return false;
  return true;
}

const std::vector<KnownDeviation>& known_deviations() {
  static const std::vector<KnownDeviation> list{
      {250.0, "std_N",
       "about 0.5 N (2 %) under 26-31 N: the reconstructed case has no pre-sag (a 30 mm pre-sag gives 26.5 N); no "
       "other plausible change of an assumed input reaches the range, none was tuned (docs/validation.md §1)"},
      {250.0, "stat_min_N",
       "follows from the low sigma: Fm - 3 sigma about 2.7 N over 20-40 N (docs/validation.md §1)"},
  };
  return list;
}

std::string known_deviation(double speed_kmh, const QuantityCheck& row, const std::vector<std::string>& overrides) {
  if (row.pass || !overrides.empty()) return {};
  for (const KnownDeviation& known : known_deviations())
    if (known.speed_kmh == speed_kmh && known.quantity == row.quantity) return known.explanation;
  return {};
}

nlohmann::json validation_report(const std::vector<SpeedValidation>& speeds, const std::string& case_name,
                                 const std::vector<std::string>& overrides) {
  nlohmann::json report{{"ancat_version", version_string},
                        {"case", case_name},
                        {"overrides", overrides},
                        {"analysis_spans", {kFirstSpan, kLastSpan}}};
  for (const SpeedValidation& v : speeds) {
    nlohmann::json rows = nlohmann::json::array();
    for (const QuantityCheck& row : v.rows) {
      rows.push_back({{"quantity", row.quantity},
                      {"low", row.low},
                      {"high", row.high},
                      {"value", row.value},
                      {"tag", row.tag},
                      {"pass", row.pass}});
      if (const std::string why = known_deviation(v.speed_kmh, row, overrides); !why.empty())
        rows.back()["known_deviation"] = why;
    }
    report["speeds"][fmt::format("{:.0f}", v.speed_kmh)] = {
        {"rows", rows}, {"statistics_20Hz", v.statistics_20Hz}, {"wall_time_s", v.wall_time_s}, {"dof", v.dof}};
  }
  report["pass"] = all_pass(speeds);
  return report;
}

}  // namespace ancat::validation
