// The iteration matrix of InteractionProblem: factorisation, the block solve and the rank-one
// changes (contact springs, slack droppers) by the Woodbury identity.

#include <algorithm>

#include "ancat/simulation/interaction_problem.hpp"

namespace ancat::simulation {

bool InteractionProblem::factorize(double /*t*/, const VectorX& q, double c_K, double c_C, double c_M) {
  catenary_->stiffness_and_mass(q, c_K, c_M, stiffness_and_mass_);
  // A batch member uses the shared factor when this is its step, its own otherwise (events).
  const bool shared = member_ && catenary_->piecewise_linear() &&
                      member_->shared().adopt(system_.pattern(), held_, catenary_->symmetric(), stiffness_and_mass_,
                                              catenary_->damping(), c_K, c_C, c_M, factor_precision_);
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

namespace {
/// Zeroes dx where a solve does not write it: the held tail where the moving DOFs come first (the
/// solve writes every entry before it and the pantograph blocks theirs), else all of it.
void clear_unwritten(VectorX& dx, Index size, Index moving, Index catenary, bool moving_first) {
  if (dx.size() == size && moving_first)
    dx.segment(moving, catenary - moving).setZero();
  else
    dx.setZero(size);
}
}  // namespace

void InteractionProblem::solve_blocks(const VectorX& r, VectorX& dx) const {
  clear_unwritten(dx, size_, matrix_.moving_size(), catenary_size_, matrix_.moving_first());
  if (member_ && member_->active())
    member_->shared().solve(r, dx);
  else
    matrix_.solve(r, dx);
  blocks_.solve(r, dx);
}

void InteractionProblem::solve_blocks_many(const std::vector<const VectorX*>& r,
                                           const std::vector<VectorX*>& dx) const {
  for (VectorX* x : dx) clear_unwritten(*x, size_, matrix_.moving_size(), catenary_size_, matrix_.moving_first());
  if (member_ && member_->active())
    member_->shared().solve_many_now(r, dx, block_);
  else
    matrix_.solve_many(r, dx, block_);
  for (std::size_t i = 0; i < r.size(); ++i) blocks_.solve(*r[i], *dx[i]);
}

bool InteractionProblem::solve_local(const std::vector<std::pair<Index, double>>& b,
                                     linalg::WindowedVector& column) const {
  // The pantograph blocks are apart from the catenary's in A₀: a catenary b has no part there.
  for (const auto& entry : b)
    if (entry.first >= catenary_size_) return false;
  if (member_ && member_->active()) return member_->shared().solve_local_now(b, column);
  return matrix_.solve_local(b, column);
}

void InteractionProblem::prefetch_columns(std::size_t p) const {
  // The wire's z DOFs at the contact point and just ahead of it (the train moves in +x): their
  // columns in one block solve instead of one solve each as the pantograph reaches them.
  constexpr double ahead_m = 1.0, spacing_m = 0.05;
  constexpr std::size_t most = 8;
  const std::vector<char>& fixed = system_.fixed_mask();
  std::vector<Index> dofs;
  for (double s = 0.0; s <= ahead_m && dofs.size() < most; s += spacing_m) {
    const contact::WirePoint point = wire_.locate(contact_x_[p] + s);
    for (std::size_t i = 0; i < 4; ++i) {
      const Index dof = point.z_dofs[i];
      if (!fixed[static_cast<std::size_t>(dof)] && !coupling_.has_dof_column(dof) &&
          std::find(dofs.begin(), dofs.end(), dof) == dofs.end())
        dofs.push_back(dof);
    }
  }
  if (dofs.size() > most) dofs.resize(most);
  coupling_.prefetch(dofs);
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
    for (std::size_t i = 0; i < 4; ++i)
      if (!fixed[static_cast<std::size_t>(point.z_dofs[i])] && point.shape[i] != 0.0 &&
          !coupling_.has_dof_column(point.z_dofs[i])) {
        prefetch_columns(p);
        break;
      }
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
