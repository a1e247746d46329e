// The generic element set over a family's traits (element_kinds.hpp), and the list of families.

#include "ancat/assembly/element_kinds.hpp"

namespace ancat::assembly {

namespace {

template <int N>
Eigen::Matrix<double, N, 1> gather(const VectorX& q, const Index* dofs) {
  Eigen::Matrix<double, N, 1> e;
  for (int i = 0; i < N; ++i) e(i) = q(dofs[i]);
  return e;
}

template <int N>
void scatter_vector(const Eigen::Matrix<double, N, 1>& f, const Index* dofs, VectorX& out) {
  for (int i = 0; i < N; ++i) out(dofs[i]) += f(i);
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

template <class K>
class ElementSetOf final : public ElementSet {
 public:
  static constexpr int N = K::size;
  using Vector = typename K::Vector;
  using Matrix = typename K::Matrix;

  ElementSetOf(const mesh::Mesh& mesh, const mesh::DofMap& dofs) {
    for (const auto& item : K::items(mesh)) K::append_dofs(dofs, item, dofs_);
  }
  ElementKind kind() const override { return K::kind; }
  int local_size() const override { return N; }
  bool has_mass() const override { return has_mass_; }

  void add_force_and_stiffness(const mesh::Mesh& mesh, const VectorX& q, VectorX* force, double stiffness_factor,
                               double* values) const override {
    if constexpr (has_stiffness_) {
      const auto& items = K::items(mesh);
      const bool want_stiffness = values != nullptr && stiffness_factor != 0.0;
      for (std::size_t k = 0; k < items.size(); ++k) {
        const Index* dofs = &dofs_[N * k];
        const Vector e = gather<N>(q, dofs);
        if (want_stiffness) {
          Vector f;
          Matrix stiffness;
          K::force_and_tangent(items[k], e, f, stiffness);
          scatter_matrix<N>(stiffness, &map_[N * N * k], stiffness_factor, values);
          if (force) scatter_vector<N>(f, dofs, *force);
        } else if (force) {
          scatter_vector<N>(K::force(items[k], e), dofs, *force);
        }
      }
    }
  }

  void add_mass(const mesh::Mesh& mesh, double* values) const override {
    if constexpr (has_mass_) {
      const auto& items = K::items(mesh);
      for (std::size_t k = 0; k < items.size(); ++k) scatter_matrix<N>(K::mass(items[k]), &map_[N * N * k], 1.0, values);
    }
  }

  void add_gravity(const mesh::Mesh& mesh, const Vec3& g, VectorX& load) const override {
    if constexpr (has_mass_) {
      const auto& items = K::items(mesh);
      for (std::size_t k = 0; k < items.size(); ++k) scatter_vector<N>(K::gravity(items[k], g), &dofs_[N * k], load);
    }
  }

  double strain_energy(const mesh::Mesh& mesh, const VectorX& q) const override {
    double energy = 0.0;
    if constexpr (has_stiffness_) {
      const auto& items = K::items(mesh);
      for (std::size_t k = 0; k < items.size(); ++k) energy += K::energy(items[k], gather<N>(q, &dofs_[N * k]));
    }
    return energy;
  }

  void add_weighted_damping(const mesh::Mesh& mesh, const VectorX& q, const NodeWeights& weights,
                            double* values) const override {
    const auto& items = K::items(mesh);
    for (std::size_t k = 0; k < items.size(); ++k) {
      NodeDamping node[K::nodes];
      for (int slot = 0; slot < K::nodes; ++slot)
        node[slot] = weights({K::kind, static_cast<Index>(k), slot, K::node(items[k], slot)});
      double alpha[N], beta[N];
      for (int i = 0; i < N; ++i) {
        alpha[i] = node[K::slot_of(i)].alpha;
        beta[i] = node[K::slot_of(i)].beta;
      }
      const int* map = &map_[N * N * k];
      if constexpr (has_mass_) scatter_scaled_rows<N>(K::mass(items[k]), map, alpha, values);
      if constexpr (has_stiffness_) {
        Vector f;
        Matrix stiffness;
        K::force_and_tangent(items[k], gather<N>(q, &dofs_[N * k]), f, stiffness);
        scatter_scaled_rows<N>(stiffness, map, beta, values);
      }
    }
  }

 private:
  using Item = typename std::decay_t<decltype(K::items(std::declval<const mesh::Mesh&>()))>::value_type;
  static constexpr bool has_mass_ = requires(const Item& item) { K::mass(item); };
  static constexpr bool has_stiffness_ = requires(const Item& item, const Vector& e) { K::force(item, e); };
};

template <class K>
std::shared_ptr<ElementSet> make_set(const mesh::Mesh& mesh, const mesh::DofMap& dofs) {
  return std::make_shared<ElementSetOf<K>>(mesh, dofs);
}

}  // namespace

std::vector<std::shared_ptr<ElementSet>> make_element_sets(const mesh::Mesh& mesh, const mesh::DofMap& dofs) {
  return {make_set<kinds::Beams>(mesh, dofs),         make_set<kinds::Cables>(mesh, dofs),
          make_set<kinds::Trusses>(mesh, dofs),       make_set<kinds::LumpedMasses>(mesh, dofs),
          make_set<kinds::GroundSprings>(mesh, dofs), make_set<kinds::CoupledSprings>(mesh, dofs)};
}

}  // namespace ancat::assembly
