#include "ancat/damping/rayleigh.hpp"

namespace ancat::damping {

void RayleighDamping::assemble(const assembly::System& system, const VectorX& q_static,
                               linalg::SparseMatrix& C) const {
  linalg::SparseMatrix mass;
  system.mass_matrix(mass);
  system.combined_matrix(q_static, beta_, alpha_, C);  // β·K + α·M on the same pattern
  // combined_matrix puts 1 on fixed diagonals; damping has nothing there.
  const std::vector<char>& fixed = system.fixed_mask();
  for (Index col = 0; col < C.outerSize(); ++col)
    for (linalg::SparseMatrix::InnerIterator it(C, col); it; ++it)
      if (fixed[static_cast<std::size_t>(it.row())] || fixed[static_cast<std::size_t>(col)])
        it.valueRef() = 0.0;
}

DampingProfile RayleighDamping::profile() const {
  DampingProfile profile;
  profile.contact = profile.messenger = profile.stitch = WireProfile::constant(alpha_, beta_);
  return profile;
}

}  // namespace ancat::damping
