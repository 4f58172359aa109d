// The links and joints of a URDF file as written (strings, element lines), read with tinyxml2
// behind the guards a file from anywhere needs: size, link count, nesting depth, no DOCTYPE or
// entity of any kind, and only direct children of <robot> (<transmission> and <gazebo> blocks
// hold <joint> elements too).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace kinegen::urdf {

inline constexpr long long kMaxUrdfBytes = 50LL * 1024 * 1024;
inline constexpr int kMaxUrdfLinks = 10000;
inline constexpr int kMaxUrdfDepth = 64;

struct XmlAttr {
  std::optional<std::string> value;
  int line = 0;  // the element's line
};

struct UrdfJointXml {
  std::string name, type, parent, child;
  int line = 0;
  XmlAttr xyz, rpy;                         // <origin>
  XmlAttr axis;                             // <axis xyz>
  XmlAttr lower, upper;                     // <limit>
  XmlAttr mimic_joint, multiplier, offset;  // <mimic>
};

struct UrdfLinkXml {
  std::string name;
  int line = 0;
};

struct UrdfXml {
  std::string file, name, text;
  int line = 0;
  std::vector<UrdfLinkXml> links;
  std::vector<UrdfJointXml> joints;
};

// Throws UrdfError for anything the guards or the URDF structure refuse.
UrdfXml read_urdf_xml(const std::string& path);
// The same for a file's text already read (`path` names it in messages).
UrdfXml parse_urdf_xml(const std::string& path, std::string text);

}  // namespace kinegen::urdf
