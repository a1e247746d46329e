#pragma once
/// \file
/// An identification study (issue #7): measurement points along a span, one uplift record per
/// train passage, and for every passage and point (or for all points at once, `joint`) the
/// free-vibration window, subspace identification over a range of orders, the stabilisation
/// diagram, the stable physical modes and the Rayleigh α, β fitted to their damping ratios; per
/// point the mean and standard deviation over the passages, the input of the stochastic damping
/// model (seed §III). Plain data in and out; reading and writing files is io's.

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ancat/damping/damping_profile.hpp"
#include "ancat/identification/preprocess.hpp"
#include "ancat/identification/rayleigh_fit.hpp"
#include "ancat/identification/stabilisation.hpp"
#include "ancat/identification/subspace.hpp"

namespace ancat::identification {

/// One measured channel: a measurement point.
struct IdentifyChannel {
  std::string column;                           ///< column (or dataset) name in the records
  std::string point;                            ///< measurement point name
  damping::Wire wire = damping::Wire::contact;  ///< wire of the point
  double eta = 0.0;                             ///< normalised position in the span
};

/// One train passage: a record file.
struct IdentifyPassage {
  std::filesystem::path file;                         ///< record (CSV or HDF5)
  std::string name;                                   ///< passage label in the outputs
  std::optional<std::pair<double, double>> window_s;  ///< free-vibration window (s); none: the study's
};

/// The whole study.
struct IdentifySpec {
  std::vector<IdentifyChannel> channels;  ///< points
  std::vector<IdentifyPassage> passages;  ///< records
  std::string time_column = "time_s";     ///< time column name
  PreprocessSettings preprocess;          ///< window, filter, decimation
  SubspaceSettings subspace;              ///< method and orders
  StabilityCriteria criteria;             ///< diagram and selection
  bool weight_by_scatter = false;         ///< Rayleigh fit weights 1/spread(ζ)²
  bool joint = false;                     ///< all channels of a passage in one identification (l > 1)
  std::string method_name = "era";        ///< as given
};

/// A uniformly sampled record of one passage.
struct UpliftRecord {
  double start_s = 0.0;                                 ///< first time (s)
  double sample_rate_hz = 0.0;                          ///< 1/Δt (Hz)
  std::map<std::string, std::vector<double>> channels;  ///< column → samples
};

/// One identification of a passage: one channel, or all of them (`joint`).
struct GroupIdentification {
  std::vector<const IdentifyChannel*> channels;  ///< the channels identified together
  std::string passage;                           ///< passage label
  PreparedSignal signal;                         ///< the (first channel's) signal on the common window
  SubspaceResult poles;                          ///< every pole of every order (empty if it failed before)
  std::vector<PoleStatus> status;                ///< stabilisation status of each pole
  std::vector<IdentifiedMode> modes;             ///< the stable physical modes
  RayleighFit fit;                               ///< α, β fitted to the modes
  std::string failure;                           ///< why there is no fit; empty when there is one
};

/// Identifies every group of one passage (each channel alone, or all at once when `joint`):
/// a joint record spans the common part of the channels' windows on one decimation grid. A group
/// that cannot be identified or fitted is returned with its `failure`; nothing is thrown for it.
std::vector<GroupIdentification> identify_passage(const IdentifySpec& spec, const IdentifyPassage& passage,
                                                  const UpliftRecord& record);

/// Mean and sample standard deviation over the passages of one point's fits.
struct PointSummary {
  const IdentifyChannel* channel = nullptr;  ///< the point
  std::size_t passages = 0;                  ///< passages with a fit
  damping::MeanDeviation alpha;              ///< α (1/s)
  damping::MeanDeviation beta;               ///< β (s)
};

/// Per channel of `spec` with at least one fit: the summary of its fits in `groups` (a joint
/// group's fit counts for each of its channels).
std::vector<PointSummary> summarise_points(const IdentifySpec& spec, const std::vector<GroupIdentification>& groups);

}  // namespace ancat::identification
