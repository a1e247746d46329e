#include "ancat/mesh/catenary_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ancat/core/error.hpp"
#include "ancat/mesh/wire_mesh.hpp"

namespace ancat::mesh {

namespace {

constexpr double kCoincident = 1e-6;  // m: breakpoints closer than this are the same point

std::vector<double> sorted_unique(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  std::vector<double> out;
  for (double v : values)
    if (out.empty() || v - out.back() > kCoincident) out.push_back(v);
  return out;
}

/// Index of the node with x ≈ `x` in `xs` (ascending), or −1.
Index find_x(const std::vector<double>& xs, double x) {
  const auto it = std::lower_bound(xs.begin(), xs.end(), x - kCoincident);
  if (it == xs.end() || std::abs(*it - x) > kCoincident) return -1;
  return static_cast<Index>(it - xs.begin());
}

/// Span containing x and the local coordinate.
std::pair<std::size_t, double> locate(const model::CatenarySpec& spec, double x) {
  std::size_t span = 0;
  while (span + 1 < spec.spans.size() && x > spec.support_x(span + 1)) ++span;
  return {span, x - spec.support_x(span)};
}

double stagger_at(const model::CatenarySpec& spec, double x) {
  const auto [span, local] = locate(spec, x);
  const double xi = local / spec.spans[span].length_m;
  return spec.supports[span].stagger_m * (1.0 - xi) + spec.supports[span + 1].stagger_m * xi;
}

double messenger_height(const model::SupportSpec& s) {
  return s.contact_wire_height_m + s.system_height_m;
}

/// Parabolic first guess of the messenger: it carries both wires' weight.
double messenger_guess(const model::CatenarySpec& spec, double x) {
  const auto [span, local] = locate(spec, x);
  const double length = spec.spans[span].length_m;
  const double xi = local / length;
  const double weight =
      (spec.contact.mass_per_length_kg_per_m + spec.messenger.mass_per_length_kg_per_m) * standard_gravity;
  const double sag = spec.gravity ? weight * length * length / (8.0 * spec.messenger.tension_N) : 0.0;
  const double h0 = messenger_height(spec.supports[span]);
  const double h1 = messenger_height(spec.supports[span + 1]);
  return h0 + (h1 - h0) * xi - 4.0 * sag * xi * (1.0 - xi);
}

/// Adds ANCF nodes at `points` (slopes along the polyline scaled by the stretch) and the beams
/// between them; returns node and beam indices.
void add_wire(Mesh& mesh, const std::vector<Vec3>& points, int wire, const model::WireProperties& properties,
              double stretch, std::vector<Index>& nodes, std::vector<Index>& beams, Index first_shared = -1,
              Index last_shared = -1) {
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 ahead = points[std::min(i + 1, n - 1)];
    const Vec3 behind = points[i == 0 ? 0 : i - 1];
    Node node;
    node.kind = NodeKind::ancf;
    node.position = points[i];
    node.slope = stretch * (ahead - behind).normalized();
    node.wire = wire;
    if (i == 0) node.shares_position_with = first_shared;
    if (i + 1 == n) node.shares_position_with = last_shared;
    nodes.push_back(mesh.add_node(node));
  }
  const elements::AncfBeamSection section{properties.axial_stiffness_N, properties.bending_stiffness_Nm2,
                                          properties.mass_per_length_kg_per_m * stretch};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double chord = (points[i + 1] - points[i]).norm();
    beams.push_back(static_cast<Index>(mesh.beams.size()));
    mesh.beams.push_back({elements::AncfBeam(section, chord / stretch), {nodes[i], nodes[i + 1]}});
  }
}

