// `ancat mc FILE --samples N [--seed S] [--threads T] [--speeds 160,190,...] [--resume] --out DIR`:
// Monte Carlo over the stochastic damping of issue #6. Per speed: the constant-damping and the
// mean-spatial-damping reference runs, then N stochastic samples. Every finished run is appended
// to DIR/samples.jsonl at once, after a first line that records the campaign's identity (input
// SHA-256, overrides, resolved settings); --resume refuses a different identity and skips what is
// there; DIR/campaign.json summarises.

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "ancat/campaign/mpi/mpi_session.hpp"
#include "ancat/campaign/sample_statistics.hpp"
#include "ancat/campaign/task_pool.hpp"
#include "ancat/core/atomic_file.hpp"
#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/damping/spatial_damping.hpp"
#include "ancat/damping/stochastic_damping.hpp"
#include "ancat/io/campaign_identity.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/simulation/interaction_run.hpp"
#include "command.hpp"
#include "run_figures.hpp"

namespace ancat::app {

namespace {

struct McOptions {
  CommonOptions common;
  int samples = 10;
  std::uint64_t seed = 1;
  int threads = 1;
  std::string speeds;
  bool resume = false;
};

struct Task {
  double speed_kmh = 0.0;
  std::string kind;  // "constant", "mean_spatial", "stochastic"
  int index = 0;
};

std::string key_of(double speed, const std::string& kind, int index) {
  return fmt::format("{:.6f}|{}|{}", speed, kind, index);
}

std::vector<double> parse_speeds(const std::string& text, double fallback) {
  if (text.empty()) return {fallback};
  std::vector<double> speeds;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !(value > 0.0 && value < 600.0))
      throw core::ConfigError("--speeds", 0, "speeds", "'" + item + "' is not a speed in (0, 600) km/h");
    speeds.push_back(value);
  }
  return speeds;
}

/// Every parsable line of samples.jsonl (a line cut by an interruption is skipped and its run redone).
std::vector<nlohmann::json> read_samples(const std::filesystem::path& path) {
  std::vector<nlohmann::json> lines;
  std::ifstream file(path);
  std::string line;
  while (std::getline(file, line)) {
    nlohmann::json entry = nlohmann::json::parse(line, nullptr, false);
    if (!entry.is_discarded() && entry.contains("kind")) lines.push_back(std::move(entry));
  }
  return lines;
}

