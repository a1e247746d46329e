#include "ancat/campaign/campaign.hpp"

#include <chrono>
#include <memory>
#include <mutex>
#include <set>

#include <fmt/format.h>

#include "ancat/campaign/campaign_summary.hpp"
#include "ancat/campaign/mpi/mpi_session.hpp"
#include "ancat/campaign/sample_store.hpp"
#include "ancat/campaign/task_pool.hpp"
#include "ancat/core/error.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/io/run_statistics.hpp"
#include "ancat/simulation/interaction_run.hpp"

namespace ancat::campaign {

namespace {

/// One run of the campaign.
struct Task {
  double speed_kmh = 0.0;
  std::string kind;  // "constant", "mean_spatial", "stochastic"
  int index = 0;
};

std::string key_of(double speed, const std::string& kind, int index) {
  return fmt::format("{:.6f}|{}|{}", speed, kind, index);
}

/// The fixed task list: per speed the two references, then the samples.
std::vector<Task> all_tasks(const CampaignSpec& spec) {
  std::vector<Task> tasks;
  for (double speed : spec.speeds_kmh) {
    tasks.push_back({speed, "constant", 0});
    tasks.push_back({speed, "mean_spatial", 0});
    for (int i = 0; i < spec.samples; ++i) tasks.push_back({speed, "stochastic", i});
  }
  return tasks;
}

/// The damping models of the references, shared by every run that uses them.
struct ReferenceModels {
  std::shared_ptr<const damping::DampingModel> constant, mean_spatial;
};

ReferenceModels reference_models(const CampaignSpec& spec) {
  damping::DampingSpec constant = spec.run.damping, mean = spec.run.damping;
  constant.kind = damping::DampingKind::constant;  // Rayleigh α, β of [damping]
  mean.kind = damping::DampingKind::spatial;
  return {damping::make_model(constant, spec.catenary), damping::make_model(mean, spec.catenary)};
}

/// One run as its samples.jsonl line (a failure is recorded with its reason, never thrown).
nlohmann::json run_task(const CampaignSpec& spec, const Task& task, const simulation::ShapedCatenary& shaped,
                        const ReferenceModels& references) {
  nlohmann::json line{
      {"speed_kmh", task.speed_kmh}, {"kind", task.kind}, {"index", task.index}, {"seed", spec.seed}};
  const auto began = std::chrono::steady_clock::now();
  try {
    simulation::RunSpec run = spec.run.run;
    run.speed_kmh = task.speed_kmh;
    if (task.kind == "mean_spatial") {
      run.damping = references.mean_spatial;
    } else if (task.kind == "stochastic") {
      damping::DampingSpec sample = spec.run.damping;  // the same sample as [damping] model = "stochastic"
      sample.kind = damping::DampingKind::stochastic;
      sample.seed = spec.seed;
      sample.sample = static_cast<std::uint64_t>(task.index);
      run.damping = damping::make_model(sample, spec.catenary);
    } else {
      run.damping = references.constant;
    }
    const simulation::RunResult result = simulation::run_interaction(shaped, run);
    if (!result.completed) throw core::NumericalError(result.message);
    const io::AnalysisSpec& analysis = spec.run.analysis;
    nlohmann::json pantographs = nlohmann::json::array();
    for (std::size_t p = 0; p < run.pantographs.size(); ++p) {
      std::vector<double> window;
      pantographs.push_back({{"stats", io::filtered_statistics(result, run, p, analysis.start_m, analysis.end_m,
                                                               window, analysis.cutoffs_hz, analysis.filter_order)},
                             {"analysis_window_m", window}});
    }
    line["status"] = "ok";
    line["pantographs"] = pantographs;
  } catch (const std::exception& error) {
    line["status"] = "failed";
    line["message"] = error.what();
  }
  line["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return line;
}

}  // namespace

nlohmann::json run_campaign(const CampaignSpec& spec, const CampaignOptions& options, const CampaignSink& sink) {
  if (spec.run.damping.measurements.points.empty())
    throw core::ConfigError(spec.input, 0, "damping.measurements",
                            "ancat mc needs damping measurements (the stochastic model samples them)");
  if (spec.samples < 0) throw core::ConfigError("--samples", 0, "samples", "must be >= 0");
  if (options.threads < 1) throw core::ConfigError("--threads", 0, "threads", "must be >= 1");
  // Under mpirun the runs are spread over the ranks (rank r takes runs r, r + K, ...).
  std::unique_ptr<mpi::Session> session;
  if (mpi::launched_by_mpirun() && mpi::available()) session = std::make_unique<mpi::Session>();
  const int rank = session ? session->rank() : 0, ranks = session ? session->size() : 1;
  const auto barrier = [&session] {
    if (session) session->barrier();
  };

  std::filesystem::create_directories(options.out);
  const std::filesystem::path samples_path = options.out / "samples.jsonl";
  std::set<std::string> done;
  const bool existing = std::filesystem::exists(samples_path);
  barrier();  // every rank has looked before rank 0 creates the file
  if (existing) {
    if (!options.resume)
      throw core::ConfigError(
          "--out", 0, "out", samples_path.string() + " exists: pass --resume to continue it, or another --out");
    const nlohmann::json recorded = check_campaign_record(samples_path, spec.identity);
    // Keep the complete lines; a line cut by the interruption is dropped (its run is redone).
    const std::vector<nlohmann::json> kept = read_runs(samples_path);
    for (const nlohmann::json& s : kept)
      done.insert(key_of(s["speed_kmh"].get<double>(), s["kind"], s["index"].get<int>()));
    barrier();  // every rank has read the file before rank 0 rewrites it
    if (rank == 0) write_store(samples_path, recorded, kept);
  } else if (rank == 0) {
    write_store(samples_path, spec.identity, {});
  }
  barrier();

  std::vector<Task> tasks = all_tasks(spec);
  std::erase_if(tasks, [&](const Task& t) { return done.count(key_of(t.speed_kmh, t.kind, t.index)) > 0; });
  const std::size_t total = tasks.size();
  std::vector<Task> mine;
  for (std::size_t i = 0; i < tasks.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(ranks)) == rank) mine.push_back(tasks[i]);
  if (sink.started) sink.started({total, done.size(), rank, ranks});

