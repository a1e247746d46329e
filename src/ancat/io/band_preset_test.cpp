#include "ancat/io/band_preset.hpp"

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

}  // namespace
}  // namespace ancat::io