/// campaign.json: per speed the reference runs and, over the successful stochastic samples, the
/// summary of every statistic of every pantograph and cut-off.
nlohmann::json summarise(const std::vector<nlohmann::json>& samples, const McOptions& options,
                         const std::vector<double>& speeds, const std::string& input,
                         const io::DampingSpec& damping_spec) {
  nlohmann::json by_speed = nlohmann::json::object();
  for (double speed : speeds) {
    nlohmann::json entry{{"constant", nullptr}, {"mean_spatial", nullptr}};
    std::map<std::string, std::vector<double>> values;  // "p/cutoff/stat" → samples
    int ok = 0, failed = 0;
    nlohmann::json failures = nlohmann::json::array();
    for (const nlohmann::json& s : samples) {
      if (s["speed_kmh"].get<double>() != speed) continue;
      const std::string kind = s["kind"];
      if (kind != "stochastic") {
        entry[kind] = s;
        entry[kind].erase("wall_time_s");  // keep campaign.json a function of the inputs only
        continue;
      }
      if (s["status"] != "ok") {
        ++failed;
        failures.push_back({{"index", s["index"]}, {"message", s["message"]}});
        continue;
      }
      ++ok;
      const nlohmann::json& pantographs = s["pantographs"];
      for (std::size_t p = 0; p < pantographs.size(); ++p)
        for (const auto& [cutoff, stats] : pantographs[p]["stats"].items()) {
          if (cutoff == "en50367") continue;
          for (const auto& [name, value] : stats.items())
            if (value.is_number())
              values[fmt::format("{}/{}/{}", p, cutoff, name)].push_back(value.get<double>());
        }
    }
    nlohmann::json summaries = nlohmann::json::object();
    for (const auto& [path, list] : values) {
      const campaign::Summary m = campaign::summarize(list);
      summaries[nlohmann::json::json_pointer("/" + path)] = {{"count", m.count},
                                                             {"mean", m.mean},
                                                             {"variance", m.variance},
                                                             {"std", m.std},
                                                             {"min", m.min},
                                                             {"q1", m.q1},
                                                             {"median", m.median},
                                                             {"q3", m.q3},
                                                             {"max", m.max},
                                                             {"spread_low", m.spread_low},
                                                             {"spread_high", m.spread_high},
                                                             {"standard_error", m.standard_error}};
    }
    entry["stochastic"] = {
        {"samples_ok", ok}, {"samples_failed", failed}, {"failures", failures}, {"pantographs", summaries}};
    by_speed[fmt::format("{:g}", speed)] = entry;
  }
  return {{"ancat_version", version_string},
          {"command", "mc"},
          {"input", input},
          {"damping_measurements", damping_spec.measurements.source},
          {"samples", options.samples},
          {"seed", options.seed},
          {"distribution", damping_spec.distribution == damping::CoefficientDistribution::lognormal
                               ? "lognormal"
                               : "truncated_normal"},
          {"spline_weights", damping_spec.spline_weights == damping::SplineWeights::inverse_variance
                                 ? "inverse_variance"
                                 : "stated"},
          {"speeds_kmh", speeds},
          {"speeds", by_speed}};
}

/// Appends one line with a single write(2) on an O_APPEND descriptor: lines from several threads
/// (under a mutex) or MPI ranks never interleave on a local file system.
bool append_line(const std::filesystem::path& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0) return false;
  const std::string text = line + "\n";
  const ssize_t written = ::write(fd, text.data(), text.size());
  const bool ok = written == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}

