#include "ancat/simulation/interaction_problem.hpp"

#include "ancat/simulation/dynamic_numbering.hpp"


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
                                       const VectorX& q_static, bool planar, const VectorX& held_state,
                                       Precision precision, const std::vector<Index>& also_held)
    : system_(system),
      wire_(wire),
      pantographs_(std::move(pantographs)),
      speed_(speed),
      catenary_size_(system.dof_count()),
      held_(held_dofs(system, planar, also_held)),
      held_tail_begin_(held_tail_begin(held_)),
      catenary_(make_catenary_formulation(formulation, system, std::move(damping), q_static, held_,
                                          planar ? held_state : VectorX(), precision)),
      factor_precision_(precision == Precision::mixed ? linalg::FactorPrecision::single_precision
                                                      : linalg::FactorPrecision::double_precision),
      blocks_(specs_of(pantographs_), catenary_size_),
      size_(catenary_size_ + blocks_.unknowns()),
      matrix_(system.pattern(), held_, catenary_->symmetric(), factor_precision_),
      coupling_(size_, catenary_->piece_count(), [this](const VectorX& r, VectorX& dx) { solve_blocks(r, dx); },
                [this](const std::vector<const VectorX*>& r, const std::vector<VectorX*>& dx) {
                  solve_blocks_many(r, dx);
                },
                [this](const std::vector<std::pair<Index, double>>& b, linalg::WindowedVector& column) {
                  return solve_local(b, column);
                }) {
  for (Index i = 0; i < catenary_size_; ++i)
    if (held_[static_cast<std::size_t>(i)]) held_list_.push_back(i);
  contact_point_.resize(pantographs_.size());
  contact_x_.assign(pantographs_.size(), 0.0);
  in_contact_.assign(pantographs_.size(), 0);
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
  catenary_->force(q, catenary_f_);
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
    contact_x_[p] = contact_x(p, t);
    in_contact_[p] = fc > 0.0;
    if (fc == 0.0) continue;
    // The contact force pushes the wire up (an external load on it) and the head down.
    for (std::size_t i = 0; i < 4; ++i)
      if (!system_.fixed_mask()[static_cast<std::size_t>(point.z_dofs[i])])
        f(point.z_dofs[i]) -= factor * fc * point.shape[i];
    f(offset) += factor * fc;
  }
}

void InteractionProblem::residual_terms(double t, const VectorX& q, const VectorX& a, const VectorX& v, double c_a,
                                        double c_v, double c_f, VectorX& out) {
  out.setZero(size_);
  scaled_a_ = c_a * a.head(catenary_size_);
  scaled_v_ = c_v * v.head(catenary_size_);
  catenary_->smooth_residual(q, scaled_a_, scaled_v_, c_f, out);
  catenary_->add_pieces(q, c_f, out, true);
  blocks_.add_inertia(a, v, c_a, c_v, out);
  add_pantograph_and_contact_forces(t, q, c_f, out);
  constrain(out);
}

bool InteractionProblem::step_residual(const dynamics::State& s0, const dynamics::State& s1, double alpha_m,
                                       double alpha_f, VectorX& out) {
  if (!catenary_->piecewise_linear()) return false;
  // The smooth part at the blended state in one pass; the pieces (droppers, contact) at both ends.
  // With αm = 0 (HHT-α, Newmark) the blended acceleration is a₁ itself.
  if (alpha_m != 0.0) blend_a_ = alpha_m * s0.a + (1.0 - alpha_m) * s1.a;
  const VectorX& blend_a = alpha_m != 0.0 ? blend_a_ : s1.a;
  blend_v_ = alpha_f * s0.v + (1.0 - alpha_f) * s1.v;
  out.resize(size_);
  out.tail(size_ - catenary_size_).setZero();  // the catenary rows are set by the smooth residual
  catenary_->blended_smooth_residual(s0.q, s1.q, alpha_f, blend_a, blend_v_, out);
  blocks_.add_inertia(blend_a, blend_v_, out);
  add_pieces_at_both_ends(s0, s1.t, s1.q, alpha_f, out);
  return true;  // the integrator constrains the residual
}

