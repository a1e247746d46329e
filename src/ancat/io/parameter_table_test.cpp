#include "ancat/io/parameter_table.hpp"

#include <gtest/gtest.h>

#include "ancat/core/error.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/catenary_parameters.hpp"
#include "ancat/io/configuration_keys.hpp"
#include "ancat/io/identify_parameters.hpp"
#include "ancat/io/run_parameters.hpp"

namespace ancat::io {
namespace {

ParameterTable sample_table() {
  Parameter step;
  step.key = "step_s";
  step.default_text = "5e-4";
  step.unit = "s";
  step.doc = "time step";
  step.min = Bound{1e-6, "1e-6", false};
  step.max = Bound{1e-2, "1e-2", false};
  Parameter order;
  order.key = "order";
  order.type = ParameterType::integer;
  order.default_text = "4";
  order.min = Bound{1.0, "1", false};
  order.max = Bound{10.0, "10", false};
  Parameter scheme;
  scheme.key = "scheme";
  scheme.type = ParameterType::string;
  scheme.default_text = "\"a\"";
  scheme.choices = {"a", "b", "c"};
  Parameter scale;
  scale.key = "scale";
  scale.default_text = "2.0";
  scale.min = Bound{0.0, "0", true};
  return ParameterTable("sec", "a section", {step, order, scheme, scale});
}

std::string error_of(const std::string& text, const std::function<void(const ConfigSection&)>& read) {
  const ConfigDocument document = ConfigDocument::parse(text, "t.toml");
  try {
    read(document.root().section("sec"));
  } catch (const core::ConfigError& error) {
    return error.what();
  }
  return "";
}

TEST(ParameterTable, DefaultsApplyWhenAbsent) {
  const ParameterTable table = sample_table();
  const ConfigDocument document = ConfigDocument::parse("[sec]\n", "t.toml");
  const ConfigSection section = document.root().section("sec");
  EXPECT_EQ(table.number(section, "step_s"), 5e-4);
  EXPECT_EQ(table.integer(section, "order"), 4);
  EXPECT_EQ(table.string(section, "scheme"), "a");
}

TEST(ParameterTable, RangeChoiceAndIntegerMessagesNameTheLineAndKey) {
  const ParameterTable table = sample_table();
  EXPECT_EQ(error_of("[sec]\nstep_s = 1.0\n", [&](const ConfigSection& s) { table.number(s, "step_s"); }),
            "t.toml:2: sec.step_s: must be in [1e-6, 1e-2] s");
  EXPECT_EQ(error_of("[sec]\n\norder = 2.5\n", [&](const ConfigSection& s) { table.integer(s, "order"); }),
            "t.toml:3: sec.order: must be an integer in [1, 10]");
  EXPECT_EQ(error_of("[sec]\nscheme = \"d\"\n", [&](const ConfigSection& s) { table.string(s, "scheme"); }),
            "t.toml:2: sec.scheme: must be \"a\", \"b\" or \"c\"");
  EXPECT_EQ(error_of("[sec]\nscale = 0.0\n", [&](const ConfigSection& s) { table.number(s, "scale"); }),
            "t.toml:2: sec.scale: must be > 0");
  EXPECT_EQ(error_of("[sec]\nscale = nan\n", [&](const ConfigSection& s) { table.number(s, "scale"); }),
            "t.toml:2: sec.scale: must be a finite number");
  EXPECT_EQ(error_of("[sec]\nstep_s = 1e-3\n", [&](const ConfigSection& s) { table.number(s, "step_s"); }), "");
}

TEST(ParameterTable, EveryRunKeyIsKnownAndDocumented) {
  const std::set<std::string> known = run_section_keys();
  for (const ParameterTable* table : {&run_parameters(), &damping_parameters(), &analysis_parameters()})
    for (const Parameter& p : table->parameters()) {
      EXPECT_TRUE(known.count(table->name() + "." + p.key)) << p.key;
      EXPECT_FALSE(p.doc.empty()) << p.key;
      EXPECT_TRUE(!p.default_text.empty() || !p.example.empty() || p.type == ParameterType::table_array) << p.key;
    }
  for (const ParameterTable* table : {&pantograph_parameters(), &identify_parameters(), &identify_channel_parameters(),
                                      &identify_passage_parameters()})
    for (const Parameter& p : table->parameters()) EXPECT_FALSE(p.doc.empty()) << p.key;
  for (const ParameterTable* table : catenary_tables())
    for (const Parameter& p : table->parameters()) EXPECT_FALSE(p.doc.empty()) << p.key;
}

TEST(ParameterTable, TheTemplateReadsAsTheDefaults) {
  // The run read from the printed template equals the run read from a file without run sections.
  const std::string text = configuration_template();
  const ConfigDocument full = ConfigDocument::parse(text, "template");
  const CatenaryCase catenary = read_catenary_case(full);
  const std::string catenary_only = text.substr(0, text.find("\n[run]"));
  const ConfigDocument bare = ConfigDocument::parse(catenary_only, "bare");
  const RunCase a = read_run_case(full, catenary.spec), b = read_run_case(bare, catenary.spec);
  EXPECT_EQ(a.run.speed_kmh, b.run.speed_kmh);
  EXPECT_EQ(a.run.time_step_s, b.run.time_step_s);
  EXPECT_EQ(a.run.integrator.alpha_f, b.run.integrator.alpha_f);
  EXPECT_EQ(a.run.contact_tolerance_m, b.run.contact_tolerance_m);
  EXPECT_EQ(a.run.step.tolerance, b.run.step.tolerance);
  EXPECT_EQ(a.run.formulation, b.run.formulation);
  EXPECT_EQ(a.run.distance_m, b.run.distance_m);
  EXPECT_EQ(a.run.pantographs.size(), b.run.pantographs.size());
  EXPECT_EQ(a.run.pantographs[0].start_x_m, b.run.pantographs[0].start_x_m);
  EXPECT_EQ(a.damping.alpha_per_s, b.damping.alpha_per_s);
  EXPECT_EQ(a.damping.beta_s, b.damping.beta_s);
  EXPECT_EQ(a.analysis.cutoffs_hz, b.analysis.cutoffs_hz);
  EXPECT_EQ(a.analysis.filter_order, b.analysis.filter_order);
  EXPECT_EQ(a.vtk_scale, b.vtk_scale);
  // ... and the struct defaults of the library agree with the tables.
  EXPECT_EQ(b.run.step.tolerance, dynamics::StepOptions{}.tolerance);
  EXPECT_EQ(b.analysis.cutoffs_hz, AnalysisSpec{}.cutoffs_hz);
  EXPECT_EQ(b.analysis.filter_order, AnalysisSpec{}.filter_order);
  EXPECT_EQ(catenary.spec.mesh.element_length_m, model::MeshSpec{}.element_length_m);
  EXPECT_EQ(catenary.spec.mesh.contact_element_length_m, model::MeshSpec{}.contact_element_length_m);
  EXPECT_EQ(catenary.shape.force_tolerance, statics::ShapeOptions{}.force_tolerance);
  EXPECT_EQ(catenary.shape.max_iterations, statics::ShapeOptions{}.max_iterations);
}

TEST(ParameterTable, EveryTemplateKeyIsAKnownKey) {
  // The template names no key the reader would reject, and the reader knows no key the tables omit.
  const std::set<std::string> known = configuration_dotted_keys();
  const ConfigDocument document = ConfigDocument::parse(configuration_template(), "template");
  for (const auto& [key, value] : document.values()) {
    const std::string base = key.substr(0, key.find('['));
    EXPECT_TRUE(known.count(base)) << key;
  }
  EXPECT_TRUE(known.count("layout.span_count"));
  EXPECT_TRUE(known.count("wires.stitch.bending_stiffness_Nm2"));
  EXPECT_TRUE(known.count("run.pantograph"));
}

}  // namespace
}  // namespace ancat::io