  simulation::ShapedCatenary shaped = simulation::shape_catenary(spec.catenary, spec.shape);
  if (!shaped.shape.converged) throw core::NumericalError(shaped.shape.message);
  const ReferenceModels references = reference_models(spec);

  std::mutex lock;
  std::size_t finished = 0;
  std::string write_failure;
  const auto start = std::chrono::steady_clock::now();
  run_tasks(mine.size(), options.threads, [&](std::size_t i) {
    const Task& task = mine[i];
    const nlohmann::json line = run_task(spec, task, shaped, references);
    const std::lock_guard<std::mutex> guard(lock);
    if (!append_line(samples_path, line.dump())) write_failure = "cannot append to " + samples_path.string();
    ++finished;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double left = elapsed / static_cast<double>(finished) * static_cast<double>(mine.size() - finished);
    if (sink.finished)
      sink.finished({rank, ranks, finished, mine.size(), task.speed_kmh, task.kind, task.index,
                     line["status"].get<std::string>(), line["wall_time_s"].get<double>(), left});
  });

  if (!write_failure.empty()) throw core::IoError(write_failure);
  barrier();  // all runs of all ranks are in samples.jsonl
  if (rank != 0) return nullptr;
  const nlohmann::json summary = summarise_campaign(
      read_runs(samples_path), {spec.input, spec.samples, spec.seed, spec.speeds_kmh}, spec.run.damping,
      spec.identity);
  io::write_json(options.out / "campaign.json", summary);
  return summary;
}

}  // namespace ancat::campaign
