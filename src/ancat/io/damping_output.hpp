#pragma once
/// \file
/// Output of `ancat damping` (issue #6 item 4), written atomically into a results folder:
///   damping_profile.csv   α(η), β(η) of each wire at 201 points of the span
///   damping_elements.csv  α, β at both nodes of every beam element as a run assembles them
///   damping_points.csv    the measurement points behind the profiles: moments, passages, spline
///                         weights (measured models only)
///   damping_ratio.csv     ζ(f), 0.5–200 Hz, of each point's mean α, β (or of the constant values)

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "ancat/damping/damping_spec.hpp"
#include "ancat/model/catenary_spec.hpp"

namespace ancat::io {

/// The tables of the damping `spec` on `catenary_spec`, whose model applies `profile`: file name and
/// text, in the order above.
std::vector<std::pair<std::string, std::string>> damping_tables(const damping::DampingSpec& spec,
                                                                const model::CatenarySpec& catenary_spec,
                                                                const damping::DampingProfile& profile);

/// Writes the tables of the damping `spec` on `catenary_spec`, whose model applies `profile`.
void write_damping_tables(const std::filesystem::path& out, const damping::DampingSpec& spec,
                          const model::CatenarySpec& catenary_spec, const damping::DampingProfile& profile);

}  // namespace ancat::io