/// The contact wire's weight moved to its attachment points (model::CatenarySpec::
/// contact_weight_at_attachments): each beam's weight ρA·L0·g goes to the attachment points on
/// either side of its middle by the lever rule (the reactions of a straight wire between them), as
/// ramped nodal loads like gravity, and the beam carries no gravity load of its own.
void lump_contact_weight(CatenaryMesh& result) {
  Mesh& mesh = result.mesh;
  std::vector<std::size_t> attached;  // positions in contact_nodes, ascending
  std::vector<bool> is_attached(result.contact_nodes.size(), false);
  auto mark = [&](Index node) {
    for (std::size_t i = 0; i < result.contact_nodes.size(); ++i)
      if (result.contact_nodes[i] == node) is_attached[i] = true;
  };
  for (const DropperInMesh& d : result.droppers) mark(d.lower_node);
  for (const SupportInMesh& s : result.supports) mark(s.registration_node);
  for (std::size_t i = 0; i < is_attached.size(); ++i)
    if (is_attached[i]) attached.push_back(i);
  const auto x_of = [&](std::size_t i) {
    return mesh.nodes[static_cast<std::size_t>(result.contact_nodes[i])].position.x();
  };
  std::vector<double> load(attached.size(), 0.0);
  std::size_t a = 0;  // the attachment interval [attached[a], attached[a + 1]] holding beam k
  for (std::size_t k = 0; k < result.contact_beams.size(); ++k) {
    while (a + 2 < attached.size() && attached[a + 1] <= k) ++a;
    Placed<elements::AncfBeam, 2>& beam = mesh.beams[static_cast<std::size_t>(result.contact_beams[k])];
    const double weight = beam.element.section().mass_per_length * beam.element.unstrained_length() * standard_gravity;
    const double middle = 0.5 * (x_of(k) + x_of(k + 1));
    const double left = x_of(attached[a]), right = x_of(attached[a + 1]);
    const double share = std::clamp((middle - left) / (right - left), 0.0, 1.0);
    load[a] += weight * (1.0 - share);
    load[a + 1] += weight * share;
    elements::AncfBeamSection section = beam.element.section();
    section.weightless = true;
    beam.element = elements::AncfBeam(section, beam.element.unstrained_length());
  }
  for (std::size_t j = 0; j < attached.size(); ++j)
    mesh.loads.push_back({{result.contact_nodes[attached[j]], Component::z}, -load[j], true});
}

}  // namespace

MeshSize estimate_mesh_size(const model::CatenarySpec& spec) {
  // Each wire: one piece per target length plus one per breakpoint (supports, droppers, stitch
  // points) that cuts a piece short, and one node more than pieces.
  double droppers = 0.0, stitch_nodes = 0.0;
  for (const model::SpanSpec& span : spec.spans) droppers += static_cast<double>(span.dropper_positions_m.size());
  for (const model::SupportSpec& support : spec.supports)
    if (support.stitch_length_m > 0.0)
      stitch_nodes += support.stitch_length_m / spec.mesh.element_length_m +
                      static_cast<double>(support.stitch_dropper_offsets_m.size()) + 2.0;
  const double supports = static_cast<double>(spec.supports.size());
  const double length = spec.length();
  const double fine = spec.mesh.contact_fine_length(length);
  const double contact = fine / spec.mesh.contact_element_length_m + (length - fine) / spec.mesh.element_length_m +
                         supports + droppers + 2.0 * supports + 1.0 + (spec.mesh.contact_fine_range_m ? 4.0 : 0.0);
  const double messenger = length / spec.mesh.element_length_m + supports + droppers + 2.0 * supports + 1.0;
  MeshSize size;
  size.nodes = std::ceil(contact + messenger + stitch_nodes);
  size.elements = size.nodes + droppers + supports;
  size.dofs = 6.0 * size.nodes;
  return size;
}

std::vector<double> subdivide(const std::vector<double>& keys, double target) {
  std::vector<double> out;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const double gap = keys[k + 1] - keys[k];
    const int pieces = std::max(1, static_cast<int>(std::ceil(gap / target - 1e-9)));
    for (int p = 0; p < pieces; ++p) out.push_back(keys[k] + gap * p / pieces);
  }
  if (!keys.empty()) out.push_back(keys.back());
  return out;
}

