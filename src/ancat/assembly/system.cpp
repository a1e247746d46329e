#include "ancat/assembly/system.hpp"

#include <algorithm>
#include <utility>

#include "ancat/core/error.hpp"

namespace ancat::assembly {

namespace {

using linalg::SparseMatrix;

template <int N>
Eigen::Matrix<double, N, 1> gather(const VectorX& q, const Index* dofs) {
  Eigen::Matrix<double, N, 1> e;
  for (int i = 0; i < N; ++i) e(i) = q(dofs[i]);
  return e;
}

template <int N>
void scatter_vector(const Eigen::Matrix<double, N, 1>& f, const Index* dofs, double factor, VectorX& out) {
  for (int i = 0; i < N; ++i) out(dofs[i]) += factor * f(i);
}

template <int N>
void scatter_matrix(const Eigen::Matrix<double, N, N>& k, const int* map, double factor, double* values) {
  for (int c = 0; c < N; ++c)
    for (int r = 0; r < N; ++r) {
      const int position = map[c * N + r];
      if (position >= 0) values[position] += factor * k(r, c);
    }
}

/// values += D·k with the row scaling D = diag(row_factor).
template <int N>
void scatter_scaled_rows(const Eigen::Matrix<double, N, N>& k, const int* map, const double* row_factor,
                         double* values) {
  for (int c = 0; c < N; ++c)
    for (int r = 0; r < N; ++r) {
      const int position = map[c * N + r];
      if (position >= 0) values[position] += row_factor[r] * k(r, c);
    }
}

void append_node_dofs(const mesh::DofMap& dofs, Index node, int count, std::vector<Index>& out) {
  for (int component = 0; component < count; ++component) out.push_back(dofs.dof(node, component));
}

}  // namespace

System::System(mesh::Mesh mesh, mesh::DofMap dofs)
    : mesh_(std::move(mesh)), dofs_(std::move(dofs)), fixed_(static_cast<std::size_t>(dofs_.dof_count()), 0) {
  for (const mesh::DofRef& ref : mesh_.fixed) fixed_[static_cast<std::size_t>(dofs_.dof(ref))] = 1;
  build_dof_lists();
  build_pattern();
  build_mass();
  build_loads();
}

std::vector<Index> System::free_dofs() const {
  std::vector<Index> free;
  for (Index i = 0; i < dof_count(); ++i)
    if (!fixed_[static_cast<std::size_t>(i)]) free.push_back(i);
  return free;
}

void System::build_dof_lists() {
  for (const auto& beam : mesh_.beams)
    for (const Index node : beam.nodes) {
      ANCAT_ASSERT(mesh_.nodes[static_cast<std::size_t>(node)].kind == mesh::NodeKind::ancf);
      append_node_dofs(dofs_, node, 6, beam_dofs_);
    }
  for (const auto& cable : mesh_.cables)
    for (const Index node : cable.nodes) append_node_dofs(dofs_, node, 3, cable_dofs_);
  for (const auto& truss : mesh_.trusses)
    for (const Index node : truss.nodes) append_node_dofs(dofs_, node, 3, truss_dofs_);
  for (const auto& mass : mesh_.masses) append_node_dofs(dofs_, mass.nodes[0], 3, mass_dofs_);
  for (const auto& spring : mesh_.ground_springs) ground_spring_dofs_.push_back(dofs_.dof(spring.dof));
  for (const auto& spring : mesh_.coupled_springs) {
    coupled_spring_dofs_.push_back(dofs_.dof(spring.first));
    coupled_spring_dofs_.push_back(dofs_.dof(spring.second));
  }
}

void System::build_pattern() {
  const Index n = dof_count();
  std::vector<Eigen::Triplet<double, int>> entries;
  auto add_blocks = [&](const std::vector<Index>& list, int size) {
    for (std::size_t start = 0; start < list.size(); start += static_cast<std::size_t>(size))
      for (int c = 0; c < size; ++c)
        for (int r = 0; r < size; ++r) {
          const Index row = list[start + static_cast<std::size_t>(r)];
          const Index col = list[start + static_cast<std::size_t>(c)];
          if (!fixed_[static_cast<std::size_t>(row)] && !fixed_[static_cast<std::size_t>(col)])
            entries.emplace_back(static_cast<int>(row), static_cast<int>(col), 0.0);
        }
  };
  add_blocks(beam_dofs_, 12);
  add_blocks(cable_dofs_, 6);
  add_blocks(truss_dofs_, 6);
  add_blocks(mass_dofs_, 3);
  add_blocks(ground_spring_dofs_, 1);
  add_blocks(coupled_spring_dofs_, 2);
  for (Index i = 0; i < n; ++i) entries.emplace_back(static_cast<int>(i), static_cast<int>(i), 0.0);
  pattern_.resize(n, n);
  pattern_.setFromTriplets(entries.begin(), entries.end());
  pattern_.makeCompressed();
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + pattern_.nonZeros(), 0.0);

