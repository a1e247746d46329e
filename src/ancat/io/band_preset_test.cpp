#include "ancat/io/band_preset.hpp"

#include <array>

#include <gtest/gtest.h>

#include "ancat/core/error.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/configuration_keys.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/run_summary.hpp"

namespace ancat::io {
namespace {

struct Read {
  CatenaryCase catenary;
  RunCase run;
};

Read read_with(const std::vector<std::string>& overrides) {
  const ConfigDocument document = ConfigDocument::parse(configuration_template(), "template", overrides);
  Read r{read_catenary_case(document), {}};
  r.run = read_run_case(document, r.catenary.spec);
  return r;
}

TEST(BandPreset, TwoHundredHertzRefinesTheContactWireAndTheStep) {
  const Read r = read_with({"run.band=\"200Hz\""});
  EXPECT_EQ(r.catenary.spec.mesh.contact_element_length_m, 0.1);
  EXPECT_EQ(r.catenary.spec.mesh.element_length_m, 0.25);
  EXPECT_EQ(r.run.run.time_step_s, 1e-4);
  EXPECT_EQ(run_settings(r.run, r.catenary.spec)["band"], "200Hz");
}

TEST(BandPreset, TwentyHertzIsTheCoarseSetting) {
  const Read r = read_with({"run.band=\"20Hz\""});
  EXPECT_EQ(r.catenary.spec.mesh.contact_element_length_m, 0.25);
  EXPECT_EQ(r.run.run.time_step_s, 5e-4);
}

TEST(BandPreset, ExplicitKeysOverrideThePreset) {
  // The template itself gives mesh.* and run.time_step_s: they win over the band.
  const ConfigDocument document =
      ConfigDocument::parse("[run]\nband = \"200Hz\"\ntime_step_s = 2e-4\n[mesh]\ncontact_element_length_m = 0.2\n",
                            "t.toml");
  ASSERT_TRUE(band_preset(document));
  const Read r = read_with({"run.band=\"200Hz\"", "run.time_step_s=2e-4", "mesh.contact_element_length_m=0.2"});
  EXPECT_EQ(r.catenary.spec.mesh.contact_element_length_m, 0.2);
  EXPECT_EQ(r.run.run.time_step_s, 2e-4);
}

TEST(BandPreset, NoBandNoPresetAndUnknownBandsAreNamed) {
  const Read r = read_with({});
  EXPECT_FALSE(run_settings(r.run, r.catenary.spec).contains("band"));
  const ConfigDocument bad = ConfigDocument::parse("[run]\nband = \"2kHz\"\n", "t.toml");
  try {
    band_preset(bad);
    FAIL() << "no error";
  } catch (const core::ConfigError& error) {
    EXPECT_STREQ(error.what(), "t.toml:2: run.band: must be \"20Hz\" or \"200Hz\"");
  }
}

TEST(BandAdequacy, CoarseSettingsAreFlaggedAbove20Hz) {
  EXPECT_TRUE(band_adequacy(20.0, 0.25, 0.25, 5e-4).adequate);
  EXPECT_TRUE(band_adequacy(200.0, 0.25, 0.1, 1e-4).adequate);
  const BandAdequacy coarse = band_adequacy(200.0, 0.25, 0.25, 5e-4);
  EXPECT_FALSE(coarse.adequate);
  EXPECT_EQ(coarse.reason,
            "contact-wire elements 0.25 m > 0.1 m, time step 0.0005 s > 0.0001 s (run.band = \"200Hz\" sets adequate "
            "values)");
  EXPECT_FALSE(band_adequacy(20.0, 0.5, 0.25, 5e-4).adequate);
  EXPECT_FALSE(band_adequacy(400.0, 0.05, 0.05, 1e-5).adequate);
}

// A contact wire fine only in mesh.contact_fine_range_m counts as fine when the range covers the
// analysis section with 60 m on either side (as far as the line reaches), else as coarse.
TEST(BandAdequacy, AFineRangeMustCoverTheAnalysisSectionWithItsMargin) {
  model::MeshSpec mesh;
  mesh.element_length_m = 0.25;
  mesh.contact_element_length_m = 0.1;
  EXPECT_TRUE(band_adequacy(200.0, mesh, 1000.0, 300.0, 700.0, 1e-4).adequate);
  mesh.contact_fine_range_m = std::array<double, 2>{240.0, 760.0};
  EXPECT_TRUE(band_adequacy(200.0, mesh, 1000.0, 300.0, 700.0, 1e-4).adequate);
  EXPECT_TRUE(band_adequacy(20.0, mesh, 1000.0, 0.0, 1000.0, 5e-4).adequate);  // 0.25 m is enough at 20 Hz
  mesh.contact_fine_range_m = std::array<double, 2>{250.0, 760.0};
  const BandAdequacy short_margin = band_adequacy(200.0, mesh, 1000.0, 300.0, 700.0, 1e-4);
  EXPECT_FALSE(short_margin.adequate);
  EXPECT_EQ(short_margin.reason,
            "contact-wire elements within 60 m of the analysis section, [240, 760] m, where mesh.contact_fine_range_m "
            "[250, 760] m does not reach, 0.25 m > 0.1 m (run.band = \"200Hz\" sets adequate values)");
  // Near the line's ends the margin stops at the line.
  mesh.contact_fine_range_m = std::array<double, 2>{0.0, 1000.0};
  EXPECT_TRUE(band_adequacy(200.0, mesh, 1000.0, 20.0, 980.0, 1e-4).adequate);
  mesh.contact_fine_range_m = std::array<double, 2>{0.0, 990.0};
  EXPECT_FALSE(band_adequacy(200.0, mesh, 1000.0, 20.0, 980.0, 1e-4).adequate);
}

TEST(BandAdequacy, TheSettingsRecordAFineRangeOnlyWhenGiven) {
  const Read plain = read_with({"run.band=\"200Hz\""});
  EXPECT_FALSE(run_settings(plain.run, plain.catenary.spec).contains("contact_fine_range_m"));
  const Read ranged = read_with({"run.band=\"200Hz\"", "mesh.contact_fine_range_m=[100.0, 300.0]"});
  const nlohmann::json settings = run_settings(ranged.run, ranged.catenary.spec);
  EXPECT_EQ(settings["contact_fine_range_m"], nlohmann::json::array({100.0, 300.0}));
  EXPECT_EQ(settings["line_length_m"], ranged.catenary.spec.length());
}

}  // namespace
}  // namespace ancat::io
