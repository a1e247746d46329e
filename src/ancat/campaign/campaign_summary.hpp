#pragma once
/// \file
/// campaign.json: per speed the two reference runs and, over the successful stochastic samples,
/// the Monte Carlo summary (sample_statistics.hpp) of every statistic of every pantograph and
/// cut-off; a function of the inputs only (no wall times), so that it is the same for any thread
/// or rank count and after any number of resumes.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ancat/damping/damping_spec.hpp"

namespace ancat::campaign {

/// What campaign.json says besides the runs.
struct SummaryHeader {
  std::string input;               ///< the input's name
  int samples = 0;                 ///< stochastic samples per speed
  std::uint64_t seed = 1;          ///< campaign seed
  std::vector<double> speeds_kmh;  ///< speeds, in order
};

/// campaign.json of the run lines `runs` (read_runs) of a campaign with `damping` (its
/// distribution, weights and measurements are recorded) and identity `identity`.
nlohmann::json summarise_campaign(const std::vector<nlohmann::json>& runs, const SummaryHeader& header,
                                  const damping::DampingSpec& damping, const nlohmann::json& identity);

}  // namespace ancat::campaign
