// The optional `base:` and `tool:` entries: {xyz: [x, y, z], rpy: [roll, pitch, yaw]}.
#pragma once

#include <yaml-cpp/yaml.h>

#include "spec/spec_reader.hpp"

namespace kinegen::spec_detail {

// `key` is "base" or "tool", for messages. Needs the parameters and r.joint_names read first.
FrameSpec read_frame(SpecReader& r, const YAML::Node& n, const std::string& key);

}  // namespace kinegen::spec_detail
