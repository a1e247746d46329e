#pragma once
/// \file
/// ParaView output of a run: a VTK XML time series (VTK file formats, Kitware, "XML File Formats":
/// UnstructuredGrid .vtu pieces and a .pvd collection). Each snapshot writes
///   DIR/vtk/catenary_<n>.vtu  — every wire element and dropper as a line cell (cell data `wire`:
///     0 contact, 1 messenger, 2 stitch, 3 dropper), points at the static position plus `scale` ×
///     the displacement from it (uplift exaggerated), point data `uplift_m` (true, unscaled) and
///     `displacement_m` (vector, unscaled);
///   DIR/vtk/pantographs_<n>.vtu — one vertex per pantograph at its contact point and head height
///     (the head's displacement scaled alike), point data `contact_force_N`;
/// and DIR/vtk/run.pvd lists them by time (part 0 catenary, part 1 pantographs). Files are written
/// as the run goes (each atomically), and the .pvd is rewritten after every snapshot, so an
/// interrupted run leaves a readable series.

#include <filesystem>
#include <vector>

#include <Eigen/Dense>

#include "ancat/assembly/system.hpp"
#include "ancat/mesh/catenary_mesh.hpp"

namespace ancat::io {

/// A pantograph at a snapshot.
struct PantographSnapshot {
  double x_m = 0.0;              ///< contact position (m)
  double head_z_m = 0.0;         ///< head height (m)
  double head_static_z_m = 0.0;  ///< head height at t = 0 (m)
  double contact_force_N = 0.0;  ///< contact force (N)
};

/// Writes the snapshots of one run.
class VtkSeries {
 public:
  /// Into `folder`/vtk/; positions about `q_static`; `scale` exaggerates displacements.
  VtkSeries(std::filesystem::path folder, const assembly::System& system, const mesh::CatenaryMesh& catenary,
            Eigen::VectorXd q_static, double scale);
  /// Writes the catenary at state `q` (the catenary's DOFs first) and the pantographs at time t.
  void write(double t, const Eigen::VectorXd& q, const std::vector<PantographSnapshot>& pantographs);
  /// Number of snapshots written.
  std::size_t count() const { return times_.size(); }

 private:
  void write_collection() const;
  std::filesystem::path folder_;
  const assembly::System& system_;
  Eigen::VectorXd q_static_;
  double scale_;
  std::vector<std::array<Index, 2>> lines_;  // node pairs
  std::vector<int> wire_;                    // per line
  std::vector<Index> nodes_;                 // nodes used, in point order
  std::vector<Index> point_of_node_;         // node → point index (−1 unused)
  std::vector<double> times_;
};

}  // namespace ancat::io
