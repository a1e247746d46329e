#pragma once
/// \file
/// Time series of a dynamic run: `series.h5` (HDF5, readable with h5py) and optionally
/// `series.csv`. Layout of series.h5:
///   /time_s                          every accepted step (s)
///   /pantograph_<k>/x_m, contact_force_N, head_z_m     per step
///   /pantograph_<k>/displacement_m   [mass][step] from the unloaded reference, head first (m)
///   /pantograph_<k>/uniform_time_s, uniform_contact_force_N   linear resampling on the nominal step
///   /pantograph_<k>/uniform_contact_force_<c>Hz_N   the same low-passed at each analysis cut-off
///   /support_uplift_m                [support][step] registration uplift from the shape state (m)
///   /uplift_points_x_m, /point_uplift_m   chosen contact-wire points and [point][step] uplift (m)
///   /slack_droppers                  per step
///   /events/pantograph, t_s, x_m, separation (1 lost, 0 regained), penetration_m

#include <filesystem>
#include <string>
#include <vector>

#include "ancat/simulation/interaction_run.hpp"

namespace ancat::io {

/// One named array of a run's series, as series.h5 holds it: in `group` ("" for the root,
/// "pantograph_<k>" or "events"), a vector or a matrix of `rows` × `columns` (row-major).
struct SeriesArray {
  std::string group;           ///< "" | "pantograph_<k>" | "events"
  std::string name;            ///< dataset name
  std::vector<double> values;  ///< the numbers
  bool matrix = false;         ///< a matrix (2-D dataset), else a vector
  std::size_t rows = 0;        ///< matrix: rows
  std::size_t columns = 0;     ///< matrix: columns
};

/// Every array of series.h5 in file order (see the layout above).
std::vector<SeriesArray> run_series(const simulation::RunResult& result, double uniform_step_s,
                                    const std::vector<double>& cutoffs_hz = {}, int filter_order = 4);

/// Writes series.h5 (atomically: a temporary file renamed into place). Throws core::IoError.
/// With `cutoffs_hz`, each pantograph group also holds uniform_contact_force_<c>Hz_N, the uniform
/// force low-passed at c Hz (zero-phase Butterworth of `filter_order`, as in the statistics) for
/// every cut-off below 0.45 of the uniform rate.
void write_series_hdf5(const std::filesystem::path& path, const simulation::RunResult& result,
                       double uniform_step_s, const std::vector<double>& cutoffs_hz = {}, int filter_order = 4);

/// Writes series.csv: t_s, then x_m_<k>, contact_force_N_<k> per pantograph, slack_droppers.
void write_series_csv(const std::filesystem::path& path, const simulation::RunResult& result);

}  // namespace ancat::io
