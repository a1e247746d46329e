#include "ancat/statics/shape_finding.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

namespace ancat::statics {

namespace {

using linalg::SparseMatrix;
using Triplet = Eigen::Triplet<double, int>;

double parameter_value(const assembly::System& system, const DesignUnknown& u) {
  const auto k = static_cast<std::size_t>(u.element);
  switch (u.kind) {
    case DesignUnknown::Kind::beam_length:
      return system.mesh().beams[k].element.unstrained_length();
    case DesignUnknown::Kind::cable_length:
      return system.mesh().cables[k].element.unstrained_length();
    case DesignUnknown::Kind::spring_reference:
      return system.mesh().ground_springs[k].spring.reference;
  }
  return 0.0;
}

void set_parameter(assembly::System& system, const DesignUnknown& u, double value) {
  switch (u.kind) {
    case DesignUnknown::Kind::beam_length:
      system.set_beam_length(u.element, value);
      break;
    case DesignUnknown::Kind::cable_length:
      system.set_cable_length(u.element, value);
      break;
    case DesignUnknown::Kind::spring_reference:
      system.set_ground_spring_reference(u.element, value);
      break;
  }
}

/// Scale of the dof conditions' rows, so that g (m) is commensurate with forces (N).
constexpr double kConditionScale = 1e6;  // N/m

class AugmentedProblem {
 public:
  AugmentedProblem(assembly::System& system, const ShapeProblem& problem)
      : system_(system), problem_(problem) {
    n_ = system.dof_count();
    m_ = static_cast<Index>(problem.unknowns.size());
  }
  Index size() const { return n_ + m_; }

  /// F = [R; scaled g] at z = [q; p] (the system must hold p).
  void residual(const VectorX& q, VectorX& out, double* force_norm, double* dof_norm, double* axial_norm) {
    VectorX r;
    system_.residual(q, 1.0, r);
    out.resize(size());
    out.head(n_) = r;
    double worst_dof = 0.0, worst_axial = 0.0;
    for (Index i = 0; i < m_; ++i) {
      const DesignCondition& c = problem_.conditions[static_cast<std::size_t>(i)];
      if (c.kind == DesignCondition::Kind::dof_value) {
        const double g = q(system_.dofs().dof(c.dof)) - c.target;
        worst_dof = std::max(worst_dof, std::abs(g));
        out(n_ + i) = kConditionScale * g;
      } else {
        const auto& beam = system_.mesh().beams[static_cast<std::size_t>(c.element)].element;
        const double g = beam.axial_force(system_.beam_coordinates(c.element, q), c.xi) - c.target;
        worst_axial = std::max(worst_axial, std::abs(g));
        out(n_ + i) = g;
      }
    }
    if (force_norm) *force_norm = infinity_norm(r);
    if (dof_norm) *dof_norm = worst_dof;
    if (axial_norm) *axial_norm = worst_axial;
  }

  /// Jacobian of F with respect to [q; p].
  void jacobian(const VectorX& q, SparseMatrix& out) {
    VectorX r;
    SparseMatrix tangent;
    system_.residual_and_tangent(q, 1.0, r, tangent);
    std::vector<Triplet> entries;
    entries.reserve(static_cast<std::size_t>(tangent.nonZeros()) + 16 * static_cast<std::size_t>(m_));
    for (Index col = 0; col < tangent.outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(tangent, col); it; ++it)
        entries.emplace_back(static_cast<int>(it.row()), static_cast<int>(col), it.value());
    const std::vector<char>& fixed = system_.fixed_mask();
    const Vec3 gravity = system_.mesh().gravity;
    auto add_column = [&](Index column, const Index* dofs, const auto& values) {
      for (int i = 0; i < values.size(); ++i)
        if (!fixed[static_cast<std::size_t>(dofs[i])])
          entries.emplace_back(static_cast<int>(dofs[i]), static_cast<int>(column), values(i));
    };
    for (Index k = 0; k < m_; ++k) {
      const DesignUnknown& u = problem_.unknowns[static_cast<std::size_t>(k)];
      const Index column = n_ + k;
      const auto e = static_cast<std::size_t>(u.element);
      if (u.kind == DesignUnknown::Kind::beam_length) {
        const auto& beam = system_.mesh().beams[e].element;
        const Index* dofs = system_.beam_dofs(u.element);
        const auto local = system_.beam_coordinates(u.element, q);
        add_column(
            column, dofs,
            beam.internal_force_length_derivative(local) - beam.gravity_force_length_derivative(gravity));
      } else if (u.kind == DesignUnknown::Kind::cable_length) {
        const auto& cable = system_.mesh().cables[e].element;
        const Index* dofs = system_.cable_dofs(u.element);
        const auto local = system_.cable_coordinates(u.element, q);
        add_column(
            column, dofs,
            cable.internal_force_length_derivative(local) - cable.gravity_force_length_derivative(gravity));
      } else {
        const Index dof = system_.ground_spring_dof(u.element);
        if (!fixed[static_cast<std::size_t>(dof)])
          entries.emplace_back(static_cast<int>(dof), static_cast<int>(column),
                               -system_.mesh().ground_springs[e].spring.stiffness);
      }
    }
    for (Index i = 0; i < m_; ++i) {
      const DesignCondition& c = problem_.conditions[static_cast<std::size_t>(i)];
      const int row = static_cast<int>(n_ + i);
      if (c.kind == DesignCondition::Kind::dof_value) {
        entries.emplace_back(row, static_cast<int>(system_.dofs().dof(c.dof)), kConditionScale);
        continue;
      }
      const auto& beam = system_.mesh().beams[static_cast<std::size_t>(c.element)].element;
      const Index* dofs = system_.beam_dofs(c.element);
      const auto local = system_.beam_coordinates(c.element, q);
      const auto gradient = beam.axial_force_gradient(local, c.xi);
      for (int j = 0; j < 12; ++j) entries.emplace_back(row, static_cast<int>(dofs[j]), gradient(j));
      for (Index k = 0; k < m_; ++k) {
        const DesignUnknown& u = problem_.unknowns[static_cast<std::size_t>(k)];
        if (u.kind == DesignUnknown::Kind::beam_length && u.element == c.element)
          entries.emplace_back(row, static_cast<int>(n_ + k),
                               beam.axial_force_length_derivative(local, c.xi));
      }
    }
    out.resize(size(), size());
    out.setFromTriplets(entries.begin(), entries.end());
    out.makeCompressed();
  }

