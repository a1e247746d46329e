#pragma once
/// \file
/// A Monte Carlo campaign over the stochastic damping (seed paper §V; issue #6): per speed the
/// constant-damping and the mean-spatial-damping reference runs, then N stochastic samples, each a
/// pure function of (configuration, seed, index). The runs of one damping model at every speed run
/// as one batch sharing the iteration matrix (simulation/batched_runs.hpp); batches are spread over
/// threads and, under mpirun, over MPI ranks (rank r takes batches r, r + K, … of the fixed list:
/// the results do not depend on it, since a batched run is bitwise the run alone); every finished run is in
/// samples.jsonl at once (sample_store.hpp); a resumed campaign skips what is there and refuses a
/// different identity; campaign.json summarises (campaign_summary.hpp) once every run is in, and
/// until then campaign.partial.json summarises the runs stored so far (rewritten after each run).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ancat/io/run_config.hpp"
#include "ancat/model/catenary_spec.hpp"
#include "ancat/statics/shape_finding.hpp"

namespace ancat::campaign {

/// What a campaign computes.
struct CampaignSpec {
  model::CatenarySpec catenary;    ///< the line
  statics::ShapeOptions shape;     ///< its shape finding
  io::RunCase run;                 ///< the runs' settings (speed and damping model set per run)
  std::vector<double> speeds_kmh;  ///< speeds, in order
  int samples = 10;                ///< stochastic samples per speed
  std::uint64_t seed = 1;          ///< campaign seed
  std::string input;               ///< the input's name (campaign.json)
  nlohmann::json identity;         ///< campaign_identity(): the campaign record of samples.jsonl
};

/// Where and how it runs.
struct CampaignOptions {
  std::filesystem::path out;  ///< results folder (samples.jsonl, campaign.partial.json, campaign.json)
  int threads = 1;            ///< worker threads per process (results do not depend on it)
  bool resume = false;        ///< continue an existing samples.jsonl
};

/// The campaign has been planned: how much there is to do.
struct CampaignStarted {
  std::size_t to_do = 0;         ///< runs left, over all ranks
  std::size_t already_done = 0;  ///< runs found in samples.jsonl
  int rank = 0;                  ///< this process's MPI rank
  int ranks = 1;                 ///< MPI ranks
};

/// One run of this process has finished and is on disk.
struct RunFinished {
  int rank = 0;                  ///< this process's MPI rank
  int ranks = 1;                 ///< MPI ranks
  std::size_t finished = 0;      ///< runs of this process finished so far
  std::size_t mine = 0;          ///< runs this process does
  double speed_kmh = 0.0;        ///< its speed
  std::string kind;              ///< "constant", "mean_spatial" or "stochastic"
  int index = 0;                 ///< sample index (0 for the references)
  std::string status;            ///< "ok" or "failed"
  double wall_time_s = 0.0;      ///< its wall time (s)
  double seconds_left = 0.0;     ///< estimate for this process's remaining runs (s)
};

/// Where progress goes (either may be empty). Called from worker threads one at a time.
struct CampaignSink {
  std::function<void(const CampaignStarted&)> started;  ///< once, before the first run
  std::function<void(const RunFinished&)> finished;     ///< after each run of this process
};

/// Runs or resumes the campaign into options.out. Returns campaign.json's content on rank 0 (also
/// written there) and null on the other ranks. Throws core::ConfigError for bad settings or a
/// refused resume (exit 2), core::IoError when samples.jsonl cannot be written.
nlohmann::json run_campaign(const CampaignSpec& spec, const CampaignOptions& options,
                            const CampaignSink& sink = {});

}  // namespace ancat::campaign
