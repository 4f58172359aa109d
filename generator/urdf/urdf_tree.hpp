// The serial chain from a base link to a tip link in a URDF's tree: the fixed joints it climbs
// upward (from the base to the lowest common ancestor), then the joints down to the tip.
#pragma once

#include <string>
#include <vector>

#include "urdf/urdf_xml.hpp"

namespace kinegen::urdf {

struct UrdfChain {
  std::string base, tip;
  std::vector<int> up;    // joints climbed from base upward (all fixed), in that order
  std::vector<int> down;  // joints from the common ancestor down to tip
  std::vector<std::string> ignored_joints, ignored_links;
};

// base or tip empty: the root link, the only leaf (else an error listing the leaves).
UrdfChain extract_chain(const UrdfXml& x, const std::string& base, const std::string& tip);

}  // namespace kinegen::urdf