  auto position_of = [&](Index row, Index col) -> int {
    if (fixed_[static_cast<std::size_t>(row)] || fixed_[static_cast<std::size_t>(col)]) return -1;
    const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col];
    const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col + 1];
    const int* found = std::lower_bound(begin, end, static_cast<int>(row));
    ANCAT_ASSERT(found != end && *found == row);
    return static_cast<int>(found - pattern_.innerIndexPtr());
  };
  auto build_map = [&](const std::vector<Index>& list, int size, std::vector<int>& map) {
    map.clear();
    map.reserve(list.size() * static_cast<std::size_t>(size));
    for (std::size_t start = 0; start < list.size(); start += static_cast<std::size_t>(size))
      for (int c = 0; c < size; ++c)
        for (int r = 0; r < size; ++r)
          map.push_back(position_of(list[start + static_cast<std::size_t>(r)],
                                    list[start + static_cast<std::size_t>(c)]));
  };
  build_map(beam_dofs_, 12, beam_map_);
  build_map(cable_dofs_, 6, cable_map_);
  build_map(truss_dofs_, 6, truss_map_);
  build_map(mass_dofs_, 3, mass_map_);
  build_map(ground_spring_dofs_, 1, ground_spring_map_);
  build_map(coupled_spring_dofs_, 2, coupled_spring_map_);
  diagonal_position_.resize(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[i];
    const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[i + 1];
    diagonal_position_[static_cast<std::size_t>(i)] =
        static_cast<int>(std::lower_bound(begin, end, static_cast<int>(i)) - pattern_.innerIndexPtr());
  }
}

void System::build_loads() {
  constant_load_ = VectorX::Zero(dof_count());
  ramped_load_ = VectorX::Zero(dof_count());
  const Vec3 g = mesh_.gravity;
  for (std::size_t k = 0; k < mesh_.beams.size(); ++k)
    scatter_vector<12>(mesh_.beams[k].element.gravity_force(g), &beam_dofs_[12 * k], 1.0, ramped_load_);
  for (std::size_t k = 0; k < mesh_.cables.size(); ++k)
    scatter_vector<6>(mesh_.cables[k].element.gravity_force(g), &cable_dofs_[6 * k], 1.0, ramped_load_);
  for (std::size_t k = 0; k < mesh_.trusses.size(); ++k)
    scatter_vector<6>(mesh_.trusses[k].element.gravity_force(g), &truss_dofs_[6 * k], 1.0, ramped_load_);
  for (std::size_t k = 0; k < mesh_.masses.size(); ++k)
    scatter_vector<3>(mesh_.masses[k].element.gravity_force(g), &mass_dofs_[3 * k], 1.0, ramped_load_);
  for (const mesh::NodalLoad& load : mesh_.loads)
    (load.ramped ? ramped_load_ : constant_load_)(dofs_.dof(load.dof)) += load.force;
  for (Index i = 0; i < dof_count(); ++i)
    if (fixed_[static_cast<std::size_t>(i)]) constant_load_(i) = ramped_load_(i) = 0.0;
}

