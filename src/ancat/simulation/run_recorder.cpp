#include "ancat/simulation/run_recorder.hpp"

namespace ancat::simulation {

RunRecorder::RunRecorder(const ShapedCatenary& shaped, const contact::ContactWire& wire,
                         const InteractionProblem& problem, const std::vector<double>& uplift_points_m,
                         RunResult& result)
    : system_(shaped.system), wire_(wire), problem_(problem), result_(result) {
  const std::size_t pantographs = problem.pantographs().size();
  result.x_m.assign(pantographs, {});
  result.force_N.assign(pantographs, {});
  result.head_z_m.assign(pantographs, {});
  result.pantograph_displacement_m.resize(pantographs);
  for (std::size_t p = 0; p < pantographs; ++p)
    result.pantograph_displacement_m[p].assign(static_cast<std::size_t>(problem.pantographs()[p].spec.size()), {});
  for (double x : uplift_points_m) {
    uplift_points_.push_back(wire.locate(x));
    uplift_points_z0_.push_back(wire.height(uplift_points_.back(), shaped.shape.q));
  }
  result.uplift_points_x_m = uplift_points_m;
  result.point_uplift_m.assign(uplift_points_.size(), {});
  result.support_uplift_m.assign(shaped.catenary.supports.size(), {});
  for (const auto& support : shaped.catenary.supports) {
    registration_z_.push_back(system_.dofs().dof(support.registration_node, 2));
    registration_z0_.push_back(shaped.shape.q(registration_z_.back()));
  }
}

void RunRecorder::record(const dynamics::State& s) {
  result_.t_s.push_back(s.t);
  for (std::size_t p = 0; p < result_.x_m.size(); ++p) {
    result_.x_m[p].push_back(problem_.contact_x(p, s.t));
    result_.force_N[p].push_back(problem_.contact_force(p, s.t, s.q));
    result_.head_z_m[p].push_back(problem_.head_height(p, s.q));
    for (std::size_t m = 0; m < result_.pantograph_displacement_m[p].size(); ++m)
      result_.pantograph_displacement_m[p][m].push_back(s.q(problem_.pantograph_offset(p) + static_cast<Index>(m)));
  }
  for (std::size_t k = 0; k < uplift_points_.size(); ++k)
    result_.point_uplift_m[k].push_back(wire_.height(uplift_points_[k], s.q) - uplift_points_z0_[k]);
  for (std::size_t k = 0; k < registration_z_.size(); ++k)
    result_.support_uplift_m[k].push_back(s.q(registration_z_[k]) - registration_z0_[k]);
  int slack = 0;
  const auto& cables = system_.mesh().cables;
  for (Index c = 0; c < static_cast<Index>(cables.size()); ++c)
    slack += cables[static_cast<std::size_t>(c)].element.is_slack(system_.cable_coordinates(c, s.q)) ? 1 : 0;
  result_.slack_droppers.push_back(slack);
}

}  // namespace ancat::simulation