bool InteractionProblem::predicted_step_residual(const dynamics::State& s0, const VectorX& q1,
                                                 const dynamics::Predictor& predictor, double alpha_m,
                                                 double alpha_f, VectorX& out) {
  if (!catenary_->piecewise_linear()) return false;
  // As step_residual with s1 the predictor (a₁ = a₀): the catenary's blends are evaluated inside its
  // pass; the pantographs' few unknowns get theirs here, entry by entry as step_residual's vectors.
  out.resize(size_);
  out.tail(size_ - catenary_size_).setZero();
  catenary_->predicted_smooth_residual(s0, q1, predictor, alpha_m, alpha_f, out);
  finish_predicted_residual(s0, q1, predictor, alpha_m, alpha_f, out);
  return true;  // the integrator constrains the residual
}

bool InteractionProblem::predicted_step_residual_writing_q1(const dynamics::State& s0, VectorX& q1,
                                                            const dynamics::Predictor& predictor, double alpha_m,
                                                            double alpha_f, VectorX& out) {
  if (!catenary_->piecewise_linear() || !catenary_->writes_predicted_positions()) return false;
  out.resize(size_);
  out.tail(size_ - catenary_size_).setZero();
  catenary_->predicted_smooth_residual_writing_q1(s0, q1, predictor, alpha_m, alpha_f, out);
  for (Index i = catenary_size_; i < size_; ++i)  // the pantographs' positions, as the integrator's predictor
    q1(i) = predictor.q_base(s0.q(i), s0.v(i), s0.a(i)) + predictor.c_q * s0.a(i);
  finish_predicted_residual(s0, q1, predictor, alpha_m, alpha_f, out);
  return true;
}

void InteractionProblem::finish_predicted_residual(const dynamics::State& s0, const VectorX& q1,
                                                   const dynamics::Predictor& predictor, double alpha_m,
                                                   double alpha_f, VectorX& out) {
  blend_a_.resize(size_);
  blend_v_.resize(size_);
  for (Index i = catenary_size_; i < size_; ++i) {
    const double a0 = s0.a(i);
    blend_a_(i) = dynamics::Predictor::blended_a(a0, alpha_m);
    blend_v_(i) = predictor.blended_v(s0.v(i), a0, alpha_f);
  }
  blocks_.add_inertia(blend_a_, blend_v_, out);
  add_pieces_at_both_ends(s0, s0.t + predictor.h, q1, alpha_f, out);
}

void InteractionProblem::add_pieces_at_both_ends(const dynamics::State& s0, double t1, const VectorX& q1,
                                                 double alpha_f, VectorX& out) {
  if (alpha_f != 0.0) {  // the t₀ pieces first: the t₁ ones set the state the solve uses
    catenary_->add_pieces(s0.q, alpha_f, out, false);
    add_pantograph_and_contact_forces(s0.t, s0.q, alpha_f, out);
  }
  catenary_->add_pieces(q1, 1.0 - alpha_f, out, true);
  add_pantograph_and_contact_forces(t1, q1, 1.0 - alpha_f, out);
}

bool InteractionProblem::correction_exact(double t, const VectorX& q) const {
  if (!catenary_->piecewise_linear()) return false;
  for (std::size_t p = 0; p < pantographs_.size(); ++p)
    if ((penetration(p, t, q) > 0.0) != static_cast<bool>(in_contact_[p])) return false;
  return catenary_->pieces_unchanged(q);
}

void InteractionProblem::mass_times(const VectorX& x, VectorX& out) const {
  out.resize(size_);
  out.head(catenary_size_) = catenary_->mass() * x.head(catenary_size_);
  blocks_.mass_times(x, out);
}

void InteractionProblem::damping_times(const VectorX& x, VectorX& out) const {
  out.resize(size_);
  out.head(catenary_size_) = catenary_->damping() * x.head(catenary_size_);
  blocks_.damping_times(x, out);
}

void InteractionProblem::constrain(VectorX& x) const {
  for (Index i : held_list_) x(i) = 0.0;
}

}  // namespace ancat::simulation