void System::accumulate(const VectorX& q, VectorX* force, double stiffness_factor, double mass_factor,
                        SparseMatrix* matrix) const {
  const bool want_matrix = matrix != nullptr;
  const bool want_stiffness = want_matrix && stiffness_factor != 0.0;
  double* values = nullptr;
  if (want_matrix) {
    if (matrix->nonZeros() != pattern_.nonZeros() || matrix->rows() != pattern_.rows()) *matrix = pattern_;
    values = matrix->valuePtr();
    std::fill(values, values + matrix->nonZeros(), 0.0);
  }
  if (force) force->setZero(dof_count());
  for (std::size_t k = 0; k < mesh_.beams.size(); ++k) {
    const Index* dofs = &beam_dofs_[12 * k];
    const int* map = &beam_map_[144 * k];
    const auto& beam = mesh_.beams[k].element;
    const auto e = gather<12>(q, dofs);
    if (want_stiffness) {
      elements::AncfBeam::Vector f;
      elements::AncfBeam::Matrix stiffness;
      beam.internal_force_and_tangent(e, f, stiffness);
      scatter_matrix<12>(stiffness, map, stiffness_factor, values);
      if (force) scatter_vector<12>(f, dofs, 1.0, *force);
    } else if (force) {
      scatter_vector<12>(beam.internal_force(e), dofs, 1.0, *force);
    }
  }
  auto bars = [&](const auto& placed, const std::vector<Index>& dof_list, const std::vector<int>& map_list) {
    for (std::size_t k = 0; k < placed.size(); ++k) {
      const Index* dofs = &dof_list[6 * k];
      const int* map = &map_list[36 * k];
      const auto& bar = placed[k].element;
      const auto e = gather<6>(q, dofs);
      if (force) scatter_vector<6>(bar.internal_force(e), dofs, 1.0, *force);
      if (want_stiffness) scatter_matrix<6>(bar.tangent(e), map, stiffness_factor, values);
    }
  };
  bars(mesh_.cables, cable_dofs_, cable_map_);
  bars(mesh_.trusses, truss_dofs_, truss_map_);
  if (want_matrix && mass_factor != 0.0)
    for (std::size_t k = 0; k < mass_values_.size(); ++k) values[k] += mass_factor * mass_values_[k];
  for (std::size_t k = 0; k < mesh_.ground_springs.size(); ++k) {
    const auto& spring = mesh_.ground_springs[k].spring;
    const Index dof = ground_spring_dofs_[k];
    if (force) (*force)(dof) += spring.internal_force(q(dof));
    const int position = ground_spring_map_[k];
    if (want_stiffness && position >= 0) values[position] += stiffness_factor * spring.tangent();
  }
  for (std::size_t k = 0; k < mesh_.coupled_springs.size(); ++k) {
    const auto& spring = mesh_.coupled_springs[k].spring;
    const Index i = coupled_spring_dofs_[2 * k];
    const Index j = coupled_spring_dofs_[2 * k + 1];
    if (force) {
      const Eigen::Vector2d f = spring.internal_force(q(i), q(j));
      (*force)(i) += f(0);
      (*force)(j) += f(1);
    }
    if (want_stiffness)
      scatter_matrix<2>(spring.tangent(), &coupled_spring_map_[4 * k], stiffness_factor, values);
  }
  if (force)
    for (Index i = 0; i < dof_count(); ++i)
      if (fixed_[static_cast<std::size_t>(i)]) (*force)(i) = 0.0;
  if (want_matrix) apply_fixed_diagonal(*matrix, 1.0);
}

void System::cable_tangent(const VectorX& q, SparseMatrix& matrix) const {
  matrix = pattern_;
  for (std::size_t k = 0; k < mesh_.cables.size(); ++k)
    scatter_matrix<6>(mesh_.cables[k].element.tangent(gather<6>(q, &cable_dofs_[6 * k])), &cable_map_[36 * k],
                      1.0, matrix.valuePtr());
}

void System::internal_force(const VectorX& q, VectorX& force) const {
  accumulate(q, &force, 0.0, 0.0, nullptr);
}

elements::AncfBeam::Vector System::beam_coordinates(Index k, const VectorX& q) const {
  return gather<12>(q, beam_dofs(k));
}

elements::AxialBar::Vector System::cable_coordinates(Index k, const VectorX& q) const {
  return gather<6>(q, cable_dofs(k));
}

