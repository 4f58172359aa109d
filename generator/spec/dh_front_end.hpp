// The DH front end: `parameters:`, the `joints:` table and `task_rows:` into the RobotSpec.
#pragma once

#include <yaml-cpp/yaml.h>

#include "spec/spec_reader.hpp"

namespace kinegen::spec_detail {

void read_parameters(SpecReader& r, const YAML::Node& ps);
// Also fills r.joint_names, which the base and tool frames check their values against.
void read_joints(SpecReader& r, const YAML::Node& js);
void read_task_rows(SpecReader& r, const YAML::Node& tr);

}  // namespace kinegen::spec_detail
