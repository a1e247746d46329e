#include "ancat/simulation/catenary_formulation.hpp"

#include <algorithm>
#include <stdexcept>

#include "ancat/simulation/dynamic_numbering.hpp"
#include "ancat/simulation/fused_matrices.hpp"
#include "ancat/simulation/linear_droppers.hpp"

namespace ancat::simulation {

namespace {

/// M, C (and K) with the held DOFs' rows and columns removed, packed for the residual pass.
FusedMatrices pack_moving(const linalg::SparseMatrix& mass, const linalg::SparseMatrix& damping,
                          const linalg::SparseMatrix* stiffness, const std::vector<char>& held,
                          bool allow_rayleigh_form = true) {
  const auto moving_only = [&held](const Index& row, const Index& col, const double&) {
    return !held[static_cast<std::size_t>(row)] && !held[static_cast<std::size_t>(col)];
  };
  linalg::SparseMatrix m = mass, c = damping, k;
  m.prune(moving_only);
  c.prune(moving_only);
  if (stiffness) {
    k = *stiffness;
    k.prune(moving_only);
  }
  return FusedMatrices(m, c, stiffness ? &k : nullptr, true, allow_rayleigh_form);
}

/// The nonlinear ANCF catenary: f(q) from the system, K(q) assembled at each factorisation.
class NonlinearCatenary final : public CatenaryFormulation {
 public:
  NonlinearCatenary(const assembly::System& system, linalg::SparseMatrix mass, linalg::SparseMatrix damping,
                    const std::vector<char>& held)
      : CatenaryFormulation(std::move(mass), std::move(damping)),
        system_(system),
        fused_(pack_moving(mass_, damping_, nullptr, held)) {}

  void force(const VectorX& q, VectorX& f) override {
    q_ = q.head(system_.dof_count());
    system_.residual(q_, 1.0, f);
  }
  void smooth_residual(const VectorX& q, const VectorX& a, const VectorX& v, double c_f, VectorX& out) override {
    force(q, f_);
    out.head(system_.dof_count()) = c_f * f_;
    fused_.multiply_add(a, v, unused_, out);
  }
  void blended_smooth_residual(const VectorX&, const VectorX&, double, const VectorX&, const VectorX&,
                               VectorX&) override {
    throw std::logic_error("NonlinearCatenary: no blended residual (not piecewise linear)");
  }
  void predicted_smooth_residual(const dynamics::State&, const VectorX&, const dynamics::Predictor&, double, double,
                                 VectorX&) override {
    throw std::logic_error("NonlinearCatenary: no blended residual (not piecewise linear)");
  }
  void add_pieces(const VectorX&, double, VectorX&, bool) override {}
  bool piecewise_linear() const override { return false; }
  bool pieces_unchanged(const VectorX&) const override { return false; }
  void active_pieces(std::vector<StiffnessPiece>&) const override {}
  std::size_t piece_count() const override { return 0; }
  void stiffness_and_mass(const VectorX& q, double c_K, double c_M, std::vector<double>& values) override {
    q_ = q.head(system_.dof_count());
    system_.combined_matrix(q_, c_K, c_M, matrix_);
    if (matrix_.nonZeros() != system_.pattern().nonZeros())
      throw std::logic_error("NonlinearCatenary: iteration matrix off the system's pattern");
    values.assign(matrix_.valuePtr(), matrix_.valuePtr() + matrix_.nonZeros());
  }
  bool symmetric() const override { return fused_.symmetric(); }

