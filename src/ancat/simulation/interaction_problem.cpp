#include "ancat/simulation/interaction_problem.hpp"

#include <stdexcept>

namespace ancat::simulation {

InteractionProblem::InteractionProblem(const assembly::System& system, const contact::ContactWire& wire,
                                       std::vector<PantographOnTrack> pantographs,
                                       linalg::SparseMatrix damping, double speed, Formulation formulation,
                                       const VectorX& q_static)
    : system_(system),
      wire_(wire),
      pantographs_(std::move(pantographs)),
      damping_(std::move(damping)),
      speed_(speed),
      formulation_(formulation),
      q_static_(q_static) {
  catenary_size_ = system.dof_count();
  size_ = catenary_size_;
  system.mass_matrix(mass_);
  if (damping_.nonZeros() != mass_.nonZeros())
    throw std::invalid_argument(
        "InteractionProblem: the damping matrix must be assembled on the system's pattern");
  for (const PantographOnTrack& p : pantographs_) {
    offsets_.push_back(size_);
    size_ += p.spec.size();
    panto_mass_.push_back(p.spec.mass_matrix());
    panto_stiffness_.push_back(p.spec.stiffness_matrix());
    panto_damping_.push_back(p.spec.damping_matrix());
  }
  panto_lu_.resize(pantographs_.size());
  coupling_.resize(pantographs_.size());
  if (formulation_ == Formulation::linearised) {
    linalg::SparseMatrix droppers;
    system.combined_matrix(q_static_, 1.0, 0.0, wire_stiffness_);
    system.cable_tangent(q_static_, droppers);
    // Same pattern: subtract the droppers' values in place; eliminated DOFs carry no stiffness.
    for (Index k = 0; k < wire_stiffness_.nonZeros(); ++k)
      wire_stiffness_.valuePtr()[k] -= droppers.valuePtr()[k];
    for (Index col = 0; col < wire_stiffness_.outerSize(); ++col)
      for (linalg::SparseMatrix::InnerIterator it(wire_stiffness_, col); it; ++it)
        if (system.fixed_mask()[static_cast<std::size_t>(col)]) it.valueRef() = 0.0;
    system.residual(q_static_, 1.0, linear_offset_);
    system.add_cable_forces(q_static_, -1.0, linear_offset_);
  }
  solver_ = linalg::make_linear_solver(linalg::SolverKind::automatic,
                                       linalg::MatrixSymmetry::symmetric_positive_definite);
}

double InteractionProblem::head_height(std::size_t p, const VectorX& q) const {
  return pantographs_[p].reference_z_m + q(offsets_[p]);
}

double InteractionProblem::penetration(std::size_t p, double t, const VectorX& q) const {
  const contact::WirePoint point = wire_.locate(contact_x(p, t));
  return head_height(p, q) - wire_.height(point, q);
}

double InteractionProblem::contact_force(std::size_t p, double t, const VectorX& q) const {
  return contact::penalty_force(pantographs_[p].spec.contact_stiffness_N_per_m, penetration(p, t, q));
}

void InteractionProblem::force(double t, const VectorX& q, VectorX& f) {
  catenary_q_ = q.head(catenary_size_);
  if (formulation_ == Formulation::nonlinear) {
    system_.residual(catenary_q_, 1.0, catenary_f_);
  } else {
    catenary_f_ = wire_stiffness_ * (catenary_q_ - q_static_) + linear_offset_;
    system_.add_cable_forces(catenary_q_, 1.0, catenary_f_);
  }
  f.resize(size_);
  f.head(catenary_size_) = catenary_f_;
  f.tail(size_ - catenary_size_).setZero();
  add_pantograph_and_contact_forces(t, q, 1.0, f);
}

void InteractionProblem::add_pantograph_and_contact_forces(double t, const VectorX& q, double factor,
                                                           VectorX& f) {
  for (std::size_t p = 0; p < pantographs_.size(); ++p) {
    const Index offset = offsets_[p];
    const int n = pantographs_[p].spec.size();
    f.segment(offset, n) += factor * (panto_stiffness_[p] * q.segment(offset, n));
    f(offset + n - 1) -= factor * pantographs_[p].uplift_force_N;
    const contact::WirePoint point = wire_.locate(contact_x(p, t));
    const double delta = head_height(p, q) - wire_.height(point, q);
    const double fc = contact::penalty_force(pantographs_[p].spec.contact_stiffness_N_per_m, delta);
    Coupling& coupling = coupling_[p];
    if (coupling.point.beam != point.beam || coupling.point.xi != point.xi) coupling.valid = false;
    coupling.point = point;
    coupling.active = fc > 0.0;
    if (fc == 0.0) continue;
    // The contact force pushes the wire up (an external load on it) and the head down.
    for (std::size_t i = 0; i < 4; ++i)
      if (!system_.fixed_mask()[static_cast<std::size_t>(point.z_dofs[i])])
        f(point.z_dofs[i]) -= factor * fc * point.shape[i];
    f(offset) += factor * fc;
  }
}

void InteractionProblem::residual_terms(double t, const VectorX& q, const VectorX& a, const VectorX& v,
                                        double c_a, double c_v, double c_f, VectorX& out) {
  out.setZero(size_);
  const bool linear = formulation_ == Formulation::linearised;
  if (linear) {
    catenary_q_ = q.head(catenary_size_) - q_static_;
    out.head(catenary_size_) = c_f * linear_offset_;
  } else {
    catenary_q_ = q.head(catenary_size_);
    system_.residual(catenary_q_, 1.0, catenary_f_);
    out.head(catenary_size_) = c_f * catenary_f_;
  }
  // Fused pass: M, C and (linearised) the wire stiffness share the system's pattern.
  const int* outer = mass_.outerIndexPtr();
  const int* inner = mass_.innerIndexPtr();
  const double* m = mass_.valuePtr();
  const double* c = damping_.valuePtr();
  const double* k = linear ? wire_stiffness_.valuePtr() : nullptr;
  double* o = out.data();
  for (Index col = 0; col < catenary_size_; ++col) {
    const double ac = c_a * a(col), vc = c_v * v(col), dc = linear ? c_f * catenary_q_(col) : 0.0;
    for (int idx = outer[col]; idx < outer[col + 1]; ++idx)
      o[inner[idx]] += m[idx] * ac + c[idx] * vc + (linear ? k[idx] * dc : 0.0);
  }
  if (linear) {
    catenary_q_ = q.head(catenary_size_);
    system_.add_cable_forces(catenary_q_, c_f, out);
  }
  for (std::size_t p = 0; p < pantographs_.size(); ++p) {
    const int n = pantographs_[p].spec.size();
    const Index offset = offsets_[p];
    out.segment(offset, n) +=
        c_a * (panto_mass_[p] * a.segment(offset, n)) + c_v * (panto_damping_[p] * v.segment(offset, n));
  }
  add_pantograph_and_contact_forces(t, q, c_f, out);
  constrain(out);
}

void InteractionProblem::mass_times(const VectorX& x, VectorX& out) const {
  out.resize(size_);
  out.head(catenary_size_) = mass_ * x.head(catenary_size_);
  for (std::size_t p = 0; p < pantographs_.size(); ++p) {
    const int n = pantographs_[p].spec.size();
    out.segment(offsets_[p], n) = panto_mass_[p] * x.segment(offsets_[p], n);
  }
}

void InteractionProblem::damping_times(const VectorX& x, VectorX& out) const {
  out.resize(size_);
  out.head(catenary_size_) = damping_ * x.head(catenary_size_);
  for (std::size_t p = 0; p < pantographs_.size(); ++p) {
    const int n = pantographs_[p].spec.size();
    out.segment(offsets_[p], n) = panto_damping_[p] * x.segment(offsets_[p], n);
  }
}

bool InteractionProblem::factorize(double t, const VectorX& q, double c_K, double c_C, double c_M) {
  catenary_q_ = formulation_ == Formulation::nonlinear ? VectorX(q.head(catenary_size_)) : q_static_;
  system_.combined_matrix(catenary_q_, c_K, c_M, matrix_);
  if (damping_.nonZeros() == matrix_.nonZeros()) {
    double* values = matrix_.valuePtr();
    const double* c = damping_.valuePtr();
    for (Index k = 0; k < matrix_.nonZeros(); ++k) values[k] += c_C * c[k];
  } else {
    matrix_ += c_C * damping_;
  }
  if (!analyzed_) {
    solver_->analyze(matrix_);
    analyzed_ = true;
  }
  if (solver_->factorize(matrix_) != linalg::SolverStatus::success) return false;
  for (std::size_t p = 0; p < pantographs_.size(); ++p) {
    panto_lu_[p].compute(c_K * panto_stiffness_[p] + c_C * panto_damping_[p] + c_M * panto_mass_[p]);
    coupling_[p].valid = false;
  }
  stiffness_factor_ = c_K;
  (void)t;
  return true;
}

void InteractionProblem::solve(const VectorX& r, VectorX& dx) const {
  solve_blocks(r, dx);
  // Woodbury: (A₀ + U·D·Uᵀ)⁻¹r = y − Z·(D⁻¹ + UᵀZ)⁻¹·Uᵀy, y = A₀⁻¹r, Z = A₀⁻¹U, D = c_K·k_s·I.
  std::vector<std::size_t> active;
  for (std::size_t p = 0; p < coupling_.size(); ++p)
    if (coupling_[p].active) active.push_back(p);
  if (active.empty()) return;
  const auto m = static_cast<Index>(active.size());
  auto u_dot = [&](std::size_t p, const VectorX& x) {
    const Coupling& c = coupling_[p];
    double value = -x(offsets_[p]);
    for (std::size_t i = 0; i < 4; ++i) value += c.point.shape[i] * x(c.point.z_dofs[i]);
    return value;
  };
  for (std::size_t p : active) {
    Coupling& c = coupling_[p];
    if (c.valid) continue;
    VectorX u = VectorX::Zero(size_);
    for (std::size_t i = 0; i < 4; ++i) u(c.point.z_dofs[i]) = c.point.shape[i];
    u(offsets_[p]) = -1.0;
    constrain(u);
    solve_blocks(u, c.z);
    c.valid = true;
  }
  Eigen::MatrixXd capacitance(m, m);
  Eigen::VectorXd projected(m);
  for (Index i = 0; i < m; ++i) {
    const std::size_t p = active[static_cast<std::size_t>(i)];
    projected(i) = u_dot(p, dx);
    for (Index j = 0; j < m; ++j)
      capacitance(i, j) = u_dot(p, coupling_[active[static_cast<std::size_t>(j)]].z);
    capacitance(i, i) += 1.0 / (stiffness_factor_ * pantographs_[p].spec.contact_stiffness_N_per_m);
  }
  const Eigen::VectorXd weights = capacitance.partialPivLu().solve(projected);
  for (Index i = 0; i < m; ++i) dx -= weights(i) * coupling_[active[static_cast<std::size_t>(i)]].z;
}

void InteractionProblem::solve_blocks(const VectorX& r, VectorX& dx) const {
  dx.resize(size_);
  VectorX head;
  solver_->solve(r.head(catenary_size_), head);
  dx.head(catenary_size_) = head;
  for (std::size_t p = 0; p < pantographs_.size(); ++p) {
    const int n = pantographs_[p].spec.size();
    dx.segment(offsets_[p], n) = panto_lu_[p].solve(r.segment(offsets_[p], n));
  }
}

void InteractionProblem::constrain(VectorX& x) const {
  const std::vector<char>& fixed = system_.fixed_mask();
  for (Index i = 0; i < catenary_size_; ++i)
    if (fixed[static_cast<std::size_t>(i)]) x(i) = 0.0;
}

}  // namespace ancat::simulation
