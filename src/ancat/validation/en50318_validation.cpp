#include "ancat/validation/en50318_validation.hpp"

#include <algorithm>
#include <exception>
#include <mutex>

#include <fmt/format.h>

#include "ancat/core/error.hpp"
#include "ancat/core/task_pool.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/run_statistics.hpp"
#include "ancat/postprocess/en50318_reference.hpp"
#include "ancat/simulation/interaction_run.hpp"

namespace ancat::validation {

namespace {

io::ConfigDocument case_document(const std::vector<std::string>& overrides) {
  return io::ConfigDocument::parse(en50318_2002_case(), "<built-in en50318-2002>", overrides);
}

/// The spread's start offsets (m): j·L/count, j = 0 … count − 1, L the span of the nominal start
/// (the leading pantograph's, `start`).
std::vector<double> spread_offsets(const std::vector<std::string>& overrides, int count, double& start) {
  std::vector<double> offsets{0.0};
  start = 0.0;
  if (count <= 1) return offsets;
  const io::ConfigDocument document = case_document(overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const io::RunCase run_case = io::read_run_case(document, input.spec, 250.0);
  start = run_case.run.pantographs[0].start_x_m;
  for (const simulation::PantographPlacement& p : run_case.run.pantographs) start = std::max(start, p.start_x_m);
  std::size_t span = 0;
  while (span + 1 < input.spec.spans.size() && input.spec.support_x(span + 1) <= start) ++span;
  const double length = input.spec.support_x(span + 1) - input.spec.support_x(span);
  for (int j = 1; j < count; ++j) offsets.push_back(j * length / count);
  if (start + offsets.back() >= input.spec.support_x(kFirstSpan) - 1e-9)
    throw core::ConfigError("--spread", 0, "spread",
                            fmt::format("the last start point ({:.1f} m) must lie before the analysis section ({:.1f} m)",
                                        start + offsets.back(), input.spec.support_x(kFirstSpan)));
  return offsets;
}

SpeedValidation validate_at(double speed, const std::vector<std::string>& overrides,
                            const std::function<void(double)>& progress, double start_offset_m = 0.0) {
  const io::ConfigDocument document = case_document(overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const double x0 = input.spec.support_x(kFirstSpan), x1 = input.spec.support_x(kLastSpan + 1);
  io::RunCase run_case = io::read_run_case(document, input.spec, speed);
  simulation::RunSpec& run = run_case.run;
  for (simulation::PantographPlacement& p : run.pantographs) {  // the spread: the whole train starts further on
    p.start_x_m += start_offset_m;
    p.lower_at_m += start_offset_m;
  }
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
                      value >= range.low - 1e-9 && value <= range.high + 1e-9, {}});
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
                                                   const std::function<void(double)>& progress,
                                                   const SpreadOptions& spread) {
  std::vector<SpeedValidation> speeds;
  const std::vector<double> list{250.0, 300.0};
  double nominal_start = 0.0;  // leading pantograph (m)
  const std::vector<double> offsets = spread_offsets(overrides, spread.count, nominal_start);  // before any run
  const double runs = static_cast<double>(list.size() * offsets.size());
  for (std::size_t k = 0; k < list.size(); ++k) {
    std::function<void(double)> part;
    if (progress) part = [&progress, k, runs](double f) { progress((static_cast<double>(k) + f) / runs); };
    speeds.push_back(validate_at(list[k], overrides, part));
    if (on_speed) on_speed(speeds.back());
  }
  if (offsets.size() <= 1) return speeds;
  // The spread runs, (speed, start) in index order on the threads; each is a pure function of its index.
  const std::size_t per_speed = offsets.size() - 1;
  std::vector<SpeedValidation> extra(list.size() * per_speed);
  std::vector<std::exception_ptr> failures(extra.size());
  std::vector<double> done(extra.size(), 0.0);
  std::mutex report;
  core::run_tasks(extra.size(), spread.threads, [&](std::size_t i) {
    const std::function<void(double)> part = [&, i](double f) {
      if (!progress) return;
      const std::lock_guard<std::mutex> lock(report);
      done[i] = f;
      double sum = static_cast<double>(list.size());
      for (double d : done) sum += d;
      progress(sum / runs);
    };
    try {
      extra[i] = validate_at(list[i / per_speed], overrides, part, offsets[1 + i % per_speed]);
    } catch (...) {
      failures[i] = std::current_exception();
    }
  });
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
  for (std::size_t k = 0; k < list.size(); ++k) {
    SpeedValidation& v = speeds[k];
    for (double offset : offsets) v.spread_start_m.push_back(nominal_start + offset);
    for (std::size_t r = 0; r < v.rows.size(); ++r) {
      v.rows[r].spread.push_back(v.rows[r].value);
      for (std::size_t j = 0; j < per_speed; ++j) v.rows[r].spread.push_back(extra[k * per_speed + j].rows[r].value);
    }
  }
  return speeds;
}

std::pair<double, double> spread_range(const QuantityCheck& row) {
  if (row.spread.empty()) return {row.value, row.value};
  const auto [low, high] = std::minmax_element(row.spread.begin(), row.spread.end());
  return {*low, *high};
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
       "about 0.5 N (2 %) under 26-31 N, inside the case's start-point spread (25.1-26.6 N for start points "
       "60-110 m, ancat validate --spread); set by the contact wire's own sag between droppers with no pre-sag (a "
       "30 mm pre-sag gives 26.5 N); no plausible change of an assumed input reaches the range, none was tuned "
       "(docs/validation.md §1)"},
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
      if (!row.spread.empty()) {
        const auto [low, high] = spread_range(row);
        rows.back()["spread"] = {{"values", row.spread}, {"min", low}, {"max", high}};
      }
      if (const std::string why = known_deviation(v.speed_kmh, row, overrides); !why.empty())
        rows.back()["known_deviation"] = why;
    }
    report["speeds"][fmt::format("{:.0f}", v.speed_kmh)] = {
        {"rows", rows}, {"statistics_20Hz", v.statistics_20Hz}, {"wall_time_s", v.wall_time_s}, {"dof", v.dof}};
    if (!v.spread_start_m.empty()) report["speeds"][fmt::format("{:.0f}", v.speed_kmh)]["spread_start_m"] = v.spread_start_m;
  }
  report["pass"] = all_pass(speeds);
  return report;
}

}  // namespace ancat::validation
