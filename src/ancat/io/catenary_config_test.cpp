#include "ancat/io/catenary_config.hpp"
#include "ancat/io/configuration_keys.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/run_parameters.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "ancat/core/error.hpp"
#include "ancat/mesh/catenary_mesh.hpp"

namespace ancat::io {
namespace {

const char* kMinimal = R"(
[layout]
spans_m = [50.0, 60.0, 50.0]
dropper_positions_normalised = [0.1, 0.5, 0.9]
presag_m = 0.05

[[span]]
index = 1
dropper_positions_m = [5.0, 30.0, 55.0]
presag_at_droppers_m = [0.0, 0.06, 0.0]

[supports]
stagger_m = 0.3

[[support]]
index = 3
stagger_m = 0.0
messenger_support = "spring"

[stitch]
length_m = 12.0
dropper_offsets_m = [-5.0, 5.0]

[wires.contact]
tension_N = 20000
mass_per_length_kg_per_m = 1.35
axial_stiffness_N = 1.5e7
[wires.messenger]
tension_N = 16000
mass_per_length_kg_per_m = 1.07
axial_stiffness_N = 1.164e7
[wires.stitch]
tension_N = 2800
mass_per_length_kg_per_m = 0.3
axial_stiffness_N = 3.5e6
)";

TEST(CatenaryConfig, ReadsLayoutOverridesAndStitches) {
  const CatenaryCase c = read_catenary_case(ConfigDocument::parse(kMinimal, "minimal.toml"));
  const model::CatenarySpec& s = c.spec;
  ASSERT_EQ(s.spans.size(), 3u);
  ASSERT_EQ(s.supports.size(), 4u);
  EXPECT_DOUBLE_EQ(s.spans[0].dropper_positions_m[0], 5.0);   // 0.1 × 50 m
  EXPECT_DOUBLE_EQ(s.spans[1].dropper_positions_m[1], 30.0);  // per-span override
  EXPECT_DOUBLE_EQ(s.presag_at_dropper(1, 1), 0.06);
  EXPECT_DOUBLE_EQ(s.presag_at_dropper(0, 1), 0.05);  // parabola at mid-span
  EXPECT_DOUBLE_EQ(s.supports[0].stagger_m, 0.3);
  EXPECT_DOUBLE_EQ(s.supports[1].stagger_m, -0.3);  // alternating
  EXPECT_DOUBLE_EQ(s.supports[3].stagger_m, 0.0);   // as given
  EXPECT_EQ(s.supports[3].messenger_support, model::MessengerSupport::spring);
  EXPECT_EQ(s.supports[0].stitch_length_m, 0.0);  // none at the end supports
  EXPECT_EQ(s.supports[1].stitch_length_m, 12.0);
  EXPECT_DOUBLE_EQ(s.droppers.stiffness_N_per_m, 1e5);
  EXPECT_DOUBLE_EQ(c.shape.reference_force, 20000.0);
}

void expect_error(const std::string& extra, const std::vector<std::string>& overrides, const std::string& key,
                  const std::string& text) {
  try {
    read_catenary_case(ConfigDocument::parse(std::string(kMinimal) + extra, "minimal.toml", overrides));
    FAIL() << "expected ConfigError for " << key;
  } catch (const core::ConfigError& error) {
    EXPECT_EQ(error.key(), key) << error.what();
    EXPECT_NE(std::string(error.what()).find(text), std::string::npos) << error.what();
  }
}

TEST(CatenaryConfig, ErrorsNameTheKeyTheyComeFrom) {
  expect_error("[[span]]\nindex = 7\n", {}, "span[1].index", "no span 7");
  expect_error("[[span]]\nindex = 1\n", {}, "span[1].index", "given twice");
  expect_error("", {"stitch.dropper_offsets_m=[-4.0, 5.0]"}, "stitch.dropper_offsets_m",
               "no dropper of the adjacent span");
  expect_error("", {"wires.contact.tension_N=-1"}, "wires.contact.tension_N", "must be > 0");
  expect_error("", {"supports.messenger_support=\"hinged\""}, "supports.messenger_support",
               "\"fixed\" or \"spring\"");
  expect_error("", {"layout.spans_m=[50.0, 0.5, 50.0]"}, "layout.spans_m", "span 1");
  expect_error("", {"layout.presag_m=20.0"}, "layout.presag_m", "small against the span");
  expect_error("[droppers]\naxial_stiffness_N = 2e5\nstiffness_N_per_m = 1e5\n", {},
               "droppers.axial_stiffness_N", "not both");
}

TEST(CatenaryConfig, PerSpanEntryErrorsCarryTheirLine) {
  try {
    read_catenary_case(ConfigDocument::parse(kMinimal, "minimal.toml", {}));
  } catch (const core::ConfigError& error) {
    FAIL() << error.what();
  }
  const std::string text =
      std::string(kMinimal) + "[[span]]\nindex = 2\ndropper_positions_m = [10.0, 60.0]\n";
  try {
    read_catenary_case(ConfigDocument::parse(text, "minimal.toml"));
    FAIL() << "expected ConfigError";
  } catch (const core::ConfigError& error) {
    EXPECT_EQ(error.key(), "span[1].dropper_positions_m");
    const std::size_t at = text.find("dropper_positions_m = [10.0, 60.0]");
    EXPECT_EQ(error.line(), 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  }
}

TEST(CatenaryConfig, TemplateParsesWithItsDefaults) {
  const CatenaryCase c = read_catenary_case(ConfigDocument::parse(configuration_template(), "template"));
  EXPECT_EQ(c.spec.spans.size(), 10u);
  EXPECT_EQ(c.spec.spans[3].dropper_positions_m.size(), 9u);
  EXPECT_DOUBLE_EQ(c.spec.contact.tension_N, 20000.0);
}

// The mesh size that sizes the memory check (issue #15 item 4) is an upper bound of the mesh
// discretize_catenary builds, and a close one: within 10 % on the examples and a line with stitches.
TEST(MeshSizeEstimate, BoundsTheMeshFromAboveWithinTenPercent) {
  std::vector<model::CatenarySpec> specs{read_catenary_case(ConfigDocument::parse(kMinimal, "minimal.toml")).spec};
  for (const char* example : {"/examples/en50318-2002.toml", "/examples/gardermoen-s25.toml"})
    specs.push_back(read_catenary_case(ConfigDocument::load(std::string(ANCAT_SOURCE_DIR) + example)).spec);
  for (const model::CatenarySpec& spec : specs) {
    const mesh::MeshSize bound = mesh::estimate_mesh_size(spec);
    const double nodes = static_cast<double>(mesh::discretize_catenary(spec).mesh.nodes.size());
    EXPECT_GE(bound.nodes, nodes) << spec.name;
    EXPECT_LE(bound.nodes, 1.10 * nodes) << spec.name;
    EXPECT_EQ(bound.dofs, 6.0 * bound.nodes);
  }
}

// mesh.contact_fine_range_m: read, bounded by the line with file:line:key, counted by the estimate.
TEST(CatenaryConfig, ContactFineRangeIsReadCheckedAndEstimated) {
  const std::vector<std::string> fine{"mesh.contact_element_length_m=0.1", "mesh.element_length_m=0.5"};
  std::vector<std::string> with_range = fine;
  with_range.push_back("mesh.contact_fine_range_m=[55.0, 105.0]");
  const model::CatenarySpec spec = read_catenary_case(ConfigDocument::parse(kMinimal, "minimal.toml", with_range)).spec;
  ASSERT_TRUE(spec.mesh.contact_fine_range_m);
  EXPECT_EQ((*spec.mesh.contact_fine_range_m)[0], 55.0);
  EXPECT_EQ((*spec.mesh.contact_fine_range_m)[1], 105.0);
  const mesh::CatenaryMesh ranged = mesh::discretize_catenary(spec);
  const model::CatenarySpec whole = read_catenary_case(ConfigDocument::parse(kMinimal, "minimal.toml", fine)).spec;
  const mesh::CatenaryMesh everywhere = mesh::discretize_catenary(whole);
  // 50 m of the 160 m at 0.1 m, the rest at 0.5 m: about 500 + 220 elements instead of 1 600.
  EXPECT_LT(ranged.contact_beams.size(), 800u);
  EXPECT_GT(ranged.contact_beams.size(), 700u);
  EXPECT_GE(everywhere.contact_beams.size(), 1600u);
  const mesh::MeshSize bound = mesh::estimate_mesh_size(spec);
  EXPECT_GE(bound.nodes, static_cast<double>(ranged.mesh.nodes.size()));
  EXPECT_LE(bound.nodes, 1.10 * static_cast<double>(ranged.mesh.nodes.size()));

  // Ends next to droppers (55 and 105 m), inside and outside: the mesh is built (every dropper on a
  // node), no contact-wire element is shorter than half a fine one, the estimate still bounds it.
  for (const char* range : {"[55.03, 104.98]", "[54.96, 105.04]", "[55.0, 105.0]", "[0.0, 160.0]"}) {
    std::vector<std::string> overrides = fine;
    overrides.push_back(std::string("mesh.contact_fine_range_m=") + range);
    const model::CatenarySpec near = read_catenary_case(ConfigDocument::parse(kMinimal, "minimal.toml", overrides)).spec;
    const mesh::CatenaryMesh built = mesh::discretize_catenary(near);
    EXPECT_EQ(built.droppers.size(), 9u) << range;
    for (std::size_t k = 1; k < built.contact_nodes.size(); ++k) {
      const double h = built.mesh.nodes[static_cast<std::size_t>(built.contact_nodes[k])].position.x() -
                       built.mesh.nodes[static_cast<std::size_t>(built.contact_nodes[k - 1])].position.x();
      EXPECT_GE(h, 0.05 - 1e-9) << range;
    }
    EXPECT_GE(mesh::estimate_mesh_size(near).nodes, static_cast<double>(built.mesh.nodes.size())) << range;
  }

  const auto expect_range_error = [&](const std::string& value, const std::string& reason) {
    const std::string text = std::string(kMinimal) + "[mesh]\ncontact_fine_range_m = " + value + "\n";
    try {
      read_catenary_case(ConfigDocument::parse(text, "minimal.toml"));
      FAIL() << value << " accepted";
    } catch (const core::ConfigError& error) {
      EXPECT_EQ(error.key(), "mesh.contact_fine_range_m") << error.what();
      EXPECT_EQ(error.line(), 1 + std::count(text.begin(), text.end(), '\n') - 1) << error.what();
      EXPECT_NE(std::string(error.what()).find(reason), std::string::npos) << error.what();
    }
  };
  expect_range_error("[10.0]", "must be [x0, x1]");
  expect_range_error("[90.0, 40.0]", "0 <= x0 < x1 <= 160 m");
  expect_range_error("[10.0, 170.0]", "0 <= x0 < x1 <= 160 m");
  expect_range_error("[-5.0, 40.0]", "must be");
  expect_range_error("[40.0, 40.05]", "shorter than one contact-wire element (0.25 m)");
}

// The Gardermoen line's spans add up to 1011.9999999999998 m: its stated length, 1012 m, is
// accepted as the end of a range (analysis.range_m, mesh.contact_fine_range_m); 1012.1 m is not.
TEST(CatenaryConfig, ARangeMayEndAtTheLinesStatedLength) {
  const std::string example = std::string(ANCAT_SOURCE_DIR) + "/examples/gardermoen-s25.toml";
  const ConfigDocument at_the_end =
      ConfigDocument::load(example, {"analysis.range_m=[900.0, 1012.0]", "mesh.contact_fine_range_m=[250.0, 1012.0]"});
  const CatenaryCase line = read_catenary_case(at_the_end);
  ASSERT_NE(line.spec.length(), 1012.0);  // the rounding this test is about
  EXPECT_NEAR(line.spec.length(), 1012.0, 1e-9);
  const RunCase run = read_run_case(at_the_end, line.spec);
  EXPECT_LE(run.analysis.end_m, line.spec.length());
  for (const char* past : {"analysis.range_m=[900.0, 1012.1]", "mesh.contact_fine_range_m=[250.0, 1012.1]"}) {
    try {
      const ConfigDocument document = ConfigDocument::load(example, {past});
      read_run_case(document, read_catenary_case(document).spec);
      FAIL() << past << " accepted";
    } catch (const core::ConfigError& error) {
      EXPECT_NE(std::string(error.what()).find("<= 1012 m"), std::string::npos) << error.what();
    }
  }
}

// mesh.contact_fine_around_analysis: the range is the analysis section with 60 m on either side.
TEST(CatenaryConfig, AFineRangeAroundTheAnalysisSection) {
  const std::string example = std::string(ANCAT_SOURCE_DIR) + "/examples/gardermoen-s25.toml";
  const auto range_of = [&](const std::vector<std::string>& overrides) {
    return read_catenary_case(ConfigDocument::load(example, overrides)).spec.mesh.contact_fine_range_m;
  };
  EXPECT_FALSE(range_of({}));
  const auto section5 = range_of({"analysis.spans=[6, 13]", "mesh.contact_fine_around_analysis=true"});
  ASSERT_TRUE(section5);
  EXPECT_NEAR((*section5)[0], 310.3 - 60.0, 1e-9);
  EXPECT_NEAR((*section5)[1], 727.4 + 60.0, 1e-9);
  const auto by_range = range_of({"analysis.range_m=[30.0, 990.0]", "mesh.contact_fine_around_analysis=true"});
  ASSERT_TRUE(by_range);  // clipped to the line
  EXPECT_EQ((*by_range)[0], 0.0);
  EXPECT_NEAR((*by_range)[1], 1012.0, 1e-9);
  try {
    range_of({"mesh.contact_fine_range_m=[250.0, 800.0]", "mesh.contact_fine_around_analysis=true"});
    FAIL() << "both accepted";
  } catch (const core::ConfigError& error) {
    EXPECT_EQ(error.key(), "mesh.contact_fine_around_analysis") << error.what();
    EXPECT_NE(std::string(error.what()).find("not both"), std::string::npos) << error.what();
  }
}

TEST(MeshSizeEstimate, AMistypedElementLengthIsAConfigurationError) {
  // 1e-6 m instead of 0.1 m: 1.6e8 elements on 160 m, stopped by validate before any mesh exists.
  try {
    read_catenary_case(ConfigDocument::parse(kMinimal, "minimal.toml", {"mesh.contact_element_length_m=1e-6"}));
    FAIL() << "accepted";
  } catch (const core::ConfigError& error) {
    EXPECT_EQ(error.key(), "mesh.contact_element_length_m");
    EXPECT_NE(std::string(error.what()).find("contact-wire elements over the section"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace ancat::io
