#include "urdf/urdf_xml.hpp"

#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "urdf/urdf_error.hpp"

namespace kinegen::urdf {

namespace {

bool ends_with(const std::string& s, const std::string& t) {
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

int line_of_offset(const std::string& text, size_t offset) {
  int line = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

// Nesting depth before tinyxml2 sees the text: its own limit is far deeper, and a file nested
// thousands deep is an attack, not a robot. Comments, CDATA and processing instructions hold no
// elements; the count is an upper bound otherwise, which is all a guard needs.
void check_depth(const std::string& file, const std::string& t) {
  int depth = 0;
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (t[i] != '<') continue;
    if (t.compare(i, 4, "<!--") == 0) {
      const size_t e = t.find("-->", i + 4);
      if (e == std::string::npos) return;  // tinyxml2 reports the unclosed comment
      i = e + 2;
    } else if (t.compare(i, 9, "<![CDATA[") == 0) {
      const size_t e = t.find("]]>", i + 9);
      if (e == std::string::npos) return;
      i = e + 2;
    } else if (t[i + 1] == '?' || t[i + 1] == '!') {
      continue;
    } else if (t[i + 1] == '/') {
      --depth;
    } else {
      const size_t e = t.find('>', i);
      if (e == std::string::npos) return;
      if (t[e - 1] != '/' && ++depth > kMaxUrdfDepth)
        throw UrdfError(file, line_of_offset(t, i),
                        "elements nested more than " + std::to_string(kMaxUrdfDepth) +
                            " deep; a URDF robot needs a few levels");
      i = e;
    }
  }
}

XmlAttr attr(const tinyxml2::XMLElement* e, const char* name) {
  XmlAttr a;
  if (!e) return a;
  a.line = e->GetLineNum();
  if (const char* v = e->Attribute(name)) a.value = v;
  return a;
}

std::string required(const std::string& file, const tinyxml2::XMLElement* e, const char* what,
                     const char* name) {
  const char* v = e->Attribute(name);
  if (!v || !*v)
    throw UrdfError(file, e->GetLineNum(),
                    std::string("<") + what + "> needs a non-empty '" + name + "' attribute");
  return v;
}

}  // namespace

UrdfXml read_urdf_xml(const std::string& path) {
  namespace fs = std::filesystem;
  if (ends_with(path, ".xacro") || ends_with(path, ".urdf.xacro"))
    throw UrdfError(path, 0,
                    "a xacro file, not a URDF: run xacro first (xacro " + path +
                        " > robot.urdf) and give kinegen the result");
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw UrdfError(path, 0, "cannot read the file (" + ec.message() + ")");
  if (static_cast<long long>(size) >= kMaxUrdfBytes)
    throw UrdfError(path, 0,
                    "the file is " + std::to_string(size) +
                        " bytes; a URDF is accepted below 50 MB (52428800 bytes)");
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in) throw UrdfError(path, 0, "cannot read the file");
  return parse_urdf_xml(path, ss.str());
}

UrdfXml parse_urdf_xml(const std::string& path, std::string text) {
  if (static_cast<long long>(text.size()) >= kMaxUrdfBytes)
    throw UrdfError(path, 0,
                    "the file is " + std::to_string(text.size()) +
                        " bytes; a URDF is accepted below 50 MB (52428800 bytes)");
  UrdfXml x;
  x.file = path;
  x.text = std::move(text);
  // No entity expansion of any kind: a DOCTYPE is where entities are declared.
  for (const char* bad : {"<!DOCTYPE", "<!ENTITY"}) {
    const size_t at = x.text.find(bad);
    if (at != std::string::npos)
      throw UrdfError(path, line_of_offset(x.text, at),
                      std::string(bad + 2) +
                          " declarations are refused (no entities are expanded); a URDF needs "
                          "none");
  }
  check_depth(path, x.text);
  tinyxml2::XMLDocument doc(true, tinyxml2::PRESERVE_WHITESPACE);
  if (doc.Parse(x.text.data(), x.text.size()) != tinyxml2::XML_SUCCESS)
    throw UrdfError(
        path, doc.ErrorLineNum(),
        std::string("malformed XML: ") + tinyxml2::XMLDocument::ErrorIDToName(doc.ErrorID()));
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Name()) != "robot")
    throw UrdfError(path, robot ? robot->GetLineNum() : 0,
                    std::string("the root element must be <robot>; found ") +
                        (robot ? "<" + std::string(robot->Name()) + ">" : "none"));
  x.line = robot->GetLineNum();
  x.name = required(path, robot, "robot", "name");
  std::set<std::string> link_names, joint_names;
  for (auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "link") {
      UrdfLinkXml l{required(path, e, "link", "name"), e->GetLineNum()};
      if (!link_names.insert(l.name).second)
        throw UrdfError(path, l.line, "a second <link> named '" + l.name + "'");
      x.links.push_back(l);
      if (static_cast<int>(x.links.size()) >= kMaxUrdfLinks)
        throw UrdfError(path, l.line,
                        "10000 links or more; a URDF is accepted with fewer than 10000");
    } else if (tag == "joint") {
      UrdfJointXml j;
      j.line = e->GetLineNum();
      j.name = required(path, e, "joint", "name");
      j.type = required(path, e, "joint", "type");
      if (!joint_names.insert(j.name).second)
        throw UrdfError(path, j.line, "a second <joint> named '" + j.name + "'");
      const auto* parent = e->FirstChildElement("parent");
      const auto* child = e->FirstChildElement("child");
      if (!parent || !child)
        throw UrdfError(path, j.line,
                        "joint '" + j.name + "' needs <parent link> and <child link>");
      j.parent = required(path, parent, "parent", "link");
      j.child = required(path, child, "child", "link");
      const auto* origin = e->FirstChildElement("origin");
      j.xyz = attr(origin, "xyz");
      j.rpy = attr(origin, "rpy");
      j.axis = attr(e->FirstChildElement("axis"), "xyz");
      const auto* limit = e->FirstChildElement("limit");
      j.lower = attr(limit, "lower");
      j.upper = attr(limit, "upper");
      const auto* mimic = e->FirstChildElement("mimic");
      j.mimic_joint = attr(mimic, "joint");
      j.multiplier = attr(mimic, "multiplier");
      j.offset = attr(mimic, "offset");
      if (mimic && !j.mimic_joint.value)
        throw UrdfError(path, mimic->GetLineNum(), "<mimic> needs a 'joint' attribute");
      x.joints.push_back(std::move(j));
    }
  }
  return x;
}

}  // namespace kinegen::urdf
