// Test support: the robots in robots/, and their numeric DH tables for the runtime reference.
// The table is built from the parsed spec's numbers; nothing of the symbolic core is used.
#pragma once

#include <array>
#include <cmath>
#include <filesystem>
#include <kinegen/runtime/dh_table.hpp>
#include <kinegen/runtime/sampling.hpp>
#include <optional>
#include <string>
#include <vector>

#include "spec/spec_parser.hpp"

namespace kinegen::test {

inline std::vector<std::string> robot_names() {
  std::vector<std::string> names;
  for (auto& e : std::filesystem::directory_iterator(KINEGEN_ROBOTS_DIR))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

inline std::string robot_path(const std::string& name) {
  return std::string(KINEGEN_ROBOTS_DIR) + "/" + name + ".yaml";
}

struct NumericRobot {
  RobotSpec spec;
  std::vector<runtime::DhRow> rows;
  // The spec's base and tool frames as {x, y, z, roll, pitch, yaw}, where it has them.
  std::optional<std::array<double, 6>> base, tool;
  runtime::DhTable table() const {
    return {spec.convention == Convention::Standard ? runtime::Convention::Standard
                                                    : runtime::Convention::Modified,
            static_cast<int>(rows.size()), rows.data(), base ? base->data() : nullptr,
            tool ? tool->data() : nullptr};
  }
  // Revolute joints over (-pi, pi]; prismatic joints within their limits (else 0.05..0.5 m).
  std::vector<double> random_q(std::mt19937_64& rng) const {
    runtime::JointLimits lim;
    for (const auto& j : spec.joints)
      lim.push_back(j.type == JointType::Prismatic
                        ? (j.limits ? *j.limits : std::make_pair(0.05, 0.5))
                        : std::make_pair(-M_PI, M_PI));
    return runtime::random_configuration(table(), rng, lim);
  }
};

inline NumericRobot numeric_robot_of(RobotSpec spec) {
  NumericRobot r{std::move(spec), {}, {}, {}};
  auto len = [&](const LengthValue& v) {
    return v.param.empty() ? v.number.to_double()
                           : v.sign * r.spec.find_parameter(v.param)->value.to_double();
  };
  auto ang = [&](const AngleValue& v) {
    if (v.kind == AngleValue::Kind::Param)
      return v.sign * r.spec.find_parameter(v.param)->value.to_double();
    double x = v.number.to_double();
    return v.kind == AngleValue::Kind::PiMultiple ? x * M_PI : x;
  };
  for (const auto& j : r.spec.joints)
    r.rows.push_back({j.type == JointType::Revolute ? runtime::JointType::Revolute
                                                    : runtime::JointType::Prismatic,
                      len(j.a), ang(j.alpha), len(j.d), ang(j.theta)});
  auto frame = [&](const std::optional<FrameSpec>& f) -> std::optional<std::array<double, 6>> {
    if (!f) return std::nullopt;
    return std::array<double, 6>{len(f->xyz[0]), len(f->xyz[1]), len(f->xyz[2]),
                                 ang(f->rpy[0]), ang(f->rpy[1]), ang(f->rpy[2])};
  };
  r.base = frame(r.spec.base);
  r.tool = frame(r.spec.tool);
  return r;
}

inline NumericRobot numeric_robot(const std::string& name) {
  return numeric_robot_of(parse_robot_spec_file(robot_path(name)));
}

}  // namespace kinegen::test
