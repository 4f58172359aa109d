#include "symbolic/chain.hpp"

#include <stdexcept>

namespace kinegen {

namespace {

// cos/sin of scale * q + offset (scale 1 or -1), with q's own c/s symbols, expanded by the
// angle-addition formulas.
std::pair<ex, ex> joint_angle(const JointVariable& v, const GiNaC::numeric& scale,
                              std::pair<ex, ex> offset) {
  auto [co, so] = offset;
  const ex s = scale * v.s;
  return {GiNaC::expand(v.c * co - s * so), GiNaC::expand(s * co + v.c * so)};
}

}  // namespace

Chain lower_to_chain(const ArmModel& model, Ring& ring) {
  Chain ch;
  const auto& vars = ring.joints();
  ch.joint_op.assign(model.dof(), -1);
  for (const ChainOp& op : model.ops) {
    ElementaryTransform e{op.kind, 1, 0, 0, op.joint, op.scale};
    if (op.joint >= 0) {
      const bool revolute = vars[op.joint].type == JointType::Revolute;
      const bool unit = op.scale == 1 || op.scale == -1;
      if (revolute != op.is_rotation() || (revolute && !unit) || op.scale.is_zero())
        throw std::logic_error("arm model: joint " + std::to_string(op.joint + 1) +
                               " must move ops of its kind, rotations with scale 1 or -1");
      if (ch.joint_op[op.joint] < 0) ch.joint_op[op.joint] = static_cast<int>(ch.ops.size());
    }
    if (op.is_rotation()) {
      auto cs = ring.cos_sin(op.angle);
      if (op.joint >= 0) cs = joint_angle(vars[op.joint], op.scale, cs);
      e.c = cs.first;
      e.s = cs.second;
    } else {
      e.length = ring.length(op.length);
      if (op.joint >= 0) e.length = op.scale * vars[op.joint].q + e.length;
    }
    ch.ops.push_back(e);
  }
  for (int j = 0; j < model.dof(); ++j)
    if (ch.joint_op[j] < 0)
      throw std::logic_error("arm model: joint " + std::to_string(j + 1) + " moves no op");
  ch.link_end = model.link_end;
  return ch;
}

}  // namespace kinegen
