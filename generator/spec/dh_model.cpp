#include "spec/dh_model.hpp"

namespace kinegen {

ArmModel dh_arm_model(const RobotSpec& spec) {
  using Kind = ChainOp::Kind;
  ArmModel m;
  m.file = spec.file;
  m.name = spec.name;
  m.parameters = spec.parameters;
  m.task_rows = spec.task_rows;
  m.source_text = spec.source_text;
  m.warnings = spec.warnings;
  DhOrigin origin{spec.convention, {}, spec.base, spec.tool};
  if (spec.base)
    for (auto& op : frame_ops(*spec.base)) m.ops.push_back(op);
  for (int i = 0; i < spec.dof(); ++i) {
    const JointSpec& j = spec.joints[i];
    const bool revolute = j.type == JointType::Revolute;
    m.joints.push_back({j.type, j.name, j.limits, j.pos});
    origin.rows.push_back({j.type, j.a, j.d, j.alpha, j.theta});
    const ChainOp rz{Kind::Rz, j.theta, {}, revolute ? i : -1};
    const ChainOp tz{Kind::Tz, {}, j.d, revolute ? -1 : i};
    const ChainOp tx{Kind::Tx, {}, j.a, -1};
    const ChainOp rx{Kind::Rx, j.alpha, {}, -1};
    // Every op is kept, zeros too: pose indices (frame i is after 4 i ops) then read as DH frames.
    const bool standard = spec.convention == Convention::Standard;
    for (const ChainOp& op : standard ? std::vector{rz, tz, tx, rx} : std::vector{rx, tx, rz, tz})
      m.ops.push_back(op);
    m.link_end.push_back(static_cast<int>(m.ops.size()));
  }
  if (spec.tool)
    for (auto& op : frame_ops(*spec.tool)) m.ops.push_back(op);
  m.dh = std::move(origin);
  return m;
}

}  // namespace kinegen
