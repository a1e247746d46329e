#include "ancat/simulation/interaction_problem.hpp"

#include <stdexcept>

namespace ancat::simulation {

namespace {

std::vector<pantograph::PantographSpec> specs_of(const std::vector<PantographOnTrack>& pantographs) {
  std::vector<pantograph::PantographSpec> specs;
  for (const PantographOnTrack& p : pantographs) specs.push_back(p.spec);
  return specs;
}

}  // namespace

InteractionProblem::InteractionProblem(const assembly::System& system, const contact::ContactWire& wire,
                                       std::vector<PantographOnTrack> pantographs,
                                       linalg::SparseMatrix damping, double speed, Formulation formulation,
                                       const VectorX& q_static, bool planar, const VectorX& held_state)
    : system_(system),
      wire_(wire),
      pantographs_(std::move(pantographs)),
      blocks_(specs_of(pantographs_), system.dof_count()),
      damping_(std::move(damping)),
      speed_(speed),
      formulation_(formulation),
      q_static_(q_static) {
  catenary_size_ = system.dof_count();
  size_ = catenary_size_ + blocks_.unknowns();
  system.mass_matrix(mass_);
  if (damping_.nonZeros() != mass_.nonZeros())
    throw std::invalid_argument(
        "InteractionProblem: the damping matrix must be assembled on the system's pattern");
  contact_point_.resize(pantographs_.size());
  in_contact_.assign(pantographs_.size(), 0);
  const std::vector<char>& fixed = system.fixed_mask();
  held_.assign(fixed.begin(), fixed.end());
  if (planar)
    for (Index node = 0; node < system.dofs().node_count(); ++node)
      for (int component : {1, 4})
        if (const Index dof = system.dofs().dof(node, component); dof >= 0)
          held_[static_cast<std::size_t>(dof)] = 1;
  for (Index i = 0; i < catenary_size_; ++i)
    if (held_[static_cast<std::size_t>(i)]) held_list_.push_back(i);
  build_moving_pattern();
  if (formulation_ == Formulation::linearised) {
    linalg::SparseMatrix cables;
    system.combined_matrix(q_static_, 1.0, 0.0, linear_stiffness_);
    system.cable_tangent(q_static_, cables);
    // Same pattern: replace the droppers' full tangent by their taut axial stiffness.
    for (Index k = 0; k < linear_stiffness_.nonZeros(); ++k)
      linear_stiffness_.valuePtr()[k] -= cables.valuePtr()[k];
    droppers_ = std::make_unique<LinearDroppers>(system, q_static_);
    droppers_->add_taut_stiffness(linear_stiffness_);
    for (Index col = 0; col < linear_stiffness_.outerSize(); ++col)
      for (linalg::SparseMatrix::InnerIterator it(linear_stiffness_, col); it; ++it)
        if (fixed[static_cast<std::size_t>(col)]) it.valueRef() = 0.0;
    if (linear_stiffness_.nonZeros() != mass_.nonZeros())
      throw std::logic_error("InteractionProblem: linear stiffness off the system's pattern");
    system.residual(q_static_, 1.0, static_residual_);
    if (planar && held_state.size() == catenary_size_) {
      // Held lateral DOFs sit at held_state: their constant share of K_lin·(q − q_s).
      VectorX shift = VectorX::Zero(catenary_size_);
      for (Index i = 0; i < catenary_size_; ++i)
        if (held_[static_cast<std::size_t>(i)] && !fixed[static_cast<std::size_t>(i)])
          shift(i) = held_state(i) - q_static_(i);
      static_residual_ += linear_stiffness_ * shift;
    }
    slack_.assign(droppers_->size(), 0);
    dropper_columns_.resize(droppers_->size());
  }
  // The residual pass skips the held DOFs' rows and columns.
  const auto moving_only = [this](const Index& row, const Index& col, const double&) {
    return !held_[static_cast<std::size_t>(row)] && !held_[static_cast<std::size_t>(col)];
  };
  linalg::SparseMatrix moving_mass = mass_, moving_damping = damping_, stiffness = linear_stiffness_;
  moving_mass.prune(moving_only);
  moving_damping.prune(moving_only);
  if (formulation_ == Formulation::linearised) stiffness.prune(moving_only);
  fused_ = FusedMatrices(moving_mass, moving_damping,
                         formulation_ == Formulation::linearised ? &stiffness : nullptr);
  // Element-wise damping makes the matrix non-symmetric with a positive definite symmetric part:
  // envelope LU without pivoting (linalg/skyline_lu.hpp).
  solver_ = fused_.symmetric()
                ? linalg::make_linear_solver(linalg::SolverKind::automatic,
                                             linalg::MatrixSymmetry::symmetric_positive_definite)
                : linalg::make_linear_solver(linalg::SolverKind::skyline_lu, linalg::MatrixSymmetry::general);
}

double InteractionProblem::head_height(std::size_t p, const VectorX& q) const {
  return pantographs_[p].reference_z_m + q(blocks_.offset(p));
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
    catenary_f_ = linear_stiffness_ * (catenary_q_ - q_static_) + static_residual_;
    droppers_->add_slack_corrections(catenary_q_, 1.0, catenary_f_, slack_);
  }
  f.resize(size_);
  f.head(catenary_size_) = catenary_f_;
  f.tail(size_ - catenary_size_).setZero();
  add_pantograph_and_contact_forces(t, q, 1.0, f);
}

