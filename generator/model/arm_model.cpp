#include "model/arm_model.hpp"

namespace kinegen {

std::vector<ChainOp> frame_ops(const FrameSpec& f) {
  using Kind = ChainOp::Kind;
  std::vector<ChainOp> ops;
  const Kind moves[3] = {Kind::Tx, Kind::Ty, Kind::Tz};
  for (int k = 0; k < 3; ++k)
    if (!f.xyz[k].is_zero()) ops.push_back({moves[k], {}, f.xyz[k], -1});
  // URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll), applied to the frame in that order.
  const std::pair<Kind, int> turns[3] = {{Kind::Rz, 2}, {Kind::Ry, 1}, {Kind::Rx, 0}};
  for (auto [kind, k] : turns)
    if (!f.rpy[k].is_zero()) ops.push_back({kind, f.rpy[k], {}, -1});
  return ops;
}

}  // namespace kinegen