double System::potential_energy(const VectorX& q, double load_factor, const VectorX& extra_load) const {
  double energy = 0.0;
  for (std::size_t k = 0; k < mesh_.beams.size(); ++k)
    energy += mesh_.beams[k].element.strain_energy(gather<12>(q, &beam_dofs_[12 * k]));
  auto bar_energy = [](const auto& bar, const auto& e) {
    const double force = bar.axial_force(e);
    const double stiffness = force != 0.0 ? force / bar.strain(e) : 0.0;  // EA, or r·EA when slack
    const double strain = bar.strain(e);
    return 0.5 * stiffness * strain * strain * bar.unstrained_length();
  };
  for (std::size_t k = 0; k < mesh_.cables.size(); ++k)
    energy += bar_energy(mesh_.cables[k].element, gather<6>(q, &cable_dofs_[6 * k]));
  for (std::size_t k = 0; k < mesh_.trusses.size(); ++k)
    energy += bar_energy(mesh_.trusses[k].element, gather<6>(q, &truss_dofs_[6 * k]));
  for (std::size_t k = 0; k < mesh_.ground_springs.size(); ++k) {
    const auto& spring = mesh_.ground_springs[k].spring;
    const double stretch = q(ground_spring_dofs_[k]) - spring.reference;
    energy += 0.5 * spring.stiffness * stretch * stretch;
  }
  for (std::size_t k = 0; k < mesh_.coupled_springs.size(); ++k) {
    const auto& spring = mesh_.coupled_springs[k].spring;
    const double stretch =
        q(coupled_spring_dofs_[2 * k]) - q(coupled_spring_dofs_[2 * k + 1]) - spring.offset;
    energy += 0.5 * spring.stiffness * stretch * stretch;
  }
  VectorX load = constant_load_ + load_factor * ramped_load_;
  if (extra_load.size() == load.size()) load += extra_load;
  for (Index i = 0; i < dof_count(); ++i)
    if (!fixed_[static_cast<std::size_t>(i)]) energy -= load(i) * q(i);
  return energy;
}

void System::residual(const VectorX& q, double load_factor, VectorX& residual, const VectorX& extra_load) const {
  internal_force(q, residual);
  subtract_loads(load_factor, extra_load, residual);
}

void System::subtract_loads(double load_factor, const VectorX& extra_load, VectorX& residual) const {
  residual -= constant_load_ + load_factor * ramped_load_;
  if (extra_load.size() == residual.size())
    for (Index i = 0; i < residual.size(); ++i)
      if (!fixed_[static_cast<std::size_t>(i)]) residual(i) -= extra_load(i);
}

void System::set_beam_length(Index k, double unstrained_length) {
  auto& placed = mesh_.beams[static_cast<std::size_t>(k)];
  placed.element = elements::AncfBeam(placed.element.section(), unstrained_length);
}

void System::set_cable_length(Index k, double unstrained_length) {
  auto& placed = mesh_.cables[static_cast<std::size_t>(k)];
  placed.element = elements::TensionOnlyCable(placed.element.section(), unstrained_length,
                                              placed.element.slack_stiffness_ratio());
}

void System::set_ground_spring_reference(Index k, double reference) {
  mesh_.ground_springs[static_cast<std::size_t>(k)].spring.reference = reference;
}

void System::refresh_loads() {
  build_mass();
  build_loads();
}

void System::residual_and_tangent(const VectorX& q, double load_factor, VectorX& residual, SparseMatrix& tangent,
                                  const VectorX& extra_load) const {
  accumulate(q, &residual, 1.0, 0.0, &tangent);
  subtract_loads(load_factor, extra_load, residual);
}

void System::combined_matrix(const VectorX& q, double stiffness_factor, double mass_factor,
                             SparseMatrix& matrix) const {
  accumulate(q, nullptr, stiffness_factor, mass_factor, &matrix);
}

void System::build_mass() {
  mass_values_.assign(static_cast<std::size_t>(pattern_.nonZeros()), 0.0);
  double* values = mass_values_.data();
  for (std::size_t k = 0; k < mesh_.beams.size(); ++k)
    scatter_matrix<12>(mesh_.beams[k].element.mass(), &beam_map_[144 * k], 1.0, values);
  for (std::size_t k = 0; k < mesh_.cables.size(); ++k)
    scatter_matrix<6>(mesh_.cables[k].element.mass(), &cable_map_[36 * k], 1.0, values);
  for (std::size_t k = 0; k < mesh_.trusses.size(); ++k)
    scatter_matrix<6>(mesh_.trusses[k].element.mass(), &truss_map_[36 * k], 1.0, values);
  for (std::size_t k = 0; k < mesh_.masses.size(); ++k)
    scatter_matrix<3>(mesh_.masses[k].element.mass_matrix(), &mass_map_[9 * k], 1.0, values);
}

