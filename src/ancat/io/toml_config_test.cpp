#include "ancat/io/toml_config.hpp"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "ancat/core/error.hpp"
#include "ancat/io/wire_config.hpp"

namespace ancat::io {
namespace {

TEST(ConfigDocument, ReadsTypedValuesAndFallbacks) {
  const ConfigDocument doc = ConfigDocument::parse("[wire]\ntension_N = 20000\nname = \"cw\"\n", "t.toml");
  EXPECT_DOUBLE_EQ(doc.number("wire.tension_N", 0.0), 20000.0);
  EXPECT_DOUBLE_EQ(doc.number("wire.missing", 3.5), 3.5);
  EXPECT_EQ(doc.string("wire.name", ""), "cw");
}

TEST(ConfigDocument, OverridesReplaceAndCreateKeys) {
  const ConfigDocument doc =
      ConfigDocument::parse("[wire]\ntension_N = 20000\n", "t.toml",
                            {"wire.tension_N=15000", "mesh.element_count = 40", "solver.kind=banded_lu"});
  EXPECT_DOUBLE_EQ(doc.number("wire.tension_N", 0.0), 15000.0);
  EXPECT_EQ(doc.integer("mesh.element_count", 0), 40);
  EXPECT_EQ(doc.string("solver.kind", ""), "banded_lu");
}

TEST(ConfigDocument, OverridesEnterAnEntryOfAnArrayOfTables) {
  const std::string text = "[[run.pantograph]]\nstart_m = 60.0\n[[run.pantograph]]\nstart_m = 260.0\n";
  const ConfigDocument doc = ConfigDocument::parse(text, "t.toml", {"run.pantograph[1].start_m=300", "run.pantograph[0].preload=unloaded_wire"});
  const std::vector<ConfigSection> entries = doc.root().section("run").sections("pantograph");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_DOUBLE_EQ(entries[0].number("start_m", 0.0), 60.0);
  EXPECT_EQ(entries[0].string("preload", ""), "unloaded_wire");
  EXPECT_DOUBLE_EQ(entries[1].number("start_m", 0.0), 300.0);
  // An error on an overridden entry's key names --set and the key as values() lists it.
  try {
    entries[1].fail("start_m", "too far");
    FAIL() << "expected ConfigError";
  } catch (const core::ConfigError& error) {
    EXPECT_STREQ(error.what(), "--set: run.pantograph[1].start_m: too far");
  }
  for (const char* bad : {"run.pantograph[2].start_m=1", "run[0].speed_kmh=1", "run.pantograph[x].start_m=1"})
    EXPECT_THROW(ConfigDocument::parse(text, "t.toml", {bad}), core::ConfigError) << bad;
}

TEST(ConfigDocument, ErrorsNameFileLineAndKey) {
  const ConfigDocument doc = ConfigDocument::parse("[wire]\n\ntension_N = \"high\"\n", "line.toml");
  try {
    doc.number("wire.tension_N", 0.0);
    FAIL() << "expected ConfigError";
  } catch (const core::ConfigError& error) {
    EXPECT_EQ(error.file(), "line.toml");
    EXPECT_EQ(error.line(), 3);
    EXPECT_EQ(error.key(), "wire.tension_N");
    EXPECT_STREQ(error.what(), "line.toml:3: wire.tension_N: expected a number");
  }
}

TEST(ConfigDocument, SyntaxErrorsAndBadOverridesAreConfigErrors) {
  EXPECT_THROW(ConfigDocument::parse("[wire\n", "bad.toml"), core::ConfigError);
  EXPECT_THROW(ConfigDocument::parse("a = 1\n", "t.toml", {"novalue"}), core::ConfigError);
  EXPECT_THROW(ConfigDocument::parse("a = 1\n", "t.toml", {"a.b=2"}), core::ConfigError);
  EXPECT_THROW(ConfigDocument::load("/nonexistent/file.toml"), core::ConfigError);
}

TEST(ConfigDocument, UnknownKeysAreRejectedWithTheirLine) {
  const ConfigDocument doc = ConfigDocument::parse("[wire]\ntension_N = 1\ntensoin_N = 2\n", "t.toml");
  try {
    doc.reject_unknown_keys({"wire.tension_N"});
    FAIL() << "expected ConfigError";
  } catch (const core::ConfigError& error) {
    EXPECT_EQ(error.line(), 3);
    EXPECT_EQ(error.key(), "wire.tensoin_N");
  }
}

std::string unknown_key_message(const std::string& text, const std::set<std::string>& known) {
  try {
    ConfigDocument::parse(text, "t.toml").reject_unknown_keys(known);
  } catch (const core::ConfigError& error) {
    return error.what();
  }
  return "";
}

TEST(ConfigDocument, UnknownKeysSuggestTheNearestKnownKey) {
  const std::set<std::string> known{"run.time_step_s", "run.speed_kmh", "mesh.element_length_m"};
  EXPECT_EQ(unknown_key_message("[run]\ntime_stp_s = 1\n", known),
            "t.toml:2: run.time_stp_s: unknown key (did you mean run.time_step_s?)");
  EXPECT_EQ(unknown_key_message("[mesh]\ntime_step_s = 1\n", known),
            "t.toml:2: mesh.time_step_s: unknown key (did you mean run.time_step_s?)");  // wrong section
  EXPECT_EQ(unknown_key_message("[run]\ncolour = 1\n", known), "t.toml:2: run.colour: unknown key");
}

TEST(WireConfig, DefaultExampleIsValidAndRangeErrorsPointAtTheKey) {
  const WireStaticCase c = read_wire_static_case(ConfigDocument::parse(default_wire_example(), "example"));
  EXPECT_DOUBLE_EQ(c.spec.tension_N, 15000.0);
  EXPECT_EQ(c.spec.element_count, 100);
  try {
    read_wire_static_case(ConfigDocument::parse(default_wire_example(), "example", {"mesh.element_count=7"}));
    FAIL() << "expected ConfigError";
  } catch (const core::ConfigError& error) {
    EXPECT_EQ(error.file(), "--set");
    EXPECT_EQ(error.key(), "mesh.element_count");
  }
  try {
    read_wire_static_case(ConfigDocument::parse("[wire]\ntension_N = -5\n", "neg.toml"));
    FAIL() << "expected ConfigError";
  } catch (const core::ConfigError& error) {
    EXPECT_EQ(error.line(), 2);
    EXPECT_EQ(error.key(), "wire.tension_N");
  }
}

TEST(ConfigDocument, ValuesAreIndependentOfLayoutCommentsAndNumberForm) {
  const ConfigDocument a = ConfigDocument::parse(
      "# a line\n[run]\nspeed_kmh = 250\ntime_step_s = 5e-4\n[[run.pantograph]]\nmodel = \"dsa380\"\n", "a.toml");
  const ConfigDocument b = ConfigDocument::parse(
      "run.time_step_s = 0.0005\nrun.pantograph = [{model = 'dsa380'}]\n", "b.toml", {"run.speed_kmh=250.0"});
  EXPECT_EQ(a.values(), b.values());
  const std::vector<std::pair<std::string, std::string>> expected{
      {"run.pantograph[0].model", "\"dsa380\""}, {"run.speed_kmh", "250"}, {"run.time_step_s", "0.0005"}};
  EXPECT_EQ(a.values(), expected);
  const ConfigDocument c = ConfigDocument::parse("[run]\nspeed_kmh = 250.5\n", "c.toml");
  EXPECT_EQ(c.values().front().second, "250.5");
}

}  // namespace
}  // namespace ancat::io
