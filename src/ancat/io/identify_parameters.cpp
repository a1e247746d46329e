#include "ancat/io/identify_parameters.hpp"

namespace ancat::io {

namespace {
using T = ParameterType;
}  // namespace

const ParameterTable& identify_parameters() {
  static const ParameterTable table(
      "identify", "identification of alpha, beta from uplift records (ancat identify; seed Section III)",
      {with_choices(parameter("method", T::string, "\"era\"", "",
                              "\"era\" (free decay after the passage), \"cov-ssi\" (output covariances) or "
                              "\"cov-ssi-decay\" (covariances of the decay)"),
                    {"era", "cov-ssi", "cov-ssi-decay"}),
       parameter("time_column", T::string, "\"time_s\"", "", "time column of the records"),
       optional_parameter("window_s", T::numbers, "[2.0, 12.0]", "s",
                          "analysis window [t0, t1] of every record; default: found from the threshold"),
       bounded(parameter("threshold", T::number, "0.3", "",
                         "free decay starts when the envelope falls below this share of its peak"),
               open_bound(0.0, "0"), open_bound(1.0, "1")),
       bounded(parameter("guard_s", T::number, "1.0", "s", "time skipped after the threshold crossing"),
               closed_bound(0.0, "0"), {}),
       bounded(parameter("rate_Hz", T::number, "100.0", "Hz", "decimated sampling rate"), open_bound(0.0, "0"), {}),
       optional_parameter("cutoff_Hz", T::number, "40.0", "Hz",
                          "anti-alias low-pass before decimation, in (0, rate_Hz / 2); default: 0.4·rate_Hz"),
       bounded(parameter("filter_order", T::integer, "8", "", "Butterworth order of that low-pass"),
               closed_bound(1.0, "1"), closed_bound(12.0, "12"), "must be 1 to 12"),
       parameter("frequency_range_Hz", T::numbers, "[0.5, 20.0]", "Hz",
                 "modes kept: [f_min, f_max], f_max below rate_Hz / 2"),
       bounded(parameter("min_order", T::integer, "2", "", "lowest model order of the stabilisation diagram"),
               closed_bound(1.0, "1"), {}, "must be >= 1"),
       bounded(parameter("max_order", T::integer, "40", "", "highest model order (>= min_order)"),
               closed_bound(1.0, "1"), closed_bound(1000.0, "1000"),
               "must be 1 to 1000 (each order is an eigenproblem of its size)"),
       bounded(parameter("order_step", T::integer, "2", "", "order increment"), closed_bound(1.0, "1"), {},
               "must be >= 1"),
       bounded(parameter("block_rows", T::integer, "0", "", "block rows of the Hankel/Toeplitz matrix; 0: automatic"),
               closed_bound(0.0, "0"), {}, "must be >= 0 (0: automatic)"),
       bounded(parameter("frequency_tolerance", T::number, "0.01", "", "stable pole: |df|/f below this"),
               open_bound(0.0, "0"), {}),
       bounded(parameter("damping_tolerance", T::number, "0.05", "", "stable pole: |dzeta|/zeta below this"),
               open_bound(0.0, "0"), {}),
       bounded(parameter("min_mac", T::number, "0.98", "", "stable pole: MAC with the previous order's pole"),
               closed_bound(0.0, "0"), closed_bound(1.0, "1")),
       bounded(parameter("max_damping", T::number, "0.1", "", "zeta above this is not a catenary mode"),
               open_bound(0.0, "0"), open_bound(1.0, "1")),
       bounded(parameter("min_stable_fraction", T::number, "0.3", "", "share of the orders a mode must be stable in"),
               open_bound(0.0, "0"), closed_bound(1.0, "1")),
       with_choices(parameter("rayleigh_weights", T::string, "\"uniform\"", "",
                              "fit of alpha, beta to the modes: \"uniform\" or \"scatter\" (weights from the "
                              "passages' scatter)"),
                    {"uniform", "scatter"}),
       parameter("joint", T::boolean, "false", "", "identify all channels of a passage together"),
       parameter("channel", T::table_array, "", "", "the measured points, [[identify.channel]]"),
       parameter("passage", T::table_array, "", "", "the records, [[identify.passage]]")});
  return table;
}

const ParameterTable& identify_channel_parameters() {
  static const ParameterTable table(
      "identify.channel", "one entry per measured point (at least one)",
      {optional_parameter("column", T::string, "\"contact_SA\"", "", "column name in the records", true),
       optional_parameter("point", T::string, "\"SA\"", "", "point name; default: the column"),
       with_choices(parameter("wire", T::string, "\"contact\"", "", "wire of the point"),
                    {"contact", "messenger", "stitch"}),
       bounded(optional_parameter("eta", T::number, "0.0", "", "normalised position in the span", true),
               closed_bound(0.0, "0"), closed_bound(1.0, "1"))},
      TableForm::array);
  return table;
}

const ParameterTable& identify_passage_parameters() {
  static const ParameterTable table(
      "identify.passage", "one entry per record (at least one)",
      {optional_parameter("file", T::string, "\"passage-1.csv\"", "",
                          "CSV or HDF5 record; relative to the input file", true),
       optional_parameter("name", T::string, "\"1\"", "", "passage name; default: its number"),
       optional_parameter("window_s", T::numbers, "[2.0, 12.0]", "s", "this record's window, overrides [identify]'s")},
      TableForm::array);
  return table;
}

std::string identify_reference() {
  return identify_parameters().markdown() + identify_channel_parameters().markdown() +
         identify_passage_parameters().markdown();
}

}  // namespace ancat::io
