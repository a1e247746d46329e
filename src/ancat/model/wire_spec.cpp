#include "ancat/model/wire_spec.hpp"

#include <cmath>

namespace ancat::model {

std::vector<SpecProblem> validate(const WireSpec& spec) {
  std::vector<SpecProblem> problems;
  auto positive = [&](double value, const char* key) {
    if (!(std::isfinite(value) && value > 0.0)) problems.push_back({key, "must be a finite number > 0"});
  };
  positive(spec.span_length_m, "wire.span_length_m");
  positive(spec.tension_N, "wire.tension_N");
  positive(spec.mass_per_length_kg_per_m, "wire.mass_per_length_kg_per_m");
  positive(spec.axial_stiffness_N, "wire.axial_stiffness_N");
  if (!(std::isfinite(spec.bending_stiffness_Nm2) && spec.bending_stiffness_Nm2 >= 0.0))
    problems.push_back({"wire.bending_stiffness_Nm2", "must be a finite number >= 0"});
  if (std::isfinite(spec.tension_N) && std::isfinite(spec.axial_stiffness_N) &&
      spec.tension_N >= 0.1 * spec.axial_stiffness_N)
    problems.push_back({"wire.tension_N", "must be below 10 % of wire.axial_stiffness_N (small strain)"});
  if (spec.element_count < 2 || spec.element_count % 2 != 0 || spec.element_count > 1000000)
    problems.push_back({"mesh.element_count", "must be an even integer in [2, 1000000]"});
  if (!std::isfinite(spec.point_load_N)) problems.push_back({"load.force_N", "must be a finite number"});
  if (!(std::isfinite(spec.point_load_position_m) && spec.point_load_position_m >= 0.0 &&
        spec.point_load_position_m <= spec.span_length_m))
    problems.push_back({"load.position_m", "must lie within [0, wire.span_length_m]"});
  if (spec.mode_count < 0 || spec.mode_count > 200)
    problems.push_back({"modal.mode_count", "must be an integer in [0, 200]"});
  return problems;
}

}  // namespace ancat::model