 private:
  const assembly::System& system_;
  FusedMatrices fused_;
  linalg::SparseMatrix matrix_;
  VectorX q_, f_, unused_;
};

/// The catenary linearised about q_s: f = K_lin·(q − q_s) + R(q_s) + slack corrections.
class LinearisedCatenary final : public CatenaryFormulation {
 public:
  LinearisedCatenary(const assembly::System& system, linalg::SparseMatrix mass, linalg::SparseMatrix damping,
                     const VectorX& q_static, const std::vector<char>& held, const VectorX& held_state,
                     Precision precision)
      : CatenaryFormulation(std::move(mass), std::move(damping)),
        q_static_(q_static),
        droppers_(system, q_static),
        sweep_(held_tail_begin(held)) {
    const std::vector<char>& fixed = system.fixed_mask();
    const Index n = system.dof_count();
    linalg::SparseMatrix cables;
    system.combined_matrix(q_static_, 1.0, 0.0, stiffness_);
    system.cable_tangent(q_static_, cables);
    // Same pattern: replace the droppers' full tangent by their taut axial stiffness.
    for (Index k = 0; k < stiffness_.nonZeros(); ++k) stiffness_.valuePtr()[k] -= cables.valuePtr()[k];
    droppers_.add_taut_stiffness(stiffness_);
    for (Index col = 0; col < stiffness_.outerSize(); ++col)
      for (linalg::SparseMatrix::InnerIterator it(stiffness_, col); it; ++it)
        if (fixed[static_cast<std::size_t>(col)]) it.valueRef() = 0.0;
    if (stiffness_.nonZeros() != mass_.nonZeros())
      throw std::logic_error("LinearisedCatenary: linear stiffness off the system's pattern");
    system.residual(q_static_, 1.0, static_residual_);
    if (held_state.size() == n) {
      // Held lateral DOFs sit at held_state: their constant share of K_lin·(q − q_s).
      VectorX shift = VectorX::Zero(n);
      bool any = false;
      for (Index i = 0; i < n; ++i)
        if (held[static_cast<std::size_t>(i)] && !fixed[static_cast<std::size_t>(i)]) {
          shift(i) = held_state(i) - q_static_(i);
          any = true;
        }
      if (any) static_residual_ += stiffness_ * shift;
    }
    slack_.assign(droppers_.size(), 0);
    // Mixed precision rounds the plain form's M and C; double precision takes the Rayleigh form.
    fused_ = pack_moving(mass_, damping_, &stiffness_, held, precision != Precision::mixed);
    fused_.use_single_precision(precision == Precision::mixed);
  }

