// The viewer's layer toggles: named groups of Scene roles (boundary, samples, quads, front,
// candidates, circumcircles, triangles, labels) and the roles a set of toggles hides, for the
// core's filter_scene (io/lesson.hpp) before the Scene is drawn or exported. Presentation only;
// no paper equation.
#pragma once
#include "scene/scene.hpp"

#include <set>
#include <string>
#include <vector>

namespace hymesh::viewer {

struct LayerGroup {
  const char* name;   // script name: "boundary", "samples", ...
  const char* label;  // shown in the Layers panel
  std::vector<Role> roles;
};

// All groups in panel order; every Role except Highlight belongs to exactly one.
const std::vector<LayerGroup>& layer_groups();
// Index into layer_groups(), or -1 for an unknown name.
int find_layer(const std::string& name);
// Comma-separated list of the names, for error messages.
std::string layer_name_list();

class LayerSet {
 public:
  LayerSet();
  bool on(int group) const { return on_[size_t(group)]; }
  void set(int group, bool value) { on_[size_t(group)] = value; }
  bool role_visible(Role r) const;
  bool labels_on() const;
  // The roles of the groups switched off.
  std::set<Role> hidden_roles() const;

 private:
  std::vector<bool> on_;
};

}  // namespace hymesh::viewer