namespace {

/// The fine range's end `edge` (m) moved outward — `direction` −1 for the lower end, +1 for the
/// upper — onto a breakpoint of `given` (ascending) within `snap`, or to `snap` from one that lies
/// just inside, so that no element is shorter than `snap` and the fine mesh covers the range given.
double outward_end(const std::vector<double>& given, double edge, int direction, double snap) {
  // outer: the nearest breakpoint at or beyond the end (outward), inner: the nearest one inside.
  const auto above = direction < 0 ? std::upper_bound(given.begin(), given.end(), edge)   // first > edge
                                   : std::lower_bound(given.begin(), given.end(), edge);  // first >= edge
  const bool has_above = above != given.end(), has_below = above != given.begin();
  const bool has_outer = direction < 0 ? has_below : has_above;
  const bool has_inner = direction < 0 ? has_above : has_below;
  if (!has_outer) return direction < 0 ? given.front() : given.back();  // beyond the line: its end
  const double outer = direction < 0 ? *(above - 1) : *above;
  if (std::abs(edge - outer) < snap || !has_inner) return outer;
  const double inner = direction < 0 ? *above : *(above - 1);
  if (std::abs(inner - edge) <= kCoincident) return inner;  // on the breakpoint
  if (std::abs(inner - edge) >= snap) return edge;
  const double moved = inner + direction * snap;
  return std::abs(moved - outer) < snap ? outer : moved;
}

}  // namespace

std::vector<double> subdivide_contact_wire(std::vector<double> keys, const model::MeshSpec& mesh) {
  if (!mesh.contact_fine_range_m) return subdivide(sorted_unique(std::move(keys)), mesh.contact_element_length_m);
  // A node where the element length changes, moved outward where a breakpoint lies within half an
  // element of it (no sliver element; the fine mesh covers at least the range given).
  const std::vector<double> given = sorted_unique(keys);
  const double snap = 0.5 * std::min(mesh.contact_element_length_m, mesh.element_length_m);
  const double lower = outward_end(given, (*mesh.contact_fine_range_m)[0], -1, snap);
  const double upper = outward_end(given, (*mesh.contact_fine_range_m)[1], +1, snap);
  keys.push_back(lower);
  keys.push_back(upper);
  const std::vector<double> breakpoints = sorted_unique(std::move(keys));
  std::vector<double> out;
  for (std::size_t k = 0; k + 1 < breakpoints.size(); ++k) {
    const double middle = 0.5 * (breakpoints[k] + breakpoints[k + 1]);
    const double target =
        middle >= lower && middle <= upper ? mesh.contact_element_length_m : mesh.element_length_m;
    const std::vector<double> piece = subdivide({breakpoints[k], breakpoints[k + 1]}, target);
    out.insert(out.end(), piece.begin(), piece.end() - 1);
  }
  out.push_back(breakpoints.back());
  return out;
}

