#pragma once
/// \file
/// What a run will need of the machine's memory, estimated from the design alone before anything
/// is meshed or assembled (issue #15 item 4), so that a model too large for the machine stops
/// with a message instead of being killed by the kernel part-way: the catenary's DOF (an upper
/// bound, mesh::estimate_mesh_size), its sparse matrices and the envelope of the iteration
/// matrix's factor, and the recorded time series with their post-processing.

#include <string>
#include <vector>

#include "ancat/model/catenary_spec.hpp"
#include "ancat/simulation/interaction_run.hpp"

namespace ancat::simulation {

/// The estimate, in bytes.
struct MemoryEstimate {
  double dofs = 0.0;            ///< catenary DOF (upper bound)
  double steps = 0.0;           ///< time steps of the longest run
  double matrix_bytes = 0.0;    ///< sparse matrices and the factor's envelope (B)
  double series_bytes = 0.0;    ///< time series of every run held at once, and their processing (B)
  /// matrix_bytes + series_bytes (B).
  double total_bytes() const { return matrix_bytes + series_bytes; }
};

/// The estimate for `runs` on `catenary` held in memory at once (one run alone; a batch; or, for a
/// campaign, one batch per thread: pass `concurrent` batches). The spec must have passed
/// model::validate().
MemoryEstimate estimate_memory(const model::CatenarySpec& catenary, const std::vector<RunSpec>& runs,
                               int concurrent = 1);

/// The machine's physical memory (B), 0 when unknown.
double physical_memory_bytes();

/// The default limit: 80 % of the physical memory (B), or no limit (infinity) when unknown.
double default_memory_limit_bytes();

/// "1.2 GB", "350 MB".
std::string bytes_text(double bytes);

/// Throws core::ConfigError naming `option` when the estimate is over `limit_bytes`, saying what
/// takes the memory and what to change.
void check_memory(const MemoryEstimate& estimate, double limit_bytes, const std::string& option);

}  // namespace ancat::simulation
