// Layer groups of the viewer and the roles they hide (see layers.hpp). No paper equation.
#include "viewer/session/layers.hpp"

#include <algorithm>

namespace hymesh::viewer {

const std::vector<LayerGroup>& layer_groups() {
  static const std::vector<LayerGroup> groups = {
      {"boundary", "Boundary curves", {Role::Boundary, Role::OuterCurve, Role::Corner}},
      // The B-splines' control polygons and knots: lesson 2's subject, clutter on a whole profile.
      {"construction", "B-spline construction", {Role::ControlPolygon, Role::Knot}},
      {"samples", "Boundary samples", {Role::Sample, Role::NewPoint}},
      {"quads", "Quadrilaterals", {Role::Quad}},
      {"front", "Advancing front", {Role::FrontEdge, Role::ActiveEdge}},
      {"candidates", "Candidates, proximity", {Role::Candidate, Role::Accepted, Role::Rejected, Role::ProximityCircle}},
      {"circumcircles", "Circumcircles, cavity", {Role::Circumcircle, Role::Cavity, Role::Located}},
      {"triangles", "Triangles", {Role::Triangle, Role::NewTriangle}},
      {"labels", "Node numbers, labels", {Role::Label}},
      // h(x, y) as a colour map (sizing/density_field.hpp): built only while the layer is on.
      {"density", "Density h(x, y)", {Role::Density}},
  };
  return groups;
}

int find_layer(const std::string& name) {
  const auto& g = layer_groups();
  for (size_t i = 0; i < g.size(); ++i)
    if (name == g[i].name) return int(i);
  return -1;
}

std::string layer_name_list() {
  std::string out;
  for (const auto& g : layer_groups()) out += (out.empty() ? "" : ", ") + std::string(g.name);
  return out;
}

LayerSet::LayerSet() : on_(layer_groups().size(), true) {
  set(find_layer("labels"), false);  // numbers clutter a fine mesh; opt in
  set(find_layer("density"), false);  // colours under everything: opt in
}

bool LayerSet::role_visible(Role r) const {
  const auto& g = layer_groups();
  for (size_t i = 0; i < g.size(); ++i)
    if (std::find(g[i].roles.begin(), g[i].roles.end(), r) != g[i].roles.end()) return on_[i];
  return true;  // Highlight and any role added later stay visible
}

bool LayerSet::labels_on() const { return on(find_layer("labels")); }

std::set<Role> LayerSet::hidden_roles() const {
  std::set<Role> hidden;
  const auto& g = layer_groups();
  for (size_t i = 0; i < g.size(); ++i)
    if (!on_[i]) hidden.insert(g[i].roles.begin(), g[i].roles.end());
  return hidden;
}

}  // namespace hymesh::viewer
