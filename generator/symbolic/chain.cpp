#include "symbolic/chain.hpp"

namespace kinegen {

namespace {

using Kind = ElementaryTransform::Kind;

ElementaryTransform rotation(Kind k, std::pair<ex, ex> cs, int joint = -1) {
  return {k, cs.first, cs.second, 0, joint};
}
ElementaryTransform translation(Kind k, ex len, int joint = -1) { return {k, 1, 0, len, joint}; }

// cos/sin of q + offset, with q's own c/s symbols, expanded by the angle-addition formulas.
std::pair<ex, ex> joint_angle(const JointVariable& v, std::pair<ex, ex> offset) {
  auto [co, so] = offset;
  return {GiNaC::expand(v.c * co - v.s * so), GiNaC::expand(v.s * co + v.c * so)};
}

}  // namespace

Chain lower_to_chain(const RobotSpec& spec, Ring& ring) {
  Chain ch;
  const auto& vars = ring.joints();
  for (int i = 0; i < spec.dof(); ++i) {
    const JointSpec& j = spec.joints[i];
    const JointVariable& v = vars[i];
    const bool revolute = j.type == JointType::Revolute;
    auto theta = revolute ? joint_angle(v, ring.cos_sin(j.theta)) : ring.cos_sin(j.theta);
    ex d = revolute ? ring.length(j.d) : ex(v.q) + ring.length(j.d);
    auto add_rz_tz = [&] {
      ch.ops.push_back(rotation(Kind::Rz, theta, revolute ? i : -1));
      if (revolute) ch.joint_op.push_back(static_cast<int>(ch.ops.size()) - 1);
      ch.ops.push_back(translation(Kind::Tz, d, revolute ? -1 : i));
      if (!revolute) ch.joint_op.push_back(static_cast<int>(ch.ops.size()) - 1);
    };
    if (spec.convention == Convention::Standard) {
      add_rz_tz();
      ch.ops.push_back(translation(Kind::Tx, ring.length(j.a)));
      ch.ops.push_back(rotation(Kind::Rx, ring.cos_sin(j.alpha)));
    } else {
      ch.ops.push_back(rotation(Kind::Rx, ring.cos_sin(j.alpha)));
      ch.ops.push_back(translation(Kind::Tx, ring.length(j.a)));
      add_rz_tz();
    }
    ch.link_end.push_back(static_cast<int>(ch.ops.size()));
  }
  return ch;
}

}  // namespace kinegen
