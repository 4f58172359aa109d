#include "urdf/urdf_tree.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "urdf/urdf_error.hpp"

namespace kinegen::urdf {

namespace {

std::string listed(const std::vector<std::string>& names) {
  std::string s;
  const size_t shown = std::min<size_t>(names.size(), 12);
  for (size_t i = 0; i < shown; ++i) s += (i ? ", " : "") + names[i];
  if (names.size() > shown) s += ", ... (" + std::to_string(names.size()) + " in all)";
  return s;
}

}  // namespace

UrdfChain extract_chain(const UrdfXml& x, const std::string& base_arg, const std::string& tip_arg) {
  std::map<std::string, int> link;  // name -> index
  for (size_t i = 0; i < x.links.size(); ++i) link[x.links[i].name] = static_cast<int>(i);
  std::vector<int> parent_joint(x.links.size(), -1);
  std::vector<int> children(x.links.size(), 0);
  for (size_t j = 0; j < x.joints.size(); ++j) {
    const auto& jt = x.joints[j];
    for (const auto* l : {&jt.parent, &jt.child})
      if (!link.count(*l))
        throw UrdfError(x.file, jt.line,
                        "joint '" + jt.name + "' names link '" + *l + "', which no <link> defines");
    const int c = link[jt.child];
    if (parent_joint[c] >= 0)
      throw UrdfError(x.file, jt.line,
                      "link '" + jt.child + "' has two parent joints ('" +
                          x.joints[parent_joint[c]].name + "' and '" + jt.name +
                          "'); a URDF is a tree");
    parent_joint[c] = static_cast<int>(j);
    ++children[link[jt.parent]];
  }
  auto parent_link = [&](int l) { return link[x.joints[parent_joint[l]].parent]; };
  // The path to the root; a cycle never reaches one.
  auto ancestors = [&](int l) {
    std::vector<int> path{l};
    while (parent_joint[path.back()] >= 0) {
      path.push_back(parent_link(path.back()));
      if (path.size() > x.links.size())
        throw UrdfError(
            x.file, x.joints[parent_joint[l]].line,
            "the joints above link '" + x.links[l].name + "' form a cycle; a URDF is a tree");
    }
    return path;
  };
  for (size_t l = 0; l < x.links.size(); ++l) ancestors(static_cast<int>(l));
  if (x.links.empty()) throw UrdfError(x.file, x.line, "the robot has no <link>");
  auto find = [&](const std::string& name, const char* what) {
    auto it = link.find(name);
    if (it == link.end()) {
      std::vector<std::string> names;
      for (const auto& l : x.links) names.push_back(l.name);
      throw UrdfError(x.file, x.line,
                      std::string(what) + " link '" + name + "' is not a link of robot '" + x.name +
                          "' (links: " + listed(names) + ")");
    }
    return it->second;
  };
  int base = -1, tip = -1;
  if (base_arg.empty()) {
    std::vector<std::string> roots;
    for (size_t l = 0; l < x.links.size(); ++l)
      if (parent_joint[l] < 0) roots.push_back(x.links[l].name), base = static_cast<int>(l);
    if (roots.size() != 1)
      throw UrdfError(x.file, x.line,
                      "several root links (" + listed(roots) + "): choose one with --base LINK");
  } else {
    base = find(base_arg, "--base");
  }
  if (tip_arg.empty()) {
    std::vector<std::string> leaves;
    for (size_t l = 0; l < x.links.size(); ++l)
      if (children[l] == 0) leaves.push_back(x.links[l].name), tip = static_cast<int>(l);
    if (leaves.size() != 1)
      throw UrdfError(
          x.file, x.line,
          "several leaf links (" + listed(leaves) + "): choose the tip with --tip LINK");
  } else {
    tip = find(tip_arg, "--tip");
  }
  if (base == tip)
    throw UrdfError(x.file, x.links[base].line,
                    "base and tip are the same link '" + x.links[base].name +
                        "'; the chain needs at least one joint");
  const auto up_path = ancestors(base), down_path = ancestors(tip);
  const std::set<int> above_tip(down_path.begin(), down_path.end());
  size_t k = 0;
  while (k < up_path.size() && !above_tip.count(up_path[k])) ++k;
  if (k == up_path.size())
    throw UrdfError(
        x.file, x.line,
        "links '" + x.links[base].name + "' and '" + x.links[tip].name + "' are in separate trees");
  const int common = up_path[k];
  UrdfChain ch;
  ch.base = x.links[base].name;
  ch.tip = x.links[tip].name;
  for (size_t i = 0; i < k; ++i) {
    const int j = parent_joint[up_path[i]];
    if (x.joints[j].type != "fixed")
      throw UrdfError(x.file, x.joints[j].line,
                      "the chain from '" + ch.base + "' to '" + ch.tip + "' would climb through " +
                          x.joints[j].type + " joint '" + x.joints[j].name +
                          "' (from its child to its parent); only fixed joints can be climbed: "
                          "choose a base above it");
    ch.up.push_back(j);
  }
  for (size_t i = 0; down_path[i] != common; ++i) ch.down.push_back(parent_joint[down_path[i]]);
  std::reverse(ch.down.begin(), ch.down.end());
  std::set<int> on(ch.up.begin(), ch.up.end());
  on.insert(ch.down.begin(), ch.down.end());
  std::set<std::string> links_on{ch.base, ch.tip};
  for (int j : on) links_on.insert(x.joints[j].parent), links_on.insert(x.joints[j].child);
  for (size_t j = 0; j < x.joints.size(); ++j)
    if (!on.count(static_cast<int>(j))) ch.ignored_joints.push_back(x.joints[j].name);
  for (const auto& l : x.links)
    if (!links_on.count(l.name)) ch.ignored_links.push_back(l.name);
  return ch;
}

}  // namespace kinegen::urdf
