#include "ancat/simulation/dynamic_numbering.hpp"

#include "ancat/core/error.hpp"

namespace ancat::simulation {

std::vector<char> held_dofs(const assembly::System& system, bool planar, const std::vector<Index>& also_held) {
  std::vector<char> held(system.fixed_mask().begin(), system.fixed_mask().end());
  for (Index dof : also_held) held[static_cast<std::size_t>(dof)] = 1;
  if (planar)
    for (Index node = 0; node < system.dofs().node_count(); ++node)
      for (int component : {1, 4})
        if (const Index dof = system.dofs().dof(node, component); dof >= 0) held[static_cast<std::size_t>(dof)] = 1;
  return held;
}

std::vector<Index> moving_first_numbering(const std::vector<char>& held) {
  std::vector<Index> new_index(held.size());
  Index next = 0;
  for (std::size_t i = 0; i < held.size(); ++i)
    if (!held[i]) new_index[i] = next++;
  for (std::size_t i = 0; i < held.size(); ++i)
    if (held[i]) new_index[i] = next++;
  return new_index;
}

Index held_tail_begin(const std::vector<char>& held) {
  std::size_t begin = held.size();
  while (begin > 0 && held[begin - 1]) --begin;
  return static_cast<Index>(begin);
}

VectorX renumbered(const VectorX& x, const std::vector<Index>& new_index) {
  ANCAT_ASSERT(x.size() >= static_cast<Index>(new_index.size()));
  VectorX out = x;
  for (std::size_t i = 0; i < new_index.size(); ++i) out(new_index[i]) = x(static_cast<Index>(i));
  return out;
}

void numbered_back(const VectorX& x, const std::vector<Index>& new_index, VectorX& out) {
  ANCAT_ASSERT(x.size() >= static_cast<Index>(new_index.size()));
  out.resize(x.size());
  for (std::size_t i = 0; i < new_index.size(); ++i) out(static_cast<Index>(i)) = x(new_index[i]);
  for (Index i = static_cast<Index>(new_index.size()); i < x.size(); ++i) out(i) = x(i);
}

ShapedCatenary renumbered(const ShapedCatenary& shaped, const std::vector<Index>& new_index) {
  statics::ShapeResult shape = shaped.shape;
  shape.q = renumbered(shaped.shape.q, new_index);
  return {shaped.catenary, shaped.system.renumbered(new_index),
          std::move(shape), shaped.report, shaped.wall_time_s};
}

}  // namespace ancat::simulation
