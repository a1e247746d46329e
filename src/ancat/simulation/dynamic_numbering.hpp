#pragma once
/// \file
/// The DOF numbering of the dynamic phase: the DOFs the solver moves first, in their order along the
/// track (so the iteration matrix and its envelope are those of the moving DOFs as before), then the
/// held ones (fixed, lateral under the planar reduction, made fixed ends). The moving catenary DOFs
/// are then one contiguous block of every vector of a run, and the integrator, the residual's
/// sweeps and the solve leave the held block alone: under the planar reduction it is a third of
/// the state (ADR 0006, seventh speed session). Every value of a run is the same bit for bit: each
/// sum runs over the same terms in the same order (element by element, or over the moving DOFs).

#include <vector>

#include "ancat/assembly/system.hpp"
#include "ancat/core/types.hpp"
#include "ancat/simulation/shaped_catenary.hpp"

namespace ancat::simulation {

/// Fixed DOFs, `also_held`, and under `planar` the lateral ones (y and y' of every node): the DOFs
/// an InteractionProblem holds.
std::vector<char> held_dofs(const assembly::System& system, bool planar, const std::vector<Index>& also_held);

/// The moving-first numbering: the new index of each DOF, the unheld ones first and the held ones
/// after them, each in their present order.
std::vector<Index> moving_first_numbering(const std::vector<char>& held);

/// The first of the held DOFs that end the numbering (held.size() when the last DOF is not held):
/// the sweeps of a run need not go past it.
Index held_tail_begin(const std::vector<char>& held);

/// `shaped` under the numbering `new_index` (DOF i becomes new_index[i]): the system rebuilt from
/// its mesh (the found lengths) on the renumbered map, the configuration permuted alike.
ShapedCatenary renumbered(const ShapedCatenary& shaped, const std::vector<Index>& new_index);

/// x under the numbering: entry i of x's first new_index.size() entries moves to new_index[i]; the
/// entries after them (a pantograph's, say) stay.
VectorX renumbered(const VectorX& x, const std::vector<Index>& new_index);

/// The inverse of renumbered(x, new_index) into `out` (resized): the entries back in the old numbering.
void numbered_back(const VectorX& x, const std::vector<Index>& new_index, VectorX& out);

}  // namespace ancat::simulation
