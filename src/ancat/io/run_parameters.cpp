#include "ancat/io/run_parameters.hpp"

#include <fmt/format.h>

#include "ancat/damping/rayleigh_coefficients.hpp"

namespace ancat::io {

namespace {

using T = ParameterType;

const auto closed = closed_bound;
const auto open = open_bound;

/// A key: name, type, default (TOML text, "" for computed), unit, doc, then optionally the bounds,
/// the choices, a message of its own, and an example for a key without a default.
Parameter key(std::string name, T type, std::string default_text, std::string unit, std::string doc,
              std::optional<Bound> min = {}, std::optional<Bound> max = {}, std::vector<std::string> choices = {},
              std::string rule = {}, std::string example = {}) {
  Parameter p = bounded(parameter(std::move(name), type, std::move(default_text), std::move(unit), std::move(doc)),
                        std::move(min), std::move(max), std::move(rule));
  p.choices = std::move(choices);
  p.example = std::move(example);
  return p;
}

}  // namespace

const ParameterTable& run_parameters() {
  static const ParameterTable table(
      "run", "dynamic run (ancat run)",
      {
          key("speed_kmh", T::number, "300.0", "km/h", "train speed; --speed overrides it", open(0.0, "0"),
           open(600.0, "600")),
          key("distance_m", T::number, "", "m",
           "distance the train travels; default: the leading pantograph runs to the start of the last span", {},
           {}, {}, "", "360.0"),
          key("band", T::string, "", "",
              "settings preset for a frequency band of the statistics: \"20Hz\" (all elements 0.25 m, time step "
              "5e-4 s) or \"200Hz\" (contact wire 0.1 m, the others 0.25 m, 1e-4 s), from the convergence study of "
              "docs/validation.md; mesh.element_length_m, mesh.contact_element_length_m and run.time_step_s given "
              "explicitly override it; default: none (the keys' own defaults)",
              {}, {}, {"20Hz", "200Hz"}, "", "\"200Hz\""),
          commented_out(key("time_step_s", T::number, "5e-4", "s",
                            "nominal time step; cut to land on contact events; default 5e-4, or run.band's",
                            closed(1e-6, "1e-6"), closed(1e-2, "1e-2"))),
          key("integrator", T::string, "\"hht\"", "", "time integrator", {}, {}, {"hht", "newmark", "generalized_alpha"}),
          key("hht_alpha", T::number, "-0.05", "", "HHT alpha", closed(-1.0 / 3.0, "-1/3"), closed(0.0, "0")),
          key("rho_infinity", T::number, "0.8", "", "generalized-alpha spectral radius", closed(0.0, "0"),
           closed(1.0, "1")),
          key("contact_tolerance_m", T::number, "1e-6", "m",
           "|delta| at located contact separations and re-attachments", open(0.0, "0"), closed(1e-3, "1e-3")),
          key("newton_tolerance_m", T::number, "1e-7", "m", "Newton correction ending a step", open(0.0, "0"),
           closed(1e-5, "1e-5")),
          key("formulation", T::string, "\"nonlinear\"", "",
           "\"nonlinear\" (full ANCF) or \"linearised\" (wires linear about the shape-found state, droppers "
           "piecewise linear, contact nonlinear: one linear solve per step, the fast path)",
           {}, {}, {"nonlinear", "linearised"}),
          key("precision", T::string, "\"double\"", "",
           "storage of the fast path's matrices: \"double\", or \"mixed\" (the factor of the iteration "
           "matrix and the packed M and C rounded to float, K and every product and sum in double: statistics "
           "within about 1e-6 relative of double; on the seed case at 0-200 Hz 6-8 % faster with constant damping, "
           "12-18 % with element-wise (spatial) damping; ADR 0006); "
           "\"mixed\" needs run.formulation = \"linearised\"",
           {}, {}, {"double", "mixed"}),
          key("planar", T::boolean, "false", "",
           "hold lateral (y) DOFs at the lifted static state: the (x, z) reduction, exact without stagger, an "
           "approximation with it"),
          key("messenger_end", T::string, "\"tensioner\"", "",
           "diagnostic: \"fixed\" holds the messenger's tensioning device at its static position during the run "
           "(a fixed termination instead of a constant-force one; docs/validation.md)",
           {}, {}, {"tensioner", "fixed"}),
          key("uplift_points_m", T::numbers, "[]", "m",
           "contact-wire points whose uplift is recorded besides the steady arms"),
          key("output_csv", T::boolean, "false", "", "also write series.csv beside series.h5"),
          key("vtk_every_s", T::number, "0.0", "s", "ParaView time series (vtk/run.pvd) every this many seconds; 0: none",
           closed(0.0, "0"), {}, {}, "must be 0 (no ParaView output) or >= 1e-3 s"),
          key("vtk_scale", T::number, "20.0", "", "displacement exaggeration of the ParaView snapshots", open(0.0, "0"),
           closed(1e6, "1e6")),
          key("pantograph", T::table_array, "", "", "the pantographs, [[run.pantograph]] (below)"),
      });
  return table;
}

const ParameterTable& pantograph_parameters() {
  static const ParameterTable table(
      "run.pantograph", "one entry per pantograph; default: one EN 50318:2002 pantograph at the first span's end",
      {
          key("model", T::string, "\"en50318-2002\"", "", "preset: \"en50318-2002\" (2 masses) or \"dsa380\" (3 masses)"),
          key("start_m", T::number, "", "m",
           "contact position at t = 0; default: the end of the first span; required after the first pantograph", {},
           {}, {}, "", "60.0"),
          key("masses_kg", T::numbers, "", "kg", "override of the preset's masses, head first", {}, {}, {}, "",
           "[7.2, 15.0]"),
          key("stiffness_N_per_m", T::numbers, "", "N/m", "override: head-frame, frame-ground stiffness", {}, {}, {},
           "", "[4200.0, 50.0]"),
          key("damping_Ns_per_m", T::numbers, "", "N·s/m", "override: dampers, as stiffness_N_per_m", {}, {}, {}, "",
           "[10.0, 90.0]"),
          key("static_force_N", T::number, "", "N", "override: static uplift on the lowest mass", {}, {}, {}, "",
           "120.0"),
          key("aero_a0_N", T::number, "", "N", "override: F_aero = a0 + a1·v + a2·v², v in km/h", {}, {}, {}, "",
           "0.0"),
          key("aero_a1_N_per_kmh", T::number, "", "N/(km/h)", "override: a1", {}, {}, {}, "", "0.0"),
          key("aero_a2_N_per_kmh2", T::number, "", "N/(km/h)²", "override: a2", {}, {}, {}, "", "0.0"),
          key("contact_stiffness_N_per_m", T::number, "", "N/m", "override: penalty contact stiffness k_s", {}, {}, {},
           "", "50000.0"),
          key("preload", T::string, "\"start_point\"", "",
           "where the spring to ground is unloaded: \"start_point\" (the static state at start_m: the contact force "
           "at rest is the uplift force) or \"unloaded_wire\" (where the head touches the unloaded wire: the "
           "spring also carries the wire's static lift, about 3 N less in EN 50318:2002; docs/validation.md)",
           {}, {}, {"start_point", "unloaded_wire"}),
          key("lower_at_m", T::number, "", "m",
           "lower the pantograph here: its uplift force reverses over 0.2 s, the head drops and the catenary "
           "vibrates freely; default: never",
           {}, {}, {}, "", "400.0"),
      },
      TableForm::array);
  return table;
}

const ParameterTable& damping_parameters() {
  static const ParameterTable table(
      "damping", "catenary damping",
      {
          key("model", T::string, "\"constant\"", "",
           "\"constant\": Rayleigh C = alpha·M + beta·K, K at the static state; \"spatial\": alpha, beta per element "
           "node from smoothing splines of measured values (seed Eq. 13-14); \"stochastic\": one sample of the "
           "Gaussian per-point model (seed, sample)",
           {}, {}, {"constant", "spatial", "stochastic"}),
          key("alpha_per_s", T::number, fmt::format("{}", damping::kDefaultAlpha_per_s), "1/s",
           "Rayleigh alpha, EN 50318:2018", closed(0.0, "0")),
          key("beta_s", T::number, fmt::format("{}", damping::kDefaultBeta_s), "s", "Rayleigh beta, EN 50318:2018",
           closed(0.0, "0")),
          key("measurements", T::string, "", "",
           "spatial, stochastic: CSV of measured alpha, beta: wire,point,eta,passage,alpha_per_s,beta_s (a row per "
           "passage) or wire,point,eta,alpha_mean_per_s,alpha_std_per_s,beta_mean_s,beta_std_s (a row per point), "
           "either with an optional last column weight; a relative path is also looked up beside the input file",
           {}, {}, {}, "", "\"damping.csv\""),
          key("smoothing_p", T::number, "", "", "spatial: spline smoothing p; default: csaps' rule", closed(0.0, "0"),
           closed(1.0, "1"), {}, "", "0.99"),
          key("spline_weights", T::string, "\"stated\"", "",
           "spatial: \"stated\" (the weight column, else 1) or \"inverse_variance\" (1/sigma²)", {}, {},
           {"stated", "inverse_variance"}),
          key("symmetric_part", T::boolean, "false", "", "spatial: use (C + Cᵀ)/2 (symmetric solver) instead of C"),
          key("pin_supports", T::boolean, "true", "",
           "spatial, stochastic: the profile passes through the support point's value at both ends of the span "
           "(weight 1e8: continuous from span to span); false: the plain smoothing spline of the seed's Eq. 13, the "
           "support point with its stated weight at both ends"),
          key("seed", T::integer, "1", "", "stochastic: campaign seed (ancat mc --seed)", closed(0.0, "0"),
           open(9.007e15, "9.007e15"), {}, "must be an integer >= 0"),
          key("sample", T::integer, "0", "", "stochastic: sample index; replays sample k of an ancat mc campaign",
           closed(0.0, "0"), open(9.007e15, "9.007e15"), {}, "must be an integer >= 0"),
          key("distribution", T::string, "\"truncated_normal\"", "",
           "stochastic: per-point alpha, beta: \"truncated_normal\" (at 0) or \"lognormal\"", {}, {},
           {"truncated_normal", "lognormal"}),
      });
  return table;
}

const ParameterTable& analysis_parameters() {
  static const ParameterTable table(
      "analysis", "contact-force statistics of ancat run",
      {
          key("spans", T::numbers, "", "",
           "section: first and last span (0-based); default: all but the first and last", {}, {}, {}, "",
           "[1, 8]"),
          key("range_m", T::numbers, "", "m", "or the section as track positions; overrides spans", {}, {}, {}, "",
           "[100.0, 400.0]"),
          key("cutoffs_Hz", T::numbers, "[20.0, 200.0]", "Hz",
           "zero-phase low-pass cut-offs; a cut-off above 0.45/dt is skipped (with a warning)", closed(0.1, "0.1"),
           closed(1000.0, "1000"), {}, "cut-offs must be in [0.1, 1000] Hz (the filter's start-up padding is 3/cut-off s)"),
          key("filter_order", T::integer, "4", "", "Butterworth order, applied forward and backward (-6 dB at the "
                                                 "cut-off)",
           closed(1.0, "1"), closed(10.0, "10")),
      });
  return table;
}

std::set<std::string> run_dotted_keys() {
  std::set<std::string> keys;
  for (const ParameterTable* table : {&run_parameters(), &damping_parameters(), &analysis_parameters()})
    keys.merge(table->dotted_keys());
  return keys;
}

std::string run_template() {
  std::string out;
  for (const ParameterTable* table :
       {&run_parameters(), &pantograph_parameters(), &damping_parameters(), &analysis_parameters()})
    out += "\n" + table->toml_template();
  return out;
}

std::string run_reference() {
  std::string out;
  for (const ParameterTable* table :
       {&run_parameters(), &pantograph_parameters(), &damping_parameters(), &analysis_parameters()})
    out += table->markdown();
  return out;
}

}  // namespace ancat::io
