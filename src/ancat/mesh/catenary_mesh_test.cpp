#include "ancat/mesh/catenary_mesh.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include <gtest/gtest.h>

#include "ancat/core/error.hpp"
#include "ancat/mesh/dof_map.hpp"

namespace ancat::mesh {
namespace {

model::CatenarySpec two_spans_with_stitch() {
  model::CatenarySpec spec;
  for (int i = 0; i < 2; ++i) {
    model::SpanSpec span;
    span.length_m = 50.0;
    span.dropper_positions_m = {2.5, 12.0, 25.0, 38.0, 47.5};
    spec.spans.push_back(span);
  }
  spec.supports.resize(3);
  spec.supports[1].stitch_length_m = 14.0;
  spec.supports[1].stitch_dropper_offsets_m = {-2.5, 2.5};
  spec.contact = {15000, 1.07, 1.44e7, 135};
  spec.messenger = {15000, 0.6, 6.6e6, 10};
  spec.stitch = {2800, 0.31, 3.5e6, 2};
  spec.droppers.stiffness_N_per_m = 1e5;
  spec.mesh.element_length_m = 0.4;
  spec.mesh.contact_element_length_m = 0.3;
  return spec;
}

TEST(Subdivide, KeepsBreakpointsAndRespectsTheTarget) {
  const std::vector<double> x = subdivide({0.0, 1.0, 3.5}, 0.6);
  EXPECT_EQ(x.front(), 0.0);
  EXPECT_EQ(x.back(), 3.5);
  for (std::size_t i = 1; i < x.size(); ++i) EXPECT_LE(x[i] - x[i - 1], 0.6 + 1e-12);
  EXPECT_NE(std::find(x.begin(), x.end(), 1.0), x.end());
}

// mesh.contact_fine_range_m: fine elements inside the range, the other wires' length outside, a node
// at each end of the range, every breakpoint kept; without a range, the plain subdivision.
TEST(Subdivide, TheContactWireIsFineOnlyInItsRange) {
  model::MeshSpec mesh;
  mesh.element_length_m = 0.5;
  mesh.contact_element_length_m = 0.1;
  const std::vector<double> keys{0.0, 10.0, 3.3, 6.0, 6.0};
  EXPECT_EQ(subdivide_contact_wire(keys, mesh), subdivide({0.0, 3.3, 6.0, 10.0}, 0.1));
  mesh.contact_fine_range_m = std::array<double, 2>{2.05, 4.9};
  const std::vector<double> x = subdivide_contact_wire(keys, mesh);
  ASSERT_TRUE(std::is_sorted(x.begin(), x.end()));
  for (double kept : {0.0, 2.05, 3.3, 4.9, 6.0, 10.0})
    EXPECT_NE(std::find(x.begin(), x.end(), kept), x.end()) << kept;
  std::size_t fine = 0, coarse = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double h = x[i] - x[i - 1];
    const bool inside = x[i - 1] >= 2.05 && x[i] <= 4.9;
    EXPECT_LE(h, (inside ? 0.1 : 0.5) + 1e-12) << x[i - 1];
    EXPECT_GT(h, (inside ? 0.05 : 0.25)) << x[i - 1];  // even subdivision: no sliver
    ++(inside ? fine : coarse);
  }
  EXPECT_EQ(fine, 13u + 16u);        // 2.05–3.3 in 13, 3.3–4.9 in 16
  EXPECT_EQ(coarse, 5u + 3u + 8u);   // 0–2.05, 4.9–6, 6–10
  // Ends near a breakpoint (within half a fine element, on either side) move outward: no element
  // shorter than half a fine one, fine elements over the whole range given, coarse ones away from it.
  for (const auto& [x0, x1] : std::vector<std::pair<double, double>>{{3.34, 4.9}, {3.36, 4.9}, {3.26, 4.9},
                                                                     {2.05, 3.27}, {2.05, 3.33}, {1.0, 5.98},
                                                                     {6.02, 9.0}, {0.03, 9.99}, {5.9, 6.1}}) {
    mesh.contact_fine_range_m = std::array<double, 2>{x0, x1};
    const std::vector<double> y = subdivide_contact_wire(keys, mesh);
    ASSERT_TRUE(std::is_sorted(y.begin(), y.end()));
    for (double kept : {0.0, 3.3, 6.0, 10.0}) EXPECT_NE(std::find(y.begin(), y.end(), kept), y.end()) << kept;
    for (std::size_t i = 1; i < y.size(); ++i) {
      const double a = y[i - 1], b = y[i];
      EXPECT_GE(b - a, 0.05 - 1e-12) << "[" << x0 << ", " << x1 << "]: sliver at " << a;
      if (b > x0 && a < x1) {
        EXPECT_LE(b - a, 0.1 + 1e-12) << "[" << x0 << ", " << x1 << "]: coarse at " << a;
      }
      if (b < x0 - 0.1 || a > x1 + 0.1) {
        EXPECT_GT(b - a, 0.25) << "[" << x0 << ", " << x1 << "]: fine at " << a;
      }
    }
  }
  // A range reaching past the line adds no node outside it.
  mesh.contact_fine_range_m = std::array<double, 2>{0.0, 10.0};
  EXPECT_EQ(subdivide_contact_wire(keys, mesh), subdivide({0.0, 3.3, 6.0, 10.0}, 0.1));
}

TEST(CatenaryMesh, NodesAtDroppersSupportsAndStitchPoints) {
  const model::CatenarySpec spec = two_spans_with_stitch();
  ASSERT_TRUE(model::validate(spec).empty());
  const CatenaryMesh c = discretize_catenary(spec);
  EXPECT_EQ(c.droppers.size(), 10u);
  EXPECT_EQ(c.supports.size(), 3u);
  ASSERT_EQ(c.stitches.size(), 1u);
  int from_stitch = 0;
  for (const DropperInMesh& d : c.droppers) {
    const Node& lower = c.mesh.nodes[static_cast<std::size_t>(d.lower_node)];
    const Node& upper = c.mesh.nodes[static_cast<std::size_t>(d.upper_node)];
    EXPECT_NEAR(lower.position.x(), d.x_m, 1e-9);
    EXPECT_NEAR(upper.position.x(), d.x_m, 1e-9);
    EXPECT_EQ(lower.wire, contact_wire);
    from_stitch += d.from_stitch ? 1 : 0;
    EXPECT_EQ(upper.wire, d.from_stitch ? stitch_wire : messenger_wire);
  }
  EXPECT_EQ(from_stitch, 2);
  for (Index beam : c.contact_beams) {
    const auto& placed = c.mesh.beams[static_cast<std::size_t>(beam)];
    const double dx = c.mesh.nodes[static_cast<std::size_t>(placed.nodes[1])].position.x() -
                      c.mesh.nodes[static_cast<std::size_t>(placed.nodes[0])].position.x();
    EXPECT_GT(dx, 0.0);
    EXPECT_LE(dx, 0.3 + 1e-9);
  }
  // The stitch ends are pinned to messenger nodes: same position DOFs, own slopes.
  const DofMap dofs = number_dofs_along_track(c.mesh);
  const Index end = c.stitches[0].nodes.front();
  const Index master = c.mesh.nodes[static_cast<std::size_t>(end)].shares_position_with;
  ASSERT_GE(master, 0);
  EXPECT_EQ(dofs.dof(end, 2), dofs.dof(master, 2));
  EXPECT_NE(dofs.dof(end, 5), dofs.dof(master, 5));
}

TEST(CatenaryMesh, ImpossibleFirstGuessIsReportedWithItsPosition) {
  model::CatenarySpec spec = two_spans_with_stitch();
  for (auto& s : spec.supports) s.system_height_m = 0.2;  // the messenger sags below the contact wire
  try {
    discretize_catenary(spec);
    FAIL() << "expected NumericalError";
  } catch (const core::NumericalError& error) {
    EXPECT_NE(std::string(error.what()).find("x = "), std::string::npos);
  }
}

}  // namespace
}  // namespace ancat::mesh
