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
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "ancat/assembly/system.hpp"
#include "ancat/mesh/catenary_mesh.hpp"
#include "ancat/simulation/interaction_run.hpp"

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

/// The snapshots of a run every `every_s` seconds of simulated time (the first at t = 0; none
/// when every_s ≤ 0), taken by observe() as a simulation::RunObserver.
class VtkRecorder {
 public:
  /// Into `folder`/vtk/ for a run on `shaped`, displacements exaggerated by `scale`.
  VtkRecorder(std::filesystem::path folder, const simulation::ShapedCatenary& shaped, double every_s, double scale)
      : folder_(std::move(folder)), shaped_(shaped), every_s_(every_s), scale_(scale) {}
  /// Writes a snapshot when one is due.
  void observe(const dynamics::State& state, const simulation::RunResult& so_far);
  /// Snapshots written.
  std::size_t count() const { return series_ ? series_->count() : 0; }

 private:
  std::filesystem::path folder_;
  const simulation::ShapedCatenary& shaped_;
  double every_s_;
  double scale_;
  std::unique_ptr<VtkSeries> series_;  // opened at the first snapshot
  double next_snapshot_ = 0.0;
  std::vector<double> head_static_;  // head heights at t = 0
};

}  // namespace ancat::io
