// Fuzz harness: a damping-measurements CSV (passages or stated moments) through the reader and on
// into the damping models it feeds — the mean spatial profile and one stochastic sample on a
// fixed three-span line (issue #15).

#include "ancat/damping/damping_model.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/damping_data.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/toml_config.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr std::size_t max_input_bytes = 16 * 1024;

/// The line the models are built on: the EN 50318 example cut to three spans.
const ancat::model::CatenarySpec& line() {
  static const ancat::model::CatenarySpec spec =
      ancat::io::read_catenary_case(
          ancat::io::ConfigDocument::load(std::string(ANCAT_SOURCE_DIR) + "/examples/en50318-2002.toml",
                                          {"layout.span_count=3"}))
          .spec;
  return spec;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ancat;
  if (size > max_input_bytes) return 0;
  return fuzz::guarded([&] {
    const std::filesystem::path csv = fuzz::scratch_folder() / "measurements.csv";
    fuzz::write_file(csv, fuzz::text_of(data, size));
    const damping::DampingMeasurements read = io::read_damping_measurements(csv);
    for (const damping::MeasurementPoint& point : read.points) {
      fuzz::require_finite(point.eta, "eta of " + point.name);
      fuzz::require_finite(point.weight, "weight of " + point.name);
      for (double a : point.alpha) fuzz::require_finite(a, "alpha of " + point.name);
      for (double b : point.beta) fuzz::require_finite(b, "beta of " + point.name);
      fuzz::require_finite(point.alpha_moments().mean, "mean alpha of " + point.name);
      fuzz::require_finite(point.beta_moments().deviation, "sigma of beta of " + point.name);
    }
    // On into the models, as `ancat run` and `ancat mc` build them from [damping].
    for (const char* model : {"spatial", "stochastic"}) {
      const io::ConfigDocument document = io::ConfigDocument::parse(
          std::string("[damping]\nmodel = \"") + model + "\"\nmeasurements = \"measurements.csv\"\n",
          (fuzz::scratch_folder() / "damping.toml").string());
      const damping::DampingSpec spec = io::read_damping_spec(document);
      const auto built = damping::make_model(spec, line());
      if (!built) fuzz::finding("make_model returned nothing");
      const damping::DampingProfile profile = built->profile();
      for (damping::Wire wire : {damping::Wire::contact, damping::Wire::messenger, damping::Wire::stitch})
        for (int k = 0; k <= 20; ++k) {
          const assembly::NodeDamping at = profile.of(wire).at(0.05 * k);
          fuzz::require_finite(at.alpha, std::string(model) + " alpha profile");
          fuzz::require_finite(at.beta, std::string(model) + " beta profile");
        }
    }
  });
}
