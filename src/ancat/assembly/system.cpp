#include "ancat/assembly/system.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "ancat/core/error.hpp"

namespace ancat::assembly {

using linalg::SparseMatrix;

System::System(mesh::Mesh mesh, mesh::DofMap dofs)
    : mesh_(std::move(mesh)), dofs_(std::move(dofs)), fixed_(static_cast<std::size_t>(dofs_.dof_count()), 0) {
  for (const mesh::DofRef& ref : mesh_.fixed) fixed_[static_cast<std::size_t>(dofs_.dof(ref))] = 1;
  sets_ = make_element_sets(mesh_, dofs_);
  beams_ = &set(ElementKind::beam);
  cables_ = &set(ElementKind::cable);
  build_pattern();
  build_mass();
  build_loads();
}

System System::renumbered(const std::vector<Index>& new_index) const {
  return System(*this, new_index);
}

System::System(const System& from, const std::vector<Index>& new_index)
    : mesh_(from.mesh_), dofs_(from.dofs_.renumbered(new_index)), fixed_(from.fixed_.size(), 0) {
  const Index n = dof_count();
  const auto at = [&new_index](Index i) { return static_cast<std::size_t>(new_index[static_cast<std::size_t>(i)]); };
  for (Index i = 0; i < n; ++i) fixed_[at(i)] = from.fixed_[static_cast<std::size_t>(i)];
  sets_ = make_element_sets(mesh_, dofs_);
  beams_ = &set(ElementKind::beam);
  cables_ = &set(ElementKind::cable);
  // The pattern: column j becomes column new_index[j], its rows renumbered and sorted; moved[k] is
  // the new position of the entry at position k.
  const SparseMatrix& old = from.pattern_;
  const int* old_outer = old.outerIndexPtr();
  const int* old_inner = old.innerIndexPtr();
  const auto nonzeros = static_cast<std::size_t>(old.nonZeros());
  std::vector<int> outer(static_cast<std::size_t>(n) + 1, 0), inner(nonzeros), moved(nonzeros);
  for (Index j = 0; j < n; ++j) outer[at(j) + 1] = old_outer[j + 1] - old_outer[j];
  for (std::size_t c = 0; c < static_cast<std::size_t>(n); ++c) outer[c + 1] += outer[c];
  std::vector<std::pair<int, int>> column;  // (new row, old position)
  for (Index j = 0; j < n; ++j) {
    column.clear();
    for (int k = old_outer[j]; k < old_outer[j + 1]; ++k)
      column.emplace_back(static_cast<int>(at(old_inner[k])), k);
    std::sort(column.begin(), column.end());
    int position = outer[at(j)];
    for (const auto& [row, k] : column) {
      inner[static_cast<std::size_t>(position)] = row;
      moved[static_cast<std::size_t>(k)] = position++;
    }
  }
  const std::vector<double> zeros(nonzeros, 0.0);
  pattern_ = Eigen::Map<const SparseMatrix>(n, n, static_cast<Index>(nonzeros), outer.data(), inner.data(), zeros.data());
  for (std::size_t s = 0; s < sets_.size(); ++s) {
    std::vector<int> map = from.sets_[s]->scatter_map();
    for (int& position : map)
      if (position >= 0) position = moved[static_cast<std::size_t>(position)];
    sets_[s]->set_scatter_map(std::move(map));
  }
  diagonal_position_.resize(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
    diagonal_position_[at(i)] = moved[static_cast<std::size_t>(from.diagonal_position_[static_cast<std::size_t>(i)])];
  mass_values_.resize(from.mass_values_.size());
  for (std::size_t k = 0; k < nonzeros; ++k) mass_values_[static_cast<std::size_t>(moved[k])] = from.mass_values_[k];
  constant_load_.resize(n);
  ramped_load_.resize(n);
  for (Index i = 0; i < n; ++i) {
    constant_load_(static_cast<Index>(at(i))) = from.constant_load_(i);
    ramped_load_(static_cast<Index>(at(i))) = from.ramped_load_(i);
  }
}

std::vector<Index> System::free_dofs() const {
  std::vector<Index> free;
  for (Index i = 0; i < dof_count(); ++i)
    if (!fixed_[static_cast<std::size_t>(i)]) free.push_back(i);
  return free;
}

const ElementSet& System::set(ElementKind kind) const {
  for (const auto& set : sets_)
    if (set->kind() == kind) return *set;
  throw std::logic_error("System: no element set of this kind");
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
  for (const auto& set : sets_) add_blocks(set->dofs(), set->local_size());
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
  auto build_map = [&](const std::vector<Index>& list, int size) {
    std::vector<int> map;
    map.reserve(list.size() * static_cast<std::size_t>(size));
    for (std::size_t start = 0; start < list.size(); start += static_cast<std::size_t>(size))
      for (int c = 0; c < size; ++c)
        for (int r = 0; r < size; ++r)
          map.push_back(position_of(list[start + static_cast<std::size_t>(r)],
                                    list[start + static_cast<std::size_t>(c)]));
    return map;
  };
  for (const auto& set : sets_) set->set_scatter_map(build_map(set->dofs(), set->local_size()));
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
  for (const auto& set : sets_) set->add_gravity(mesh_, mesh_.gravity, ramped_load_);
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
  // c_M·M joins after the sets with mass and before the massless ones (the springs): every entry
  // is summed in the same order whatever the list of sets.
  bool mass_added = !want_matrix || mass_factor == 0.0;
  const auto add_mass = [&] {
    for (std::size_t k = 0; k < mass_values_.size(); ++k) values[k] += mass_factor * mass_values_[k];
    mass_added = true;
  };
  for (const auto& set : sets_) {
    if (!mass_added && !set->has_mass()) add_mass();
    set->add_force_and_stiffness(mesh_, q, force, want_stiffness ? stiffness_factor : 0.0, values);
  }
  if (!mass_added) add_mass();
  if (force)
    for (Index i = 0; i < dof_count(); ++i)
      if (fixed_[static_cast<std::size_t>(i)]) (*force)(i) = 0.0;
  if (want_matrix) apply_fixed_diagonal(*matrix, 1.0);
}

void System::cable_tangent(const VectorX& q, SparseMatrix& matrix) const {
  matrix = pattern_;
  cables_->add_force_and_stiffness(mesh_, q, nullptr, 1.0, matrix.valuePtr());
}

void System::internal_force(const VectorX& q, VectorX& force) const {
  accumulate(q, &force, 0.0, 0.0, nullptr);
}

elements::AncfBeam::Vector System::beam_coordinates(Index k, const VectorX& q) const {
  elements::AncfBeam::Vector e;
  const Index* dofs = beam_dofs(k);
  for (int i = 0; i < 12; ++i) e(i) = q(dofs[i]);
  return e;
}

elements::AxialBar::Vector System::cable_coordinates(Index k, const VectorX& q) const {
  elements::AxialBar::Vector e;
  const Index* dofs = cable_dofs(k);
  for (int i = 0; i < 6; ++i) e(i) = q(dofs[i]);
  return e;
}

double System::potential_energy(const VectorX& q, double load_factor, const VectorX& extra_load) const {
  double energy = 0.0;
  for (const auto& set : sets_) energy += set->strain_energy(mesh_, q);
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
  for (const auto& set : sets_) set->add_mass(mesh_, mass_values_.data());
}

void System::weighted_damping(const VectorX& q, const NodeWeights& weights, SparseMatrix& matrix) const {
  matrix = pattern_;
  for (const auto& set : sets_) set->add_weighted_damping(mesh_, q, weights, matrix.valuePtr());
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