 private:
  assembly::System& system_;
  const ShapeProblem& problem_;
  Index n_ = 0;
  Index m_ = 0;
};

}  // namespace

ShapeResult find_shape(assembly::System& system, const ShapeProblem& problem, const VectorX& q_guess,
                       const ShapeOptions& options) {
  ShapeResult result;
  result.q = q_guess;
  if (problem.unknowns.size() != problem.conditions.size()) {
    result.message = "shape problem has " + std::to_string(problem.unknowns.size()) + " unknowns but " +
                     std::to_string(problem.conditions.size()) + " conditions";
    return result;
  }
  AugmentedProblem augmented(system, problem);
  const Index n = system.dof_count();
  const auto m = static_cast<Index>(problem.unknowns.size());
  VectorX p(m);
  for (Index k = 0; k < m; ++k) p(k) = parameter_value(system, problem.unknowns[static_cast<std::size_t>(k)]);
  auto apply = [&](const VectorX& values) {
    for (Index k = 0; k < m; ++k)
      set_parameter(system, problem.unknowns[static_cast<std::size_t>(k)], values(k));
    system.refresh_loads();
  };

  // Round-off floor of the equilibrium residual (see NewtonOptions).
  {
    VectorX r;
    SparseMatrix tangent;
    system.residual_and_tangent(result.q, 1.0, r, tangent);
    result.force_tolerance =
        std::max(options.force_tolerance * options.reference_force,
                 1e-14 * tangent.diagonal().cwiseAbs().maxCoeff() * std::max(1.0, infinity_norm(result.q)));
  }

  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
  bool analyzed = false;
  SparseMatrix jacobian;
  VectorX f, f_trial, step;
  double force_norm = 0.0, dof_norm = 0.0, axial_norm = 0.0;
  augmented.residual(result.q, f, &force_norm, &dof_norm, &axial_norm);
  auto converged = [&] {
    return force_norm <= result.force_tolerance && dof_norm <= options.length_tolerance &&
           axial_norm <= result.force_tolerance;
  };
  for (int iteration = 1; !converged() && iteration <= options.max_iterations; ++iteration) {
    augmented.jacobian(result.q, jacobian);
    if (!analyzed) {
      lu.analyzePattern(jacobian);
      analyzed = true;
    }
    lu.factorize(jacobian);
    if (lu.info() != Eigen::Success) {
      result.message = "shape finding failed: singular augmented Jacobian at iteration " +
                       std::to_string(iteration) + " (a design condition that the unknowns cannot meet)";
      break;
    }
    step = lu.solve(-f);
    // Backtracking on ‖F‖₂ keeps the lengths positive and the iteration descending.
    const double norm = f.norm();
    double length = 1.0;
    VectorX q_trial, p_trial;
    bool any_valid = false;
    for (int cut = 0; cut < 8; ++cut, length *= 0.5) {
      q_trial = result.q + length * step.head(n);
      p_trial = p + length * step.tail(m);
      bool valid = true;
      for (Index k = 0; k < m; ++k)
        if (problem.unknowns[static_cast<std::size_t>(k)].kind != DesignUnknown::Kind::spring_reference &&
            !(p_trial(k) > 0.0))
          valid = false;
      if (!valid) continue;
      any_valid = true;
      apply(p_trial);
      augmented.residual(q_trial, f_trial, nullptr, nullptr, nullptr);
      if (std::isfinite(f_trial.norm()) && f_trial.norm() < norm) break;
    }
    if (!any_valid) {  // found by fuzzing (issue #15): an unstrained length of zero or less was applied
      apply(p);
      result.message = "shape finding failed at iteration " + std::to_string(iteration) +
                       ": every step shortens a wire element or dropper to an unstrained length of zero or less "
                       "(a design the wires cannot take: check the heights, system height, dropper positions and "
                       "pre-sag)";
      break;
    }
    result.q = q_trial;
    p = p_trial;
    apply(p);
    augmented.residual(result.q, f, &force_norm, &dof_norm, &axial_norm);
    result.iterations = iteration;
    result.history.push_back({iteration, force_norm, dof_norm, length});
    if (!std::isfinite(f.norm())) {
      result.message =
          "shape finding failed: residual is not finite at iteration " + std::to_string(iteration);
      break;
    }
  }
  result.force_residual = force_norm;
  result.condition_residual = dof_norm;
  result.force_condition_residual = axial_norm;
  result.unknowns.assign(p.data(), p.data() + p.size());
  result.converged = converged();
  if (result.converged)
    result.message = "converged in " + std::to_string(result.iterations) + " iterations";
  else if (result.message.empty())
    result.message = "shape finding did not converge in " + std::to_string(options.max_iterations) +
                     " iterations (force residual " + std::to_string(force_norm) + " N, condition residual " +
                     std::to_string(dof_norm) + " m)";
  return result;
}

}  // namespace ancat::statics