void InteractionProblem::add_pantograph_and_contact_forces(double t, const VectorX& q, double factor,
                                                           VectorX& f) {
  for (std::size_t p = 0; p < pantographs_.size(); ++p) {
    const Index offset = blocks_.offset(p);
    const int n = blocks_.size(p);
    blocks_.add_spring_force(p, q, factor, f);
    double uplift = pantographs_[p].uplift_force_N;
    const double lowered_m = contact_x(p, t) - pantographs_[p].lower_at_m;
    if (lowered_m > 0.0) uplift *= 1.0 - 2.0 * std::min(1.0, lowered_m / (speed_ * kLoweringTime_s));
    f(offset + n - 1) -= factor * uplift;
    const contact::WirePoint point = wire_.locate(contact_x(p, t));
    const double delta = head_height(p, q) - wire_.height(point, q);
    const double fc = contact::penalty_force(pantographs_[p].spec.contact_stiffness_N_per_m, delta);
    contact_point_[p] = point;
    in_contact_[p] = fc > 0.0;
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
  blend_a_ = c_a * a.head(catenary_size_);
  blend_v_ = c_v * v.head(catenary_size_);
  catenary_q_ = q.head(catenary_size_);
  if (formulation_ == Formulation::linearised) {
    out.head(catenary_size_) = c_f * static_residual_;
    blend_q_ = c_f * (catenary_q_ - q_static_);
    fused_.multiply_add(blend_a_, blend_v_, blend_q_, out);
    droppers_->add_slack_corrections(catenary_q_, c_f, out, slack_);
  } else {
    system_.residual(catenary_q_, 1.0, catenary_f_);
    out.head(catenary_size_) = c_f * catenary_f_;
    fused_.multiply_add(blend_a_, blend_v_, blend_q_, out);
  }
  blocks_.add_inertia(a, v, c_a, c_v, out);
  add_pantograph_and_contact_forces(t, q, c_f, out);
  constrain(out);
}

bool InteractionProblem::step_residual(const dynamics::State& s0, const dynamics::State& s1, double alpha_m,
                                       double alpha_f, VectorX& out) {
  if (formulation_ != Formulation::linearised) return false;
  // Linear parts with blended vectors in one pass; the pieces (droppers, contact) at both ends.
  blend_a_ = alpha_m * s0.a + (1.0 - alpha_m) * s1.a;
  blend_v_ = alpha_f * s0.v + (1.0 - alpha_f) * s1.v;
  blend_q_ = alpha_f * s0.q.head(catenary_size_) + (1.0 - alpha_f) * s1.q.head(catenary_size_) - q_static_;
  out.setZero(size_);
  out.head(catenary_size_) = static_residual_;
  fused_.multiply_add(blend_a_, blend_v_, blend_q_, out);
  blocks_.add_inertia(blend_a_, blend_v_, out);
  if (alpha_f != 0.0) {  // the t₀ pieces first: the t₁ ones set the state the solve uses
    std::vector<char> slack_at_start;
    droppers_->add_slack_corrections(s0.q, alpha_f, out, slack_at_start);
    add_pantograph_and_contact_forces(s0.t, s0.q, alpha_f, out);
  }
  droppers_->add_slack_corrections(s1.q, 1.0 - alpha_f, out, slack_);
  add_pantograph_and_contact_forces(s1.t, s1.q, 1.0 - alpha_f, out);
  constrain(out);
  return true;
}

bool InteractionProblem::correction_exact(double t, const VectorX& q) const {
  if (formulation_ != Formulation::linearised) return false;
  for (std::size_t p = 0; p < pantographs_.size(); ++p)
    if ((penetration(p, t, q) > 0.0) != static_cast<bool>(in_contact_[p])) return false;
  for (std::size_t d = 0; d < droppers_->size(); ++d)
    if (droppers_->slack(d, q) != static_cast<bool>(slack_[d])) return false;
  return true;
}

void InteractionProblem::mass_times(const VectorX& x, VectorX& out) const {
  out.resize(size_);
  out.head(catenary_size_) = mass_ * x.head(catenary_size_);
  blocks_.mass_times(x, out);
}

void InteractionProblem::damping_times(const VectorX& x, VectorX& out) const {
  out.resize(size_);
  out.head(catenary_size_) = damping_ * x.head(catenary_size_);
  blocks_.damping_times(x, out);
}

void InteractionProblem::constrain(VectorX& x) const {
  for (Index i : held_list_) x(i) = 0.0;
}

}  // namespace ancat::simulation
