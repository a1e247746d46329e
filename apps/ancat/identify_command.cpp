// `ancat identify FILE [--out DIR] [--set key=value]...`: modal damping from measured uplift
// (issue #7). For every passage and measurement point: the free-vibration window, subspace
// identification over a range of model orders, the stabilisation diagram, the stable physical
// modes and the Rayleigh α, β fitted to their damping ratios; the result in the damping
// measurement format, ready for `ancat damping` and `ancat mc`.

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/atomic_file.hpp"
#include "ancat/core/version.hpp"
#include "ancat/identification/identification_study.hpp"
#include "ancat/io/identify_config.hpp"
#include "ancat/io/identify_output.hpp"
#include "command.hpp"

namespace ancat::app {

namespace {

struct IdentifyOptions {
  CommonOptions common;
  std::string max_memory;  // --max-memory, as given
};

int run_identify_command(const IdentifyOptions& identify_options) {
  const CommonOptions& options = identify_options.common;
  const io::ConfigDocument document = io::ConfigDocument::load(options.file, options.overrides);
  identification::IdentifySpec spec = io::read_identify_spec(document);
  spec.subspace.memory_limit_bytes = parse_memory_limit(identify_options.max_memory);
  const std::filesystem::path out = results_folder(options, "identify");
  core::create_folder(out);
  std::vector<std::string> columns;
  for (const identification::IdentifyChannel& c : spec.channels) columns.push_back(c.column);
  fmt::print("ancat {} identify: {} point(s), {} passage(s), method {}\n", version_string, spec.channels.size(),
             spec.passages.size(), spec.method_name);
  std::vector<identification::GroupIdentification> groups;
  for (const identification::IdentifyPassage& passage : spec.passages) {
    const identification::UpliftRecord record = io::read_uplift_record(passage.file, spec.time_column, columns);
    for (identification::GroupIdentification& g : identification::identify_passage(spec, passage, record))
      groups.push_back(std::move(g));
  }
  for (const identification::GroupIdentification& g : groups)
    if (!g.failure.empty())
      for (const identification::IdentifyChannel* c : g.channels)
        fmt::print(stderr, "warning: {} {} passage {}: {}\n", damping::to_string(c->wire), c->point, g.passage,
                   g.failure);
  const std::vector<identification::PointSummary> points = identification::summarise_points(spec, groups);
  io::write_identification(out, document.source_name(), spec, groups, points);
  fmt::print("  wire       point   passages  alpha (1/s) mean   std        beta (s) mean   std\n");
  for (const identification::PointSummary& p : points)
    fmt::print("  {:10s} {:7s} {:8d}  {:16.5f} {:10.5f}  {:14.4e} {:10.3e}\n", damping::to_string(p.channel->wire),
               p.channel->point, p.passages, p.alpha.mean, p.alpha.deviation, p.beta.mean, p.beta.deviation);
  fmt::print(
      "results in {}/ (damping.csv, rayleigh.csv, modes.csv, stabilisation.csv, zeta_curve.csv, "
      "summary.json)\n",
      out.string());
  return 0;  // points or passages without a fit are warned about and listed as failed in summary.json
}

}  // namespace

Command add_identify_command(CLI::App& app) {
  auto options = std::make_shared<IdentifyOptions>();
  CLI::App* command = app.add_subcommand(
      "identify",
      "Rayleigh damping from measured uplift: free-vibration window, subspace identification "
      "(ERA / Cov-SSI), stabilisation diagram, stable modes, non-negative Rayleigh fit with 95 % intervals; "
      "writes damping.csv for ancat damping and ancat mc");
  add_common_options(*command, options->common, true);
  command
      ->add_option("--max-memory", options->max_memory,
                   "a point or passage whose data matrix and SVD would need more than SIZE (16G, 500M) fails "
                   "with the sizes named instead of being built (default 80 % of the machine's memory)")
      ->type_name("SIZE");
  return {command, [options] { return run_identify_command(*options); }};
}

}  // namespace ancat::app
