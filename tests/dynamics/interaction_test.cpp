// Dynamic interaction: energy conservation of the free catenary, the static start of a run,
// located contact events, and determinism.

#include <cmath>
#include <limits>
#include <tuple>

#include <gtest/gtest.h>

#include "ancat/damping/rayleigh.hpp"
#include "ancat/io/catenary_config.hpp"
#include "support/short_line.hpp"
#include "ancat/simulation/dynamic_numbering.hpp"
#include "ancat/simulation/interaction_problem.hpp"
#include "ancat/simulation/linear_droppers.hpp"
#include "ancat/simulation/interaction_run.hpp"
#include "ancat/statics/newton_solver.hpp"

namespace ancat {
namespace {

using testing::short_line;

TEST(Interaction, UndampedCatenaryWithoutContactConservesEnergy) {
  simulation::ShapedCatenary shaped = short_line();
  const assembly::System& system = shaped.system;
  const contact::ContactWire wire(system, shaped.catenary.contact_nodes, shaped.catenary.contact_beams);
  linalg::SparseMatrix no_damping;
  damping::RayleighDamping(0.0, 0.0).assemble(system, shaped.shape.q, no_damping);
  simulation::InteractionProblem problem(system, wire, {}, no_damping, 0.0);
  // Kick the contact wire of the middle span upward (0.2 m/s), as a passing pantograph would.
  dynamics::State state{0.0, shaped.shape.q, VectorX::Zero(system.dof_count()),
                        VectorX::Zero(system.dof_count())};
  for (Index node : shaped.catenary.contact_nodes) {
    const double x = system.mesh().nodes[static_cast<std::size_t>(node)].position.x();
    if (x > 80.0 && x < 100.0) state.v(system.dofs().dof(node, 2)) = 0.2;
  }
  problem.constrain(state.v);
  linalg::SparseMatrix mass;
  system.mass_matrix(mass);
  auto energy = [&](const dynamics::State& s) {
    return 0.5 * s.v.dot(mass * s.v) + system.potential_energy(s.q, 1.0);
  };
  const double e0 = energy(state);
  const double kinetic0 = 0.5 * state.v.dot(mass * state.v);
  dynamics::GeneralizedAlpha integrator(dynamics::AlphaParameters::newmark(), {1e-10, 25, 6});
  dynamics::State next;
  double worst = 0.0;
  for (int i = 0; i < 400; ++i) {
    ASSERT_TRUE(integrator.step(problem, state, 5e-4, next).converged) << "step " << i;
    state = next;
    worst = std::max(worst, std::abs(energy(state) - e0));
  }
  // Trapezoidal Newmark conserves energy up to the Newton tolerance and the slack droppers' kinks.
  EXPECT_LT(worst, 1e-3 * kinetic0) << "kinetic energy " << kinetic0 << " J";
}

simulation::RunSpec short_run(double static_force) {
  simulation::RunSpec run;
  run.speed_kmh = 250.0;
  pantograph::PantographSpec p = pantograph::en50318_2002();
  p.static_force_N = static_force;
  run.pantographs.push_back({p, 60.0});
  run.distance_m = 25.0;
  run.time_step_s = 5e-4;
  return run;
}

/// Mean and standard deviation of pantograph 0's force samples (N).
std::pair<double, double> force_mean_deviation(const simulation::RunResult& r) {
  double sum = 0.0, squares = 0.0;
  for (double f : r.force_N[0]) {
    sum += f;
    squares += f * f;
  }
  const double n = static_cast<double>(r.force_N[0].size());
  return {sum / n, std::sqrt(squares / n - (sum / n) * (sum / n))};
}

TEST(Interaction, AFailedStaticLiftEndsTheRunBeforeItsFirstStepNamingThePantographs) {
  // A force the static solve cannot take (1e12 N): the run ends before its first step with no
  // series (the CLI and Python write nothing then) and a message with each pantograph's force and
  // start.
  const simulation::RunResult r =
      simulation::run_interaction(short_line(), short_run(1e12));
  EXPECT_FALSE(r.completed);
  EXPECT_TRUE(r.t_s.empty());
  EXPECT_NE(r.message.find("static lift of the pantographs failed"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("(pantographs' uplift forces and start positions: 1e+12 N at 60 m)"), std::string::npos)
      << r.message;
}

TEST(Interaction, RunStartsInStaticContactAndIsDeterministic) {
  simulation::ShapedCatenary first = short_line();
  simulation::ShapedCatenary second = short_line();
  const simulation::RunResult a = simulation::run_interaction(first, short_run(120.0));
  const simulation::RunResult b = simulation::run_interaction(second, short_run(120.0));
  ASSERT_TRUE(a.completed) << a.message;
  EXPECT_NEAR(a.static_contact_force_N, 120.0, 1e-6);
  EXPECT_NEAR(a.t_s.back(), 25.0 / (250.0 / 3.6), 1e-12);
  EXPECT_EQ(a.force_N[0], b.force_N[0]);
  EXPECT_EQ(a.t_s, b.t_s);
  double sum = 0.0;
  for (double f : a.force_N[0]) sum += f;
  EXPECT_GT(sum / static_cast<double>(a.force_N[0].size()), 60.0);  // the pantograph keeps pushing
}

// The spring to ground unloaded where the head touches the unloaded wire (issue #16): at rest the
// contact force F, the wire's lift w at the start point (an independent static solve of the catenary
// under F) and the chain satisfy F·(1/k_s + Σ 1/k_i + 1/k_g) + w = U/k_g — the head's reference
// touches the unloaded wire — and the frame sits (U − F)/k_g above its unloaded reference.
TEST(Interaction, PreloadAtTheUnloadedWireBalancesTheFrameSpringAgainstTheWiresLift) {
  simulation::ShapedCatenary shaped = short_line();
  simulation::RunSpec run = short_run(120.0);
  run.distance_m = 2.0;
  const simulation::RunResult nominal = simulation::run_interaction(shaped, run);
  run.pantographs[0].preload = simulation::StaticReference::unloaded_wire;
  const simulation::RunResult unloaded = simulation::run_interaction(shaped, run);
  ASSERT_TRUE(nominal.completed && unloaded.completed) << unloaded.message;
  const pantograph::PantographSpec& p = run.pantographs[0].spec;
  const double U = p.uplift_force(run.speed_kmh), F = unloaded.static_contact_force_N;
  const double k_g = p.stiffness_N_per_m.back(), k_s = p.contact_stiffness_N_per_m, k_1 = p.stiffness_N_per_m[0];
  EXPECT_NEAR(nominal.static_contact_force_N, U, 1e-6);
  // The wire's static lift under F at the start point, solved here on its own.
  const assembly::System& system = shaped.system;
  const contact::ContactWire wire(system, shaped.catenary.contact_nodes, shaped.catenary.contact_beams);
  const contact::WirePoint point = wire.locate(60.0);
  VectorX load = VectorX::Zero(system.dof_count());
  for (std::size_t i = 0; i < 4; ++i) load(point.z_dofs[i]) += F * point.shape[i];
  const statics::StaticResult lifted = statics::solve_static(system, shaped.shape.q, {}, load);
  ASSERT_TRUE(lifted.converged);
  const double w = wire.height(point, lifted.q) - wire.height(point, shaped.shape.q);
  EXPECT_GT(w, 0.01);  // the EN 50318 line lifts by centimetres: the two conventions really differ
  EXPECT_NEAR(F * (1.0 / k_s + 1.0 / k_1 + 1.0 / k_g) + w, U / k_g, 1e-7 * U / k_g);
  EXPECT_LT(F, U - 0.5);
  // The frame carries U − F in its spring to ground; the head is F/k_s above the lifted wire's
  // height plus the frame spring's compression.
  EXPECT_NEAR(unloaded.pantograph_displacement_m[0][1].front(), (U - F) / k_g, 1e-9);
  EXPECT_NEAR(unloaded.pantograph_displacement_m[0][0].front(), (U - F) / k_g - F / k_1, 1e-9);
  // The run starts at rest: over the first steps the force changes as in the nominal run (the
  // pantograph leaving the support), not by a jump of its own.
  for (std::size_t i = 1; i < 5; ++i)
    EXPECT_NEAR(unloaded.force_N[0][i] - F, nominal.force_N[0][i] - U, 0.1) << i;
}

// run.messenger_end = "fixed" (a diagnostic): the messenger's tensioning device stays where the
// static state put it; with the constant-force device (default) it moves as the line lifts.
TEST(Interaction, FixedMessengerEndHoldsTheDeviceWhereTheDefaultLetsItMove) {
  simulation::ShapedCatenary shaped = short_line();
  const Index end = shaped.system.dofs().dof(shaped.catenary.messenger_nodes.back(), 0);
  const auto travel = [&](bool fixed) {
    simulation::RunSpec run = short_run(120.0);
    run.distance_m = 10.0;
    run.fixed_messenger_end = fixed;
    double first = 0.0, largest = 0.0;
    bool started = false;
    const simulation::RunResult result =
        simulation::run_interaction(shaped, run, {}, [&](const dynamics::State& s, const simulation::RunResult&) {
          if (!started) first = s.q(end);
          started = true;
          largest = std::max(largest, std::abs(s.q(end) - first));
        });
    EXPECT_TRUE(result.completed) << result.message;
    return largest;
  };
  EXPECT_GT(travel(false), 1e-6);  // m: the device follows the line
  EXPECT_EQ(travel(true), 0.0);
}

TEST(Interaction, ContactLossesAreLocatedWithinTolerance) {
  simulation::ShapedCatenary shaped = short_line();
  const simulation::RunResult r = simulation::run_interaction(shaped, short_run(25.0));
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_GE(r.events.size(), 2u) << "a 25 N uplift at 250 km/h should lose contact";
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    EXPECT_LT(r.events[i].penetration_m, 1e-6);
    EXPECT_EQ(r.events[i].separation, i % 2 == 0) << "events must alternate, starting with a separation";
    if (i > 0) {
      EXPECT_GT(r.events[i].t_s, r.events[i - 1].t_s);
    }
  }
  // While separated the recorded force is zero.
  for (std::size_t k = 0; k < r.t_s.size(); ++k)
    if (r.t_s[k] > r.events[0].t_s + 1e-9 && r.t_s[k] < r.events[1].t_s - 1e-9) {
      EXPECT_EQ(r.force_N[0][k], 0.0);
    }
}

}  // namespace
}  // namespace ancat