  void force(const VectorX& q, VectorX& f) override {
    const Index n = q_static_.size();
    f = stiffness_ * (q.head(n) - q_static_) + static_residual_;
    droppers_.add_slack_corrections(q, 1.0, f, slack_);
  }
  void smooth_residual(const VectorX& q, const VectorX& a, const VectorX& v, double c_f, VectorX& out) override {
    const Index n = q_static_.size();
    out.head(n) = c_f * static_residual_;
    blend_q_ = c_f * (q.head(n) - q_static_);
    fused_.multiply_add(a, v, blend_q_, out);
  }
  void blended_smooth_residual(const VectorX& q0, const VectorX& q1, double w, const VectorX& a, const VectorX& v,
                               VectorX& out) override {
    const Index n = q_static_.size();
    out.head(n) = static_residual_;
    blend_q_ = w * q0.head(n) + (1.0 - w) * q1.head(n) - q_static_;
    fused_pass(fused_, a, v, blend_q_, out);
  }
  void predicted_smooth_residual(const dynamics::State& s0, const VectorX& q1, const dynamics::Predictor& predictor,
                                 double alpha_m, double alpha_f, VectorX& out) override {
    const Index n = q_static_.size();
    out.head(n) = static_residual_;
    if (pass_) {  // a batch's shared pass reads vectors: the blends written out, as step_residual does
      blend_q_ = alpha_f * s0.q.head(n) + (1.0 - alpha_f) * q1.head(n) - q_static_;
      blend_v_.resize(n);
      blend_a_.resize(alpha_m != 0.0 ? n : 0);
      for (Index i = 0; i < n; ++i) {
        const double a0 = s0.a(i);
        blend_v_(i) = predictor.blended_v(s0.v(i), a0, alpha_f);
        if (alpha_m != 0.0) blend_a_(i) = dynamics::Predictor::blended_a(a0, alpha_m);
      }
      fused_pass(fused_, alpha_m != 0.0 ? blend_a_ : s0.a, blend_v_, blend_q_, out);
      return;
    }
    fused_.multiply_add_predicted({s0.q.data(), s0.v.data(), s0.a.data(), q1.data(), q_static_.data(), predictor,
                                   alpha_m, alpha_f},
                                  out);
  }
  bool writes_predicted_positions() const override { return true; }
  void predicted_smooth_residual_writing_q1(const dynamics::State& s0, VectorX& q1, const dynamics::Predictor& predictor,
                                            double alpha_m, double alpha_f, VectorX& out) override {
    // The held tail (from sweep_ on) is neither read nor written: the pass does not reach it, and
    // the integrator keeps its positions (SecondOrderProblem::held_block).
    const Index n = q_static_.size(), m = sweep_;
    out.head(m) = static_residual_.head(m);
    if (!pass_) {  // the blends a block at a time, the predicted positions written by the pass
      fused_.multiply_add_predicted({s0.q.data(), s0.v.data(), s0.a.data(), nullptr, q_static_.data(), predictor,
                                     alpha_m, alpha_f, q1.data(), m},
                                    out);
      return;
    }
    // The batch's written-out blends (as predicted_smooth_residual's), q₁ computed and written in the
    // same sweep over the state at t₀: each entry by the integrator's and the vector expressions.
    blend_q_.resize(n);
    blend_v_.resize(n);
    blend_a_.resize(alpha_m != 0.0 ? n : 0);
    const double* q0 = s0.q.data();
    const double* v0 = s0.v.data();
    const double* a0 = s0.a.data();
    const double* qs = q_static_.data();
    double* p1 = q1.data();
    double* bq = blend_q_.data();
    double* bv = blend_v_.data();
    const double wf = 1.0 - alpha_f;
    for (Index i = 0; i < m; ++i) {
      const double q = predictor.q_base(q0[i], v0[i], a0[i]) + predictor.c_q * a0[i];
      p1[i] = q;
      bq[i] = (alpha_f * q0[i] + wf * q) - qs[i];
      bv[i] = predictor.blended_v(v0[i], a0[i], alpha_f);
    }
    if (alpha_m != 0.0)
      for (Index i = 0; i < m; ++i) blend_a_(i) = dynamics::Predictor::blended_a(a0[i], alpha_m);
    fused_pass(fused_, alpha_m != 0.0 ? blend_a_ : s0.a, blend_v_, blend_q_, out);
  }
  void add_pieces(const VectorX& q, double factor, VectorX& out, bool remember) override {
    droppers_.add_slack_corrections(q, factor, out, remember ? slack_ : scratch_);
  }
  bool piecewise_linear() const override { return true; }
  bool pieces_unchanged(const VectorX& q) const override {
    for (std::size_t d = 0; d < droppers_.size(); ++d)
      if (droppers_.slack(d, q) != static_cast<bool>(slack_[d])) return false;
    return true;
  }
  void active_pieces(std::vector<StiffnessPiece>& out) const override {
    // A slack dropper removes (1 − r)·EA/L0·b·bᵀ.
    for (std::size_t d = 0; d < slack_.size(); ++d)
      if (slack_[d]) out.push_back({d, &droppers_.direction(d), droppers_.slack_stiffness_change(d)});
  }
  std::size_t piece_count() const override { return droppers_.size(); }
  void stiffness_and_mass(const VectorX&, double c_K, double c_M, std::vector<double>& values) override {
    const double* k = stiffness_.valuePtr();
    const double* m = mass_.valuePtr();
    values.resize(static_cast<std::size_t>(stiffness_.nonZeros()));
    for (std::size_t g = 0; g < values.size(); ++g) values[g] = c_K * k[g] + c_M * m[g];
  }
  bool symmetric() const override { return fused_.symmetric(); }

 private:
  VectorX q_static_;
  LinearDroppers droppers_;
  linalg::SparseMatrix stiffness_;  // K(q_s) with the droppers' taut axial stiffness only
  VectorX static_residual_;         // R(q_s), with the held DOFs' share
  Index sweep_;                     // the held DOFs that end the numbering start here (held_tail_begin)
  FusedMatrices fused_;             // M, C, K_lin for the residual pass
  std::vector<char> slack_, scratch_;
  VectorX blend_q_, blend_v_, blend_a_;
};

}  // namespace

std::unique_ptr<CatenaryFormulation> make_catenary_formulation(
    Formulation formulation, const assembly::System& system, linalg::SparseMatrix damping, const VectorX& q_static,
    const std::vector<char>& held, const VectorX& held_state, Precision precision) {
  linalg::SparseMatrix mass;
  system.mass_matrix(mass);
  if (damping.nonZeros() != mass.nonZeros())
    throw std::invalid_argument("CatenaryFormulation: the damping matrix must be assembled on the system's pattern");
  if (formulation == Formulation::nonlinear && precision != Precision::double_precision)
    throw std::invalid_argument("CatenaryFormulation: mixed precision needs the linearised formulation");
  if (formulation == Formulation::nonlinear)
    return std::make_unique<NonlinearCatenary>(system, std::move(mass), std::move(damping), held);
  return std::make_unique<LinearisedCatenary>(system, std::move(mass), std::move(damping), q_static, held,
                                              held_state, precision);
}

}  // namespace ancat::simulation
