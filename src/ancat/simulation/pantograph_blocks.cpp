#include "ancat/simulation/pantograph_blocks.hpp"

namespace ancat::simulation {

PantographBlocks::PantographBlocks(const std::vector<pantograph::PantographSpec>& specs, Index first) {
  Index next = first;
  for (const pantograph::PantographSpec& spec : specs) {
    offsets_.push_back(next);
    next += spec.size();
    mass_.push_back(spec.mass_matrix());
    stiffness_.push_back(spec.stiffness_matrix());
    damping_.push_back(spec.damping_matrix());
  }
  unknowns_ = next - first;
  lu_.resize(specs.size());
  head_columns_.resize(specs.size());
}

void PantographBlocks::add_spring_force(std::size_t p, const VectorX& q, double factor, VectorX& f) const {
  f.segment(offsets_[p], size(p)) += factor * (stiffness_[p] * q.segment(offsets_[p], size(p)));
}

void PantographBlocks::add_inertia(const VectorX& a, const VectorX& v, double c_a, double c_v, VectorX& out) const {
  for (std::size_t p = 0; p < count(); ++p) {
    const int n = size(p);
    const Index offset = offsets_[p];
    out.segment(offset, n) += c_a * (mass_[p] * a.segment(offset, n)) + c_v * (damping_[p] * v.segment(offset, n));
  }
}

void PantographBlocks::add_inertia(const VectorX& a, const VectorX& v, VectorX& out) const {
  for (std::size_t p = 0; p < count(); ++p) {
    const int n = size(p);
    const Index offset = offsets_[p];
    out.segment(offset, n) += mass_[p] * a.segment(offset, n) + damping_[p] * v.segment(offset, n);
  }
}

void PantographBlocks::mass_times(const VectorX& x, VectorX& out) const {
  for (std::size_t p = 0; p < count(); ++p) out.segment(offsets_[p], size(p)) = mass_[p] * x.segment(offsets_[p], size(p));
}

void PantographBlocks::damping_times(const VectorX& x, VectorX& out) const {
  for (std::size_t p = 0; p < count(); ++p)
    out.segment(offsets_[p], size(p)) = damping_[p] * x.segment(offsets_[p], size(p));
}

void PantographBlocks::factorize(double c_K, double c_C, double c_M) {
  for (std::size_t p = 0; p < count(); ++p) {
    lu_[p].compute(c_K * stiffness_[p] + c_C * damping_[p] + c_M * mass_[p]);
    head_columns_[p].begin = offsets_[p];
    head_columns_[p].values = lu_[p].solve(Eigen::VectorXd::Unit(size(p), 0));
  }
}

void PantographBlocks::solve(const VectorX& r, VectorX& dx) const {
  for (std::size_t p = 0; p < count(); ++p) dx.segment(offsets_[p], size(p)) = lu_[p].solve(r.segment(offsets_[p], size(p)));
}

}  // namespace ancat::simulation