namespace ancat {
namespace {

TEST(Interaction, LinearisedFormulationAgreesWithNonlinear) {
  // EN 50318 pantograph at 300 km/h over the middle span of the 3-span line.
  std::vector<double> mean, deviation;
  for (simulation::Formulation formulation :
       {simulation::Formulation::nonlinear, simulation::Formulation::linearised}) {
    simulation::ShapedCatenary shaped = short_line();
    simulation::RunSpec run = short_run(120.0);
    run.speed_kmh = 300.0;
    run.distance_m = 60.0;
    run.formulation = formulation;
    const simulation::RunResult r = simulation::run_interaction(shaped, run);
    ASSERT_TRUE(r.completed) << r.message;
    const auto [m, d] = force_mean_deviation(r);
    mean.push_back(m);
    deviation.push_back(d);
  }
  EXPECT_NEAR(mean[1], mean[0], 0.01 * mean[0]);
  EXPECT_NEAR(deviation[1], deviation[0], 0.01 * deviation[0]);
  EXPECT_GT(deviation[0], 5.0);  // a real dynamic response, not a static one
}

}  // namespace
}  // namespace ancat

namespace ancat {
namespace {

TEST(Interaction, PlanarReductionIsExactWithoutStagger) {
  // The 3-span EN 50318 line has no stagger: holding the lateral DOFs changes nothing.
  for (simulation::Formulation formulation :
       {simulation::Formulation::linearised, simulation::Formulation::nonlinear}) {
    std::vector<std::vector<double>> forces;
    for (bool planar : {false, true}) {
      simulation::ShapedCatenary shaped = short_line();
      simulation::RunSpec run = short_run(120.0);
      run.distance_m = 15.0;
      run.formulation = formulation;
      run.planar = planar;
      const simulation::RunResult r = simulation::run_interaction(shaped, run);
      ASSERT_TRUE(r.completed) << r.message;
      forces.push_back(r.force_N[0]);
    }
    ASSERT_EQ(forces[0].size(), forces[1].size());
    double worst = 0.0;
    for (std::size_t k = 0; k < forces[0].size(); ++k)
      worst = std::max(worst, std::abs(forces[0][k] - forces[1][k]));
    EXPECT_LT(worst, 1e-6) << (formulation == simulation::Formulation::linearised ? "linearised"
                                                                                  : "nonlinear");
  }
}

TEST(Interaction, LoweredPantographLeavesTheWireForGood) {
  // Lowered at 70 m (250 km/h): the uplift force reverses over 0.2 s (13.9 m), the head separates
  // once (a located event) and never returns; the force is zero from then on, and the contact
  // force before 70 m is the unlowered run's.
  for (simulation::Formulation formulation :
       {simulation::Formulation::linearised, simulation::Formulation::nonlinear}) {
    std::vector<simulation::RunResult> runs;
    for (bool lowered : {false, true}) {
      simulation::ShapedCatenary shaped = short_line();
      simulation::RunSpec run = short_run(120.0);
      run.formulation = formulation;
      if (lowered) run.pantographs[0].lower_at_m = 70.0;
      runs.push_back(simulation::run_interaction(shaped, run));
      ASSERT_TRUE(runs.back().completed) << runs.back().message;
    }
    const simulation::RunResult& r = runs[1];
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_TRUE(r.events[0].separation);
    EXPECT_GT(r.events[0].x_m, 70.0);
    EXPECT_LT(r.events[0].x_m, 70.0 + 250.0 / 3.6 * simulation::kLoweringTime_s);
    for (std::size_t k = 0; k < r.force_N[0].size(); ++k) {
      if (r.x_m[0][k] > r.events[0].x_m + 1e-9) {
        EXPECT_EQ(r.force_N[0][k], 0.0) << "x " << r.x_m[0][k];
      }
      if (r.x_m[0][k] <= 70.0) {
        EXPECT_EQ(r.force_N[0][k], runs[0].force_N[0][k]) << "x " << r.x_m[0][k];
      }
    }
    std::size_t separated = 0;
    while (r.x_m[0][separated] < r.events[0].x_m) ++separated;
    EXPECT_LT(r.head_z_m[0].back(), r.head_z_m[0][separated] - 1e-3);  // the head is dropping
  }
}

/// The short line without pantographs, its contact wire and Rayleigh damping, and a hard upward
/// kick (2 m/s) of the middle span's contact wire that slackens droppers.
struct KickedLine {
  KickedLine() = default;
  KickedLine(const KickedLine&) = delete;  // `system` refers to this object's own `shaped`
  KickedLine& operator=(const KickedLine&) = delete;
  simulation::ShapedCatenary shaped = short_line();
  const assembly::System& system = shaped.system;
  const contact::ContactWire wire{system, shaped.catenary.contact_nodes, shaped.catenary.contact_beams};
  linalg::SparseMatrix damping = [this] {
    linalg::SparseMatrix c;
    damping::RayleighDamping(0.0125, 1e-4).assemble(system, shaped.shape.q, c);
    return c;
  }();
  /// The kicked state at rest in the shape (constrained by `problem`).
  dynamics::State kicked(const simulation::InteractionProblem& problem) const {
    dynamics::State state{0.0, shaped.shape.q, VectorX::Zero(system.dof_count()), VectorX::Zero(system.dof_count())};
    for (Index node : shaped.catenary.contact_nodes) {
      const double x = system.mesh().nodes[static_cast<std::size_t>(node)].position.x();
      if (x > 70.0 && x < 110.0) state.v(system.dofs().dof(node, 2)) = 2.0;
    }
    problem.constrain(state.v);
    return state;
  }
};

TEST(Interaction, LinearisedStepSolvesTheStepEquationInOneSolve) {
  // A hard upward kick of the middle span slackens droppers; every step must still satisfy the
  // step equation after its single correction, through the slack set changing step by step.
  const KickedLine line;
  const auto& [shaped, system, wire, damping] = std::tie(line.shaped, line.system, line.wire, line.damping);
  simulation::InteractionProblem problem(system, wire, {}, damping, 0.0, simulation::Formulation::linearised,
                                         shaped.shape.q);
  dynamics::State state = line.kicked(problem);
  const dynamics::AlphaParameters scheme = dynamics::AlphaParameters::hht(-0.05);
  dynamics::GeneralizedAlpha integrator(scheme);
  dynamics::State next;
  VectorX residual, force;
  int one_solve_steps = 0, most_slack = 0;
  for (int i = 0; i < 200; ++i) {
    const dynamics::StepReport report = integrator.step(problem, state, 5e-4, next);
    ASSERT_TRUE(report.converged) << "step " << i;
    one_solve_steps += report.iterations == 1 ? 1 : 0;
    ASSERT_TRUE(problem.step_residual(state, next, scheme.alpha_m, scheme.alpha_f, residual));
    problem.force(next.t, next.q, force);
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-6 * force.cwiseAbs().maxCoeff() + 1e-6) << "step " << i;
    simulation::LinearDroppers droppers(system, shaped.shape.q);
    int slack = 0;
    for (std::size_t d = 0; d < droppers.size(); ++d) slack += droppers.slack(d, next.q) ? 1 : 0;
    most_slack = std::max(most_slack, slack);
    state = next;
  }
  EXPECT_GT(most_slack, 2);         // the case exercises the slack corrections
  EXPECT_GT(one_solve_steps, 150);  // most steps need one solve
}

TEST(Interaction, SolveIgnoresTheHeldRowsOfTheResidualAndLeavesThemZero) {
  // What lets the integrator skip constraining the residual and the correction: the planar,
  // linearised problem with slack droppers (Woodbury pieces) and the nonlinear one, held and fixed
  // rows of r filled with garbage, give the same correction bit for bit, zero on those rows.
  const KickedLine line;
  const auto& [shaped, system, wire, damping] = std::tie(line.shaped, line.system, line.wire, line.damping);
  for (const auto formulation : {simulation::Formulation::linearised, simulation::Formulation::nonlinear}) {
    simulation::InteractionProblem problem(system, wire, {}, damping, 0.0, formulation, shaped.shape.q, true,
                                           shaped.shape.q);
    ASSERT_TRUE(problem.solve_keeps_constraints());
    dynamics::State state = line.kicked(problem);
    dynamics::GeneralizedAlpha integrator(dynamics::AlphaParameters::hht(-0.05));
    dynamics::State next;
    for (int i = 0; i < 40; ++i) {  // droppers go slack: the linearised solve carries pieces
      ASSERT_TRUE(integrator.step(problem, state, 5e-4, next).converged);
      state = next;
    }
    const simulation::LinearDroppers droppers(system, shaped.shape.q);
    int slack = 0;
    for (std::size_t d = 0; d < droppers.size(); ++d) slack += droppers.slack(d, state.q) ? 1 : 0;
    ASSERT_GT(slack, 0);  // the Woodbury pieces are in the linearised solve below
    const double h = 5e-4, beta = 0.25 * 1.05 * 1.05, gamma = 0.55;
    ASSERT_TRUE(problem.factorize(state.t, state.q, 0.95, 0.95 * gamma / (beta * h), 1.0 / (beta * h * h)));
    const VectorX r = VectorX::Random(system.dof_count());
    VectorX clean = r, garbage = r, ones = VectorX::Zero(system.dof_count());
    problem.constrain(clean);
    ones.setOnes();
    problem.constrain(ones);  // 1 on free rows, 0 on held and fixed ones
    int held = 0;
    for (Index i = 0; i < system.dof_count(); ++i)
      if (ones(i) == 0.0) {
        garbage(i) = 1e3 * (1.0 + static_cast<double>(i));
        ++held;
      }
    ASSERT_GT(held, system.dof_count() / 4);  // the planar reduction holds the lateral DOFs
    VectorX from_clean, from_garbage;
    problem.solve(clean, from_clean);
    problem.solve(garbage, from_garbage);
    for (Index i = 0; i < system.dof_count(); ++i) {
      ASSERT_EQ(from_garbage(i), from_clean(i)) << "row " << i;
      if (ones(i) == 0.0) {
        ASSERT_EQ(from_garbage(i), 0.0) << "held row " << i;
      }
    }
  }
}

TEST(Interaction, MovingFirstNumberingStepsBitwiseAsTheShapeFindingOne) {
  // The dynamic phase renumbers the moving DOFs first (dynamic_numbering.hpp): the integrator, the
  // residual and the solve then leave the held block alone. A kicked planar line with a pantograph in
  // contact (its Woodbury columns) and slack droppers (their pieces) must step bit for bit as in the
  // shape finding's numbering, linearised and nonlinear.
  const KickedLine line;
  const auto& [shaped, system, wire, damping] = std::tie(line.shaped, line.system, line.wire, line.damping);
  const std::vector<Index> new_index = simulation::moving_first_numbering(simulation::held_dofs(system, true, {}));
  const simulation::ShapedCatenary moved = simulation::renumbered(shaped, new_index);
  const contact::ContactWire moved_wire(moved.system, moved.catenary.contact_nodes, moved.catenary.contact_beams);
  linalg::SparseMatrix moved_damping;
  damping::RayleighDamping(0.0125, 1e-4).assemble(moved.system, moved.shape.q, moved_damping);
  const auto pantograph_at = [](const contact::ContactWire& w, const VectorX& q) {
    simulation::PantographOnTrack p{pantograph::en50318_2002(), 60.0, 120.0};
    p.reference_z_m = w.height(w.locate(p.start_x_m), q) + 0.5 * p.uplift_force_N / p.spec.contact_stiffness_N_per_m;
    return std::vector<simulation::PantographOnTrack>{p};
  };
  const Index n = system.dof_count();
  // The lateral DOFs held at a stagger of ±0.01 m (not the shape's y = 0), so that the held block is
  // not zero: the integrator must carry its values.
  VectorX held_state = shaped.shape.q;
  for (Index node = 0; node < system.dofs().node_count(); ++node)
    if (const Index dof = system.dofs().dof(node, 1); dof >= 0 && !system.fixed_mask()[static_cast<std::size_t>(dof)])
      held_state(dof) = 0.01 * std::sin(system.mesh().nodes[static_cast<std::size_t>(node)].position.x() / 30.0);
  const VectorX moved_held_state = simulation::renumbered(held_state, new_index);
  // HHT-α (αm = 0) and generalized-α (αm ≠ 0: the blended accelerations), double and mixed precision.
  struct Case {
    simulation::Formulation formulation;
    simulation::Precision precision;
    dynamics::AlphaParameters scheme;
  };
  using F = simulation::Formulation;
  using P = simulation::Precision;
  for (const Case& c : {Case{F::linearised, P::double_precision, dynamics::AlphaParameters::hht(-0.05)},
                        Case{F::linearised, P::mixed, dynamics::AlphaParameters::generalized_alpha(0.8)},
                        Case{F::nonlinear, P::double_precision, dynamics::AlphaParameters::hht(-0.05)}}) {
    const F formulation = c.formulation;
    simulation::InteractionProblem original(system, wire, pantograph_at(wire, shaped.shape.q), damping, 60.0,
                                            formulation, shaped.shape.q, true, held_state, c.precision);
    simulation::InteractionProblem renumbered(moved.system, moved_wire, pantograph_at(moved_wire, moved.shape.q),
                                              moved_damping, 60.0, formulation, moved.shape.q, true, moved_held_state,
                                              c.precision);
    const auto [begin, end] = renumbered.held_block();
    EXPECT_EQ(begin, renumbered.moving_size());
    EXPECT_EQ(end, n);
    EXPECT_GT(end - begin, n / 4);                                  // the lateral DOFs: a third
    EXPECT_LT(original.held_block().second - original.held_block().first, n / 100);  // interleaved: the tail only
    const Index size = original.size();
    dynamics::State a = line.kicked(original);
    for (Index i = 0; i < n; ++i)
      if (new_index[static_cast<std::size_t>(i)] >= begin) a.q(i) = held_state(i);
    a.q.conservativeResize(size);
    a.v.conservativeResize(size);
    a.a.conservativeResize(size);
    a.q.tail(size - n).setZero();
    a.v.tail(size - n).setZero();
    a.a.tail(size - n).setZero();
    dynamics::State b{0.0, simulation::renumbered(a.q, new_index), simulation::renumbered(a.v, new_index),
                      simulation::renumbered(a.a, new_index)};
    dynamics::GeneralizedAlpha first(c.scheme), second(c.scheme);
    dynamics::State next_a, next_b;
    VectorX back;
    const int steps = formulation == simulation::Formulation::linearised ? 60 : 8;
    bool contact = false;
    for (int i = 0; i < steps; ++i) {
      ASSERT_TRUE(first.step(original, a, 5e-4, next_a).converged) << "step " << i;
      ASSERT_TRUE(second.step(renumbered, b, 5e-4, next_b).converged) << "step " << i;
      std::swap(a, next_a);
      std::swap(b, next_b);
      for (const VectorX* x : {&b.q, &b.v, &b.a}) {
        simulation::numbered_back(*x, new_index, back);
        const VectorX& expected = x == &b.q ? a.q : x == &b.v ? a.v : a.a;
        for (Index k = 0; k < size; ++k) ASSERT_EQ(back(k), expected(k)) << "step " << i << ", unknown " << k;
      }
      contact = contact || original.contact_force(0, a.t, a.q) > 0.0;
    }
    EXPECT_TRUE(contact);
    double stagger = 0.0;  // the held lateral values, carried (the fixed DOFs' are positions anyway)
    for (Index node = 0; node < moved.system.dofs().node_count(); ++node)
      if (const Index dof = moved.system.dofs().dof(node, 1); dof >= 0 && !moved.system.fixed_mask()[static_cast<std::size_t>(dof)])
        stagger = std::max(stagger, std::abs(b.q(dof)));
    EXPECT_GT(stagger, 0.005);
    if (formulation == simulation::Formulation::linearised) {
      const simulation::LinearDroppers droppers(system, shaped.shape.q);
      int slack = 0;
      for (std::size_t d = 0; d < droppers.size(); ++d) slack += droppers.slack(d, a.q) ? 1 : 0;
      EXPECT_GT(slack, 0);  // the pieces' columns were in the solves
    }
  }
}

}  // namespace
}  // namespace ancat

