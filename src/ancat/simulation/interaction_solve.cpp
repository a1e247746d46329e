// The iteration matrix of InteractionProblem: factorisation, the block solve and the rank-one
// changes (contact springs, slack droppers) by the Woodbury identity.

#include "ancat/simulation/interaction_problem.hpp"

namespace ancat::simulation {

bool InteractionProblem::factorize(double /*t*/, const VectorX& q, double c_K, double c_C, double c_M) {
  catenary_->stiffness_and_mass(q, c_K, c_M, stiffness_and_mass_);
  // A batch member uses the shared factor when this is its step, its own otherwise (events).
  const bool shared = member_ && catenary_->piecewise_linear() &&
                      member_->shared().adopt(system_.pattern(), held_, catenary_->symmetric(), stiffness_and_mass_,
                                              catenary_->damping(), c_K, c_C, c_M);
  if (shared) {
    member_->rejoin();
  } else {
    if (member_) member_->stand_aside();
    if (!matrix_.factorize(stiffness_and_mass_, catenary_->damping(), c_C)) return false;
  }
  blocks_.factorize(c_K, c_C, c_M);
  coupling_.clear();
  stiffness_factor_ = c_K;
  return true;
}

void InteractionProblem::solve_blocks(const VectorX& r, VectorX& dx) const {
  dx.setZero(size_);
  if (member_ && member_->active())
    member_->shared().solve(r, dx);
  else
    matrix_.solve(r, dx);
  blocks_.solve(r, dx);
}

std::vector<RankOneChange> InteractionProblem::active_changes() const {
  std::vector<RankOneChange> changes;
  const std::vector<char>& fixed = system_.fixed_mask();
  for (std::size_t p = 0; p < pantographs_.size(); ++p) {
    if (!in_contact_[p]) continue;
    // Contact spring c_K·k_s·u·uᵀ, u = S(ξ) on the wire's z DOFs and −1 on the head.
    RankOneChange change;
    change.d = stiffness_factor_ * pantographs_[p].spec.contact_stiffness_N_per_m;
    const contact::WirePoint& point = contact_point_[p];
    for (std::size_t i = 0; i < 4; ++i) {
      if (fixed[static_cast<std::size_t>(point.z_dofs[i])] || point.shape[i] == 0.0) continue;
      change.u.emplace_back(point.z_dofs[i], point.shape[i]);
      change.z.emplace_back(&coupling_.dof_column(point.z_dofs[i]), point.shape[i]);
    }
    change.u.emplace_back(blocks_.offset(p), -1.0);
    change.z.emplace_back(&blocks_.head_column(p), -1.0);
    changes.push_back(std::move(change));
  }
  pieces_.clear();
  catenary_->active_pieces(pieces_);
  for (const StiffnessPiece& piece : pieces_)
    changes.push_back({*piece.u, stiffness_factor_ * piece.stiffness, {{&coupling_.piece_column(piece.id, *piece.u), 1.0}}});
  return changes;
}

void InteractionProblem::solve(const VectorX& r, VectorX& dx) const {
  solve_blocks(r, dx);
  coupling_.correct(active_changes(), dx);
}

}  // namespace ancat::simulation
