// A URDF file's serial chain as the neutral arm model: each joint's origin as Tx Ty Tz Rz Ry Rx,
// then its motion (an axis +-x, +-y, +-z directly, any other axis as a constant rotation taking
// z to it, the motion about z, and back); fixed joints folded, mimic joints as further ops of
// their master. J is then in the base link's frame about the tip link's origin.
#pragma once

#include <string>

#include "model/arm_model.hpp"
#include "urdf/urdf_xml.hpp"

namespace kinegen::urdf {

struct UrdfOptions {
  std::string base, tip, name;  // empty: root link, only leaf, <robot name>
  double snap = 1e-9;           // radians (angles) and absolute (axis components); 0: off
};

bool is_urdf_path(const std::string& path);  // *.urdf, *.xacro (refused with advice)

ArmModel urdf_arm_model(const std::string& path, const UrdfOptions& options);
// The same for a URDF already read (read_urdf_xml or parse_urdf_xml).
ArmModel urdf_arm_model_of(const UrdfXml& xml, const UrdfOptions& options);

}  // namespace kinegen::urdf