void System::weighted_damping(const VectorX& q,
                              const std::function<NodeDamping(ElementKind, Index, int)>& weights,
                              SparseMatrix& matrix) const {
  matrix = pattern_;
  double* values = matrix.valuePtr();
  for (std::size_t k = 0; k < mesh_.beams.size(); ++k) {
    const auto& beam = mesh_.beams[k].element;
    const NodeDamping a = weights(ElementKind::beam, static_cast<Index>(k), 0);
    const NodeDamping b = weights(ElementKind::beam, static_cast<Index>(k), 1);
    double alpha[12], beta[12];
    for (int i = 0; i < 12; ++i) {  // r_A, r'_A belong to node A; r_B, r'_B to node B
      alpha[i] = i < 6 ? a.alpha : b.alpha;
      beta[i] = i < 6 ? a.beta : b.beta;
    }
    elements::AncfBeam::Vector f;
    elements::AncfBeam::Matrix stiffness;
    beam.internal_force_and_tangent(gather<12>(q, &beam_dofs_[12 * k]), f, stiffness);
    const int* map = &beam_map_[144 * k];
    scatter_scaled_rows<12>(beam.mass(), map, alpha, values);
    scatter_scaled_rows<12>(stiffness, map, beta, values);
  }
  auto bars = [&](ElementKind kind, const auto& placed, const std::vector<Index>& dof_list,
                  const std::vector<int>& map_list) {
    for (std::size_t k = 0; k < placed.size(); ++k) {
      const NodeDamping a = weights(kind, static_cast<Index>(k), 0);
      const NodeDamping b = weights(kind, static_cast<Index>(k), 1);
      const double alpha[6] = {a.alpha, a.alpha, a.alpha, b.alpha, b.alpha, b.alpha};
      const double beta[6] = {a.beta, a.beta, a.beta, b.beta, b.beta, b.beta};
      const auto& bar = placed[k].element;
      const int* map = &map_list[36 * k];
      scatter_scaled_rows<6>(bar.mass(), map, alpha, values);
      scatter_scaled_rows<6>(bar.tangent(gather<6>(q, &dof_list[6 * k])), map, beta, values);
    }
  };
  bars(ElementKind::cable, mesh_.cables, cable_dofs_, cable_map_);
  bars(ElementKind::truss, mesh_.trusses, truss_dofs_, truss_map_);
  for (std::size_t k = 0; k < mesh_.masses.size(); ++k) {
    const NodeDamping a = weights(ElementKind::lumped_mass, static_cast<Index>(k), 0);
    const double alpha[3] = {a.alpha, a.alpha, a.alpha};
    scatter_scaled_rows<3>(mesh_.masses[k].element.mass_matrix(), &mass_map_[9 * k], alpha, values);
  }
  for (std::size_t k = 0; k < mesh_.ground_springs.size(); ++k) {
    const int position = ground_spring_map_[k];
    if (position >= 0)
      values[position] += weights(ElementKind::ground_spring, static_cast<Index>(k), 0).beta *
                          mesh_.ground_springs[k].spring.tangent();
  }
  for (std::size_t k = 0; k < mesh_.coupled_springs.size(); ++k) {
    const double beta[2] = {weights(ElementKind::coupled_spring, static_cast<Index>(k), 0).beta,
                            weights(ElementKind::coupled_spring, static_cast<Index>(k), 1).beta};
    scatter_scaled_rows<2>(mesh_.coupled_springs[k].spring.tangent(), &coupled_spring_map_[4 * k], beta,
                           values);
  }
  // Fixed DOFs carry no damping (their rows and columns are not in the pattern but the diagonal is).
  for (Index col = 0; col < matrix.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(matrix, col); it; ++it)
      if (fixed_[static_cast<std::size_t>(it.row())] || fixed_[static_cast<std::size_t>(col)])
        it.valueRef() = 0.0;
}

void System::mass_matrix(SparseMatrix& matrix) const {
  matrix = pattern_;
  std::copy(mass_values_.begin(), mass_values_.end(), matrix.valuePtr());
}

void System::apply_fixed_diagonal(SparseMatrix& matrix, double value) const {
  for (Index i = 0; i < dof_count(); ++i)
    if (fixed_[static_cast<std::size_t>(i)])
      matrix.valuePtr()[diagonal_position_[static_cast<std::size_t>(i)]] = value;
}

}  // namespace ancat::assembly
