#include "ancat/io/band_preset.hpp"

#include "ancat/io/run_parameters.hpp"

namespace ancat::io {

std::optional<BandPreset> band_preset(const ConfigDocument& document) {
  const ConfigSection run = document.root().section("run");
  if (!run.contains("band")) return std::nullopt;
  const std::string name = run_parameters().string(run, "band");
  if (name == "20Hz") return BandPreset{name, 0.25, 0.25, 5e-4};
  return BandPreset{name, 0.25, 0.1, 1e-4};  // "200Hz" (the table allows no other)
}

}  // namespace ancat::io