CatenaryMesh discretize_catenary(const model::CatenarySpec& spec) {
  CatenaryMesh result;
  Mesh& mesh = result.mesh;
  mesh.gravity = spec.gravity ? Vec3(0.0, 0.0, -standard_gravity) : Vec3::Zero();
  result.contact_stretch = stretch_for_tension(spec.contact.tension_N, spec.contact.axial_stiffness_N);
  result.messenger_stretch = stretch_for_tension(spec.messenger.tension_N, spec.messenger.axial_stiffness_N);
  const std::size_t support_count = spec.supports.size();

  // Dropper table and which droppers hang from stitch wires.
  struct Planned {
    std::size_t span, index;
    double x, design_height;
    int stitch;  // index into stitch list, −1 for the messenger
  };
  std::vector<Planned> planned;
  std::vector<std::size_t> stitch_supports;
  for (std::size_t i = 0; i < support_count; ++i)
    if (spec.supports[i].stitch_length_m > 0.0) stitch_supports.push_back(i);
  for (std::size_t s = 0; s < spec.spans.size(); ++s)
    for (std::size_t d = 0; d < spec.spans[s].dropper_positions_m.size(); ++d) {
      const double local = spec.spans[s].dropper_positions_m[d];
      const double x = spec.support_x(s) + local;
      const double h0 = spec.supports[s].contact_wire_height_m,
                   h1 = spec.supports[s + 1].contact_wire_height_m;
      const double xi = local / spec.spans[s].length_m;
      const double height = h0 + (h1 - h0) * xi - spec.presag_at_dropper(s, d);
      int stitch = -1;
      for (std::size_t k = 0; k < stitch_supports.size(); ++k) {
        const model::SupportSpec& support = spec.supports[stitch_supports[k]];
        for (double offset : support.stitch_dropper_offsets_m)
          if (std::abs(spec.support_x(stitch_supports[k]) + offset - x) < 1e-3) stitch = static_cast<int>(k);
      }
      planned.push_back({s, d, x, height, stitch});
    }

  // Contact wire.
  std::vector<double> contact_keys;
  for (std::size_t i = 0; i < support_count; ++i) contact_keys.push_back(spec.support_x(i));
  for (const Planned& p : planned) contact_keys.push_back(p.x);
  const std::vector<double> contact_x = subdivide_contact_wire(contact_keys, spec.mesh);
  std::vector<Vec3> contact_points;
  for (double x : contact_x) {
    const auto [span, local] = locate(spec, x);
    contact_points.emplace_back(x, stagger_at(spec, x), spec.design_contact_height(span, local));
  }
  for (const Planned& p : planned)
    contact_points[static_cast<std::size_t>(find_x(contact_x, p.x))].z() = p.design_height;
  add_wire(mesh, contact_points, contact_wire, spec.contact, result.contact_stretch, result.contact_nodes,
           result.contact_beams);

  // Messenger wire.
  std::vector<double> messenger_keys;
  for (std::size_t i = 0; i < support_count; ++i) messenger_keys.push_back(spec.support_x(i));
  for (const Planned& p : planned)
    if (p.stitch < 0) messenger_keys.push_back(p.x);
  for (std::size_t i : stitch_supports) {
    messenger_keys.push_back(spec.support_x(i) - 0.5 * spec.supports[i].stitch_length_m);
    messenger_keys.push_back(spec.support_x(i) + 0.5 * spec.supports[i].stitch_length_m);
  }
  const std::vector<double> messenger_x =
      subdivide(sorted_unique(messenger_keys), spec.mesh.element_length_m);
  std::vector<Vec3> messenger_points;
  for (double x : messenger_x) messenger_points.emplace_back(x, 0.0, messenger_guess(spec, x));
  add_wire(mesh, messenger_points, messenger_wire, spec.messenger, result.messenger_stretch,
           result.messenger_nodes, result.messenger_beams);

  // Stitch wires: ends pinned to the messenger, straight first guess between them.
  if (!stitch_supports.empty())
    result.stitch_stretch = stretch_for_tension(spec.stitch.tension_N, spec.stitch.axial_stiffness_N);
  std::vector<std::vector<double>> stitch_x;
  for (std::size_t k = 0; k < stitch_supports.size(); ++k) {
    const std::size_t i = stitch_supports[k];
    const double xs = spec.support_x(i), half = 0.5 * spec.supports[i].stitch_length_m;
    std::vector<double> keys{xs - half, xs, xs + half};
    for (double offset : spec.supports[i].stitch_dropper_offsets_m) keys.push_back(xs + offset);
    stitch_x.push_back(subdivide(sorted_unique(keys), spec.mesh.element_length_m));
    const Index first = result.messenger_nodes[static_cast<std::size_t>(find_x(messenger_x, xs - half))];
    const Index last = result.messenger_nodes[static_cast<std::size_t>(find_x(messenger_x, xs + half))];
    const Vec3 a = mesh.nodes[static_cast<std::size_t>(first)].position;
    const Vec3 b = mesh.nodes[static_cast<std::size_t>(last)].position;
    std::vector<Vec3> points;
    for (double x : stitch_x.back()) points.push_back(a + (b - a) * ((x - a.x()) / (b.x() - a.x())));
    StitchInMesh stitch;
    stitch.support = i;
    add_wire(mesh, points, stitch_wire, spec.stitch, result.stitch_stretch, stitch.nodes, stitch.beams, first,
             last);
    result.stitches.push_back(std::move(stitch));
  }

  // Droppers with their clamps.
  const model::DropperProperties& dp = spec.droppers;
  for (const Planned& p : planned) {
    DropperInMesh dropper;
    dropper.span = p.span;
    dropper.index = p.index;
    dropper.x_m = p.x;
    dropper.design_height_m = p.design_height;
    dropper.from_stitch = p.stitch >= 0;
    dropper.lower_node = result.contact_nodes[static_cast<std::size_t>(find_x(contact_x, p.x))];
    if (p.stitch >= 0) {
      const auto k = static_cast<std::size_t>(p.stitch);
      dropper.upper_node = result.stitches[k].nodes[static_cast<std::size_t>(find_x(stitch_x[k], p.x))];
    } else {
      dropper.upper_node = result.messenger_nodes[static_cast<std::size_t>(find_x(messenger_x, p.x))];
    }
    const Vec3 lower = mesh.nodes[static_cast<std::size_t>(dropper.lower_node)].position;
    const Node& upper_node = mesh.nodes[static_cast<std::size_t>(dropper.upper_node)];
    const Vec3 upper = upper_node.position;
    const double length = (upper - lower).norm();
    if (!(upper.z() > lower.z() + 0.05))
      throw core::NumericalError("dropper " + std::to_string(p.index) + " of span " + std::to_string(p.span) +
                                 " at x = " + std::to_string(p.x) +
                                 " m: the first-guess messenger is not above the contact wire");
    const double axial = dp.stiffness_N_per_m > 0.0 ? dp.stiffness_N_per_m * length : dp.axial_stiffness_N;
    dropper.design_stiffness_N_per_m = axial / length;
    // Start slightly taut: a dropper at exactly zero strain would be slack.
    const double strain =
        std::max(1e-5, spec.contact.mass_per_length_kg_per_m * standard_gravity * 5.0 / axial);
    dropper.cable = static_cast<Index>(mesh.cables.size());
    mesh.cables.push_back({elements::TensionOnlyCable({axial, dp.mass_per_length_kg_per_m},
                                                      length / (1.0 + strain), dp.slack_stiffness_ratio),
                           {dropper.lower_node, dropper.upper_node}});
    if (dp.contact_clamp_mass_kg > 0.0)
      mesh.masses.push_back({{dp.contact_clamp_mass_kg}, {dropper.lower_node}});
    const Index upper_owner =
        upper_node.shares_position_with >= 0 ? upper_node.shares_position_with : dropper.upper_node;
    if (dp.messenger_clamp_mass_kg > 0.0)
      mesh.masses.push_back({{dp.messenger_clamp_mass_kg}, {upper_owner}});
    result.droppers.push_back(dropper);
  }

  // Supports: steady arms (vertical spring, lateral fixed at the stagger), messenger supports.
  for (std::size_t i = 0; i < support_count; ++i) {
    const model::SupportSpec& s = spec.supports[i];
    SupportInMesh support;
    support.x_m = spec.support_x(i);
    support.contact_height_m = s.contact_wire_height_m;
    support.messenger_height_m = messenger_height(s);
    support.registration_node =
        result.contact_nodes[static_cast<std::size_t>(find_x(contact_x, support.x_m))];
    support.messenger_node =
        result.messenger_nodes[static_cast<std::size_t>(find_x(messenger_x, support.x_m))];
    support.registration_spring = static_cast<Index>(mesh.ground_springs.size());
    mesh.ground_springs.push_back({{support.registration_node, Component::z},
                                   {s.steady_arm_stiffness_N_per_m, support.contact_height_m}});
    mesh.fixed.push_back({support.registration_node, Component::y});
    if (s.steady_arm_mass_kg > 0.0)
      mesh.masses.push_back({{s.steady_arm_mass_kg}, {support.registration_node}});
    mesh.nodes[static_cast<std::size_t>(support.messenger_node)].position.z() = support.messenger_height_m;
    if (s.messenger_support == model::MessengerSupport::spring) {
      support.messenger_spring = static_cast<Index>(mesh.ground_springs.size());
      mesh.ground_springs.push_back({{support.messenger_node, Component::z},
                                     {s.messenger_support_stiffness_N_per_m, support.messenger_height_m}});
    } else {
      mesh.fixed.push_back({support.messenger_node, Component::z});
    }
    mesh.fixed.push_back({support.messenger_node, Component::y});
    result.supports.push_back(support);
  }

  if (spec.gravity && spec.contact_weight_at_attachments) lump_contact_weight(result);

  // Anchors at the first support, tensioning devices at the last.
  mesh.fixed.push_back({result.contact_nodes.front(), Component::x});
  mesh.fixed.push_back({result.messenger_nodes.front(), Component::x});
  mesh.loads.push_back({{result.contact_nodes.back(), Component::x}, spec.contact.tension_N, false});
  mesh.loads.push_back({{result.messenger_nodes.back(), Component::x}, spec.messenger.tension_N, false});
  return result;
}

}  // namespace ancat::mesh