int run_mc_command(const McOptions& options) {
  // Under mpirun the runs are spread over the ranks (rank r takes runs r, r + K, ...).
  std::unique_ptr<campaign::mpi::Session> session;
  if (campaign::mpi::launched_by_mpirun() && campaign::mpi::available())
    session = std::make_unique<campaign::mpi::Session>();
  const int rank = session ? session->rank() : 0, ranks = session ? session->size() : 1;
  const io::ConfigDocument document = io::ConfigDocument::load(options.common.file, options.common.overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const io::RunCase base = io::read_run_case(document, input.spec);
  const io::DampingSpec& damping_spec = base.damping;
  if (damping_spec.measurements.points.empty())
    throw core::ConfigError(document.source_name(), 0, "damping.measurements",
                            "ancat mc needs damping measurements (the stochastic model samples them)");
  if (options.samples < 0) throw core::ConfigError("--samples", 0, "samples", "must be >= 0");
  if (options.threads < 1) throw core::ConfigError("--threads", 0, "threads", "must be >= 1");
  const std::vector<double> speeds = parse_speeds(options.speeds, base.run.speed_kmh);
  const std::filesystem::path out = results_folder(options.common, "mc");
  std::filesystem::create_directories(out);
  const std::filesystem::path samples_path = out / "samples.jsonl";
  const nlohmann::json identity =
      io::campaign_identity(document, options.common.file, base, input.spec, options.seed);
  std::set<std::string> done;
  const bool resuming = std::filesystem::exists(samples_path);
  if (session) session->barrier();  // every rank has looked before rank 0 creates the file
  if (resuming) {
    if (!options.resume)
      throw core::ConfigError(
          "--out", 0, "out",
          samples_path.string() + " exists: pass --resume to continue it, or another --out");
    // The first line records the campaign; a different one goes to a different folder.
    std::string first;
    {
      std::ifstream file(samples_path);
      std::getline(file, first);
    }
    const nlohmann::json header = nlohmann::json::parse(first, nullptr, false);
    if (header.is_discarded() || !header.is_object() || !header.contains("campaign"))
      throw core::ConfigError("--resume", 0, "resume",
                              samples_path.string() +
                                  " has no campaign record on its first line (begun by an older ancat), so its "
                                  "settings cannot be checked: start the campaign in another --out");
    if (const auto difference = io::campaign_difference(header["campaign"], identity))
      throw core::ConfigError("--resume", 0, "resume",
                              "refused: " + *difference + " (" + samples_path.string() +
                                  "); a different campaign goes to a different --out");
    // Keep the complete lines; a line cut by the interruption is dropped (its run is redone).
    const std::vector<nlohmann::json> kept = read_samples(samples_path);
    std::string text = header.dump() + "\n";
    for (const nlohmann::json& s : kept) {
      done.insert(key_of(s["speed_kmh"].get<double>(), s["kind"], s["index"].get<int>()));
      text += s.dump() + "\n";
    }
    if (session) session->barrier();  // every rank has read the file before rank 0 rewrites it
    if (rank == 0) core::write_file_atomically(samples_path, text);
  } else if (rank == 0) {
    core::write_file_atomically(samples_path, nlohmann::json{{"campaign", identity}}.dump() + "\n");
  }
  if (session) session->barrier();
  std::vector<Task> tasks;
  for (double speed : speeds) {
    tasks.push_back({speed, "constant", 0});
    tasks.push_back({speed, "mean_spatial", 0});
    for (int i = 0; i < options.samples; ++i) tasks.push_back({speed, "stochastic", i});
  }
  std::erase_if(tasks, [&](const Task& t) { return done.count(key_of(t.speed_kmh, t.kind, t.index)) > 0; });
  const std::size_t total = tasks.size();
  std::vector<Task> mine;
  for (std::size_t i = 0; i < tasks.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(ranks)) == rank) mine.push_back(tasks[i]);
  tasks = std::move(mine);
  if (rank == 0)
    fmt::print("ancat {} mc: {}, {} speed(s), {} samples each, seed {}, {} thread(s); {} run(s) to do{}\n",
               version_string, input.spec.name, speeds.size(), options.samples, options.seed, options.threads,
               total, done.empty() ? "" : fmt::format(" ({} already in samples.jsonl)", done.size()));
  if (rank == 0 && ranks > 1) fmt::print("  spread over {} MPI ranks\n", ranks);
  std::fflush(stdout);

  simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
  if (!shaped.shape.converged) throw core::NumericalError(shaped.shape.message);
  io::DampingSpec mean_spec = damping_spec;
  mean_spec.model = "spatial";
  const auto mean_model = io::spatial_damping_model(mean_spec, input.spec);

  std::mutex lock;
  std::size_t finished = 0;
  std::string write_failure;
  const auto start = std::chrono::steady_clock::now();
  campaign::run_tasks(tasks.size(), options.threads, [&](std::size_t i) {
    const Task& task = tasks[i];
    nlohmann::json line{
        {"speed_kmh", task.speed_kmh}, {"kind", task.kind}, {"index", task.index}, {"seed", options.seed}};
    const auto began = std::chrono::steady_clock::now();
    try {
      simulation::ShapedCatenary local = shaped;  // a run changes the system's loads while lifting
      simulation::RunSpec run = base.run;
      run.speed_kmh = task.speed_kmh;
      if (task.kind == "mean_spatial") {
        run.damping_model = mean_model;
      } else if (task.kind == "stochastic") {
        io::DampingSpec sample_spec = damping_spec;  // the same sample as [damping] model = "stochastic"
        sample_spec.model = "stochastic";
        sample_spec.seed = options.seed;
        sample_spec.sample = static_cast<std::uint64_t>(task.index);
        run.damping_model = io::spatial_damping_model(sample_spec, input.spec);
      } else {
        run.damping_model = nullptr;  // constant Rayleigh α, β of [damping]
      }
      const simulation::RunResult result = simulation::run_interaction(local, run);
      if (!result.completed) throw core::NumericalError(result.message);
      nlohmann::json pantographs = nlohmann::json::array();
      for (std::size_t p = 0; p < run.pantographs.size(); ++p) {
        std::vector<double> window;
        pantographs.push_back(
            {{"stats", filtered_statistics(result, run, p, base.analysis.start_m, base.analysis.end_m, window,
                                           base.analysis.cutoffs_hz, base.analysis.filter_order)},
             {"analysis_window_m", window}});
      }
      line["status"] = "ok";
      line["pantographs"] = pantographs;
    } catch (const std::exception& error) {
      line["status"] = "failed";
      line["message"] = error.what();
    }
    line["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    const std::lock_guard<std::mutex> guard(lock);
    if (!append_line(samples_path, line.dump())) write_failure = "cannot append to " + samples_path.string();
    ++finished;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double left =
        elapsed / static_cast<double>(finished) * static_cast<double>(tasks.size() - finished);
    fmt::print("{}[{}/{}] {:g} km/h {} #{}: {} ({:.1f} s), about {:.0f} s left\n",
               ranks > 1 ? fmt::format("rank {} ", rank) : "", finished, tasks.size(), task.speed_kmh,
               task.kind, task.index, line["status"].get<std::string>(), line["wall_time_s"].get<double>(),
               left);
    std::fflush(stdout);
  });

  if (!write_failure.empty()) throw core::IoError(write_failure);
  if (session) session->barrier();  // all runs of all ranks are in samples.jsonl
  if (rank != 0) return 0;
  nlohmann::json summary =
      summarise(read_samples(samples_path), options, speeds, document.source_name(), damping_spec);
  summary["identity"] = identity;
  io::write_json(out / "campaign.json", summary);
  fmt::print(
      "standard deviation of the 0-20 Hz contact force over the stochastic samples (mean ± MC error):\n");
  for (double speed : speeds) {
    const nlohmann::json& s = summary["speeds"][fmt::format("{:g}", speed)];
    const nlohmann::json& pantographs = s["stochastic"]["pantographs"];
    for (const auto& [p, cutoffs] : pantographs.items()) {
      if (!cutoffs.contains("20Hz")) continue;
      const nlohmann::json& std_n = cutoffs["20Hz"]["std_N"];
      fmt::print("  {:6g} km/h  pantograph {}  {:8.3f} ± {:.3f} N  (min {:.3f}, max {:.3f}, {} samples)\n",
                 speed, p, std_n["mean"].get<double>(), std_n["standard_error"].get<double>(),
                 std_n["min"].get<double>(), std_n["max"].get<double>(), std_n["count"].get<int>());
    }
  }
  fmt::print("results in {}/ (samples.jsonl, campaign.json)\n", out.string());
  return 0;
}

}  // namespace

Command add_mc_command(CLI::App& app) {
  auto options = std::make_shared<McOptions>();
  CLI::App* command = app.add_subcommand(
      "mc",
      "Monte Carlo over the stochastic damping: per speed the constant and mean-spatial reference runs "
      "and N samples; samples.jsonl line by line (resumable), campaign.json with the statistics");
  add_common_options(*command, options->common, true);
  command->add_option("--samples", options->samples, "stochastic samples per speed")->capture_default_str();
  command->add_option("--seed", options->seed, "campaign seed; sample i is a pure function of (seed, i)")
      ->capture_default_str();
  command->add_option("--threads", options->threads, "worker threads (results do not depend on it)")
      ->capture_default_str();
  command->add_option("--speeds", options->speeds, "comma-separated speeds (km/h); default run.speed_kmh");
  command->add_flag("--resume", options->resume, "continue DIR/samples.jsonl, skipping finished runs");
  return {command, [options] { return run_mc_command(*options); }};
}

}  // namespace ancat::app
