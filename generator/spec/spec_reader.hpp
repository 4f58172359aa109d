// The state of reading one spec, shared by the parts of the front end (DH table, base and tool
// frames): the spec so far, the parameters used, and values read at YAML nodes with messages at
// their positions.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <set>
#include <string>

#include "spec/robot_spec.hpp"
#include "spec/value_grammar.hpp"
#include "spec/yaml_guard.hpp"

namespace kinegen::spec_detail {

struct SpecReader {
  std::string file;
  RobotSpec spec;
  std::set<std::string> used;              // parameters referred to anywhere
  std::map<std::string, int> joint_names;  // every joint's variable, known before values are read

  explicit SpecReader(std::string f) : file(std::move(f)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const {
    fail_at(file, n, msg);
  }
  std::string scalar(const YAML::Node& n, const std::string& field, const std::string& valid,
                     std::size_t max_chars = kMaxValueChars) const {
    return spec_detail::scalar(file, n, field, valid, max_chars);
  }

  using VariableCheck = std::function<void(const std::string& raw)>;
  // A length or angle at n (absent: zero), in the value grammar; a ValueError becomes a
  // SpecError at n, warnings get n's position.
  LengthValue length(const YAML::Node& n, const std::string& field, VariableCheck check);
  AngleValue angle(const YAML::Node& n, const std::string& field, VariableCheck check,
                   bool reduce = true);

 private:
  ValueScope scope(std::vector<std::string>& warnings, VariableCheck check);
  void add_warnings(const std::vector<std::string>& warnings, SourcePos pos);
};

}  // namespace kinegen::spec_detail