#include "ancat/damping/spatial_damping.hpp"

namespace ancat {
namespace {

TEST(SpatialDamping, FlatProfileIsConstantRayleigh) {
  simulation::ShapedCatenary shaped = short_line();
  std::vector<double> supports{0.0, 60.0, 120.0, 180.0};
  damping::DampingProfile flat;
  flat.contact = flat.messenger = flat.stitch = damping::WireProfile::constant(0.02, 1.5e-4);
  linalg::SparseMatrix spatial, rayleigh;
  damping::SpatialDamping(flat, supports).assemble(shaped.system, shaped.shape.q, spatial);
  damping::RayleighDamping(0.02, 1.5e-4).assemble(shaped.system, shaped.shape.q, rayleigh);
  const double scale = rayleigh.coeffs().cwiseAbs().maxCoeff();
  const linalg::SparseMatrix difference = spatial - rayleigh;
  EXPECT_LT(difference.coeffs().cwiseAbs().maxCoeff(), 1e-12 * scale);
}

TEST(SpatialDamping, VaryingProfileRunsWithTheGeneralSolverAndItsSymmetricPartIsClose) {
  // α, β rising from the supports to mid-span: C is not symmetric; the run must complete, and the
  // symmetric part (C + Cᵀ)/2 must give nearly the same force (they differ by the skew part only).
  const damping::DampingProfile profile = damping::fit_profile({{damping::Wire::contact, 0.0, 0.01, 5e-5},
                                                                {damping::Wire::contact, 0.5, 0.05, 3e-4},
                                                                {damping::Wire::messenger, 0.0, 0.01, 5e-5},
                                                                {damping::Wire::messenger, 0.5, 0.04, 2e-4}},
                                                               1.0);
  std::vector<double> deviation;
  for (bool symmetric : {false, true}) {
    simulation::ShapedCatenary shaped = short_line();
    simulation::RunSpec run = short_run(120.0);
    run.distance_m = 40.0;
    run.formulation = simulation::Formulation::linearised;
    run.damping = std::make_shared<damping::SpatialDamping>(
        profile, std::vector<double>{0.0, 60.0, 120.0, 180.0}, symmetric);
    const simulation::RunResult r = simulation::run_interaction(shaped, run);
    ASSERT_TRUE(r.completed) << r.message;
    deviation.push_back(force_mean_deviation(r).second);
  }
  EXPECT_GT(deviation[0], 5.0);
  EXPECT_NEAR(deviation[1], deviation[0], 0.03 * deviation[0]);
}

}  // namespace
}  // namespace ancat
