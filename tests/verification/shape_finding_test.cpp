// Shape finding of the two example lines against the design conditions, equilibrium, the weight
// balance, and the funicular (simply supported cable) sag of the messenger wire.

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "ancat/io/catenary_config.hpp"
#include "ancat/simulation/shaped_catenary.hpp"
#include "ancat/statics/newton_solver.hpp"

namespace ancat {
namespace {

io::CatenaryCase load_example(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return io::read_catenary_case(
      io::ConfigDocument::load(std::string(ANCAT_SOURCE_DIR) + "/examples/" + name, overrides));
}

class ExampleShape : public ::testing::TestWithParam<const char*> {};

TEST_P(ExampleShape, MeetsDesignConditionsAndEquilibrium) {
  const io::CatenaryCase input = load_example(GetParam());
  simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
  ASSERT_TRUE(shaped.shape.converged) << shaped.shape.message;
  const statics::CatenaryShapeReport& r = shaped.report;
  EXPECT_LT(r.max_height_error_m, 1e-4);
  EXPECT_LT(r.max_messenger_height_error_m, 1e-4);
  EXPECT_LT(r.max_tension_error_rel, 1e-3);
  EXPECT_LT(shaped.shape.force_residual, 1e-6 * input.shape.reference_force);
  // Dropper forces plus steady-arm reactions carry the contact wire and its clamps.
  EXPECT_NEAR(r.contact_support_N, r.contact_weight_N, 0.005 * r.contact_weight_N);
  // Droppers are vertical in the x–z plane, so the horizontal force is the device tension throughout.
  EXPECT_NEAR(r.horizontal_tension_min_N, input.spec.contact.tension_N, 1e-6 * input.spec.contact.tension_N);
  EXPECT_NEAR(r.horizontal_tension_max_N, input.spec.contact.tension_N, 1e-6 * input.spec.contact.tension_N);
  for (const statics::DropperResult& d : r.droppers)
    EXPECT_GT(d.force_N, 0.0) << "slack dropper at " << d.x_m;

  // Plain equilibrium with the found lengths frozen reproduces the configuration.
  const statics::StaticResult frozen = statics::solve_static(shaped.system, shaped.shape.q);
  ASSERT_TRUE(frozen.converged) << frozen.message;
  double largest_move = 0.0;
  for (Index node = 0; node < shaped.system.dofs().node_count(); ++node)
    for (int c = 0; c < 3; ++c) {
      const Index dof = shaped.system.dofs().dof(node, c);
      largest_move = std::max(largest_move, std::abs(frozen.q(dof) - shaped.shape.q(dof)));
    }
  EXPECT_LT(largest_move, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleShape,
                         ::testing::Values("en50318-2002.toml", "gardermoen-s25.toml"));

TEST(ShapeFinding, MessengerSagIsTheFunicularOfItsLoads) {
  // Mid-span sag of the messenger below its chord = M(L/2)/H, M the simply-supported moment of the
  // vertical loads it carries (own weight, dropper pulls, upper dropper halves and clamps). The
  // cable formula ignores bending: with the example's EI = 131.7 N·m² the support moments lift
  // mid-span by 4 mm (0.6 %), so the messenger's EI is made negligible here.
  const io::CatenaryCase input =
      load_example("en50318-2002.toml", {"wires.messenger.bending_stiffness_Nm2=0.01"});
  const simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
  ASSERT_TRUE(shaped.shape.converged);
  const std::size_t span = 5;
  const double x0 = input.spec.support_x(span), length = input.spec.spans[span].length_m;
  const double g = standard_gravity;
  const auto& dp = input.spec.droppers;
  double moment = input.spec.messenger.mass_per_length_kg_per_m * g * length * length / 8.0;
  for (const statics::DropperResult& d : shaped.report.droppers) {
    if (d.span != span) continue;
    const double a = d.x_m - x0;
    const double load =
        d.force_N +
        (0.5 * dp.mass_per_length_kg_per_m * d.unstrained_length_m + dp.messenger_clamp_mass_kg) * g;
    moment += 0.5 * load * std::min(a, length - a);  // P at a: moment P·min(a, L − a)/2 at L/2
  }
  const double expected = moment / input.spec.messenger.tension_N;
  EXPECT_NEAR(shaped.report.spans[span].messenger_midspan_sag_m, expected, 0.005 * expected);
}

// Between two attachment points (droppers, steady arms) the contact wire sags under its own weight
// as a tensioned beam: EI·w'''' − T·w'' = −w with zero slope at both ends (the neighbouring
// intervals pull alike) gives the mid-interval sag wL²/(8T)·(1 − (4ℓ/L)·tanh(L/4ℓ)), ℓ = √(EI/T) —
// the taut string's wL²/(8T) less the bending boundary layers at the clamps (6 % at ℓ = 0.1 m,
// L = 6.5 m): 3.3 mm in the EN 50318 case. With contact_wire_weight = "at_attachments" the wire runs
// straight between them and the droppers carry the same forces within 1 % (issue #16).
TEST(ShapeFinding, ContactWireSagsAsATensionedBeamBetweenAttachmentsUnlessItsWeightIsLumpedThere) {
  const std::vector<std::string> short_line{"layout.span_count=3"};
  std::vector<std::string> lumped = short_line;
  lumped.push_back("contact_wire_weight=at_attachments");
  const io::CatenaryCase along = load_example("en50318-2002.toml", short_line);
  const io::CatenaryCase at = load_example("en50318-2002.toml", lumped);
  const simulation::ShapedCatenary a = simulation::shape_catenary(along.spec, along.shape);
  const simulation::ShapedCatenary b = simulation::shape_catenary(at.spec, at.shape);
  ASSERT_TRUE(a.shape.converged && b.shape.converged);
  // Largest sag below the chord between consecutive attachment points of span 1, with the chord length.
  const auto sags = [](const simulation::ShapedCatenary& s) {
    std::vector<Index> attached;
    for (const mesh::DropperInMesh& d : s.catenary.droppers) attached.push_back(d.lower_node);
    for (const mesh::SupportInMesh& support : s.catenary.supports) attached.push_back(support.registration_node);
    std::vector<std::pair<double, double>> out;  // (spacing, sag)
    std::size_t last = 0;
    const auto& nodes = s.catenary.contact_nodes;
    const auto z = [&](std::size_t i) { return s.shape.q(s.system.dofs().dof(nodes[i], 2)); };
    const auto x = [&](std::size_t i) { return s.system.mesh().nodes[static_cast<std::size_t>(nodes[i])].position.x(); };
    for (std::size_t i = 1; i < nodes.size(); ++i) {
      if (std::find(attached.begin(), attached.end(), nodes[i]) == attached.end()) continue;
      if (x(last) >= 60.0 - 1e-9 && x(i) <= 120.0 + 1e-9) {
        double sag = 0.0;
        for (std::size_t k = last + 1; k < i; ++k) {
          const double chord = z(last) + (z(i) - z(last)) * (x(k) - x(last)) / (x(i) - x(last));
          sag = std::max(sag, chord - z(k));
        }
        out.emplace_back(x(i) - x(last), sag);
      }
      last = i;
    }
    return out;
  };
  const double w = along.spec.contact.mass_per_length_kg_per_m * standard_gravity, T = along.spec.contact.tension_N;
  const double ell = std::sqrt(along.spec.contact.bending_stiffness_Nm2 / T);
  const auto sagging = sags(a), straight = sags(b);
  ASSERT_EQ(sagging.size(), 10u);  // 9 droppers: 10 intervals
  for (std::size_t k = 0; k < sagging.size(); ++k) {
    const double L = sagging[k].first;
    const double expected = w * L * L / (8.0 * T) * (1.0 - 4.0 * ell / L * std::tanh(L / (4.0 * ell)));
    EXPECT_NEAR(sagging[k].second, expected, 0.01 * expected) << "interval " << k << ", " << sagging[k].first << " m";
    EXPECT_LT(straight[k].second, 0.01 * expected) << "interval " << k;
  }
  ASSERT_EQ(a.report.droppers.size(), b.report.droppers.size());
  for (std::size_t d = 0; d < a.report.droppers.size(); ++d)
    EXPECT_NEAR(b.report.droppers[d].force_N, a.report.droppers[d].force_N, 0.01 * a.report.droppers[d].force_N)
        << "dropper at " << a.report.droppers[d].x_m;
  EXPECT_NEAR(b.report.contact_support_N, b.report.contact_weight_N, 0.005 * b.report.contact_weight_N);
}

}  // namespace
}  // namespace ancat

#include "ancat/statics/elasticity.hpp"

namespace ancat {
namespace {

TEST(Elasticity, SymmetricSpanGivesSymmetricCurveStiffestAtTheSupports) {
  const io::CatenaryCase input = load_example("en50318-2002.toml", {"layout.span_count=3"});
  simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
  ASSERT_TRUE(shaped.shape.converged);
  statics::ElasticityOptions options;
  options.step_m = 5.0;
  const statics::ElasticityResult curve =
      statics::elasticity_curve(shaped.system, shaped.catenary, shaped.shape.q, 60.0, 120.0, options);
  ASSERT_TRUE(curve.converged) << curve.message;
  ASSERT_EQ(curve.points.size(), 13u);
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    const double a = curve.points[i].elasticity_mm_per_N;
    const double b = curve.points[curve.points.size() - 1 - i].elasticity_mm_per_N;
    EXPECT_NEAR(a, b, 0.01 * a) << "x = " << curve.points[i].x_m;
    EXPECT_GT(a, 0.0);
  }
  EXPECT_DOUBLE_EQ(curve.min_mm_per_N, curve.points.front().elasticity_mm_per_N);
  EXPECT_GT(curve.points[6].elasticity_mm_per_N, curve.points[0].elasticity_mm_per_N);
  EXPECT_NEAR(curve.uniformity,
              (curve.max_mm_per_N - curve.min_mm_per_N) / (curve.max_mm_per_N + curve.min_mm_per_N), 1e-12);
  // The state is restored: no load is left on the system.
  VectorX residual;
  shaped.system.residual(shaped.shape.q, 1.0, residual);
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace ancat

namespace ancat {
namespace {

// Under 200 N the curve is softer than under 50 N only where the force pushes tension-only droppers
// together (issue #16 item 4): within about 7.5 m of a support, where the steady arm holds the
// wire down and the droppers next to it go slack, 5–35 % softer; elsewhere the two agree to 0.1 %.
// Droppers that also push (slack stiffness ratio ~1: a linear model) make 200 N and 50 N agree
// everywhere, so the slack droppers are the whole difference.
TEST(Elasticity, SlackDroppersAloneMakeThe200NCurveSofterNearTheSupports) {
  const auto curve = [](const std::vector<std::string>& overrides, double force) {
    const io::CatenaryCase input = load_example("en50318-2002.toml", overrides);
    simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
    EXPECT_TRUE(shaped.shape.converged);
    statics::ElasticityOptions options;
    options.force_N = force;
    options.step_m = 2.5;
    return statics::elasticity_curve(shaped.system, shaped.catenary, shaped.shape.q, 60.0, 120.0, options);
  };
  const std::vector<std::string> tension_only{"layout.span_count=3"};
  const std::vector<std::string> pushing{"layout.span_count=3", "droppers.slack_stiffness_ratio=0.999"};
  const statics::ElasticityResult heavy = curve(tension_only, 200.0), light = curve(tension_only, 50.0);
  const statics::ElasticityResult heavy_linear = curve(pushing, 200.0), light_linear = curve(pushing, 50.0);
  ASSERT_TRUE(heavy.converged && light.converged && heavy_linear.converged && light_linear.converged);
  ASSERT_EQ(heavy.points.size(), 25u);
  double largest = 0.0;
  for (std::size_t i = 0; i < heavy.points.size(); ++i) {
    const double x = heavy.points[i].x_m;
    const double softer = heavy.points[i].elasticity_mm_per_N / light.points[i].elasticity_mm_per_N - 1.0;
    largest = std::max(largest, softer);
    EXPECT_TRUE(light.points[i].slack_dropper_x_m.empty()) << "x = " << x;
    if (heavy.points[i].slack_dropper_x_m.empty()) {
      EXPECT_LT(std::abs(softer), 1e-3) << "x = " << x << ": softer without a slack dropper";
    } else {
      EXPECT_TRUE(x < 60.0 + 7.5 + 1e-9 || x > 120.0 - 7.5 - 1e-9) << "x = " << x;
      for (double d : heavy.points[i].slack_dropper_x_m) EXPECT_LT(std::abs(d - x), 10.0) << "x = " << x;
    }
    EXPECT_NEAR(heavy_linear.points[i].elasticity_mm_per_N, light_linear.points[i].elasticity_mm_per_N,
                2e-3 * light_linear.points[i].elasticity_mm_per_N)
        << "x = " << x;
    EXPECT_NEAR(light_linear.points[i].elasticity_mm_per_N, light.points[i].elasticity_mm_per_N,
                1e-3 * light.points[i].elasticity_mm_per_N)
        << "x = " << x;
  }
  EXPECT_GT(largest, 0.2);  // the first dropper's position: about 34 % in EN 50318:2002
}

}  // namespace
}  // namespace ancat
