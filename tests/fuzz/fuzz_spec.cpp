// libFuzzer target: the spec parser and the lowering to the elementary-transform chain.
// Any input must either parse or be rejected with a SpecError; anything else (another exception,
// a crash, a sanitizer report, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "spec/dh_model.hpp"
#include "spec/spec_error.hpp"
#include "spec/spec_parser.hpp"
#include "symbolic/chain.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/ring.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  kinegen::RobotSpec spec;
  try {
    spec = kinegen::parse_robot_spec_text(text, "fuzz.yaml");
  } catch (const kinegen::SpecError&) {
    return 0;
  }
  const kinegen::ArmModel model = kinegen::dh_arm_model(spec);
  kinegen::Ring ring(model);
  kinegen::Chain chain = kinegen::lower_to_chain(model, ring);
  if (chain.joint_op.size() != spec.joints.size() || chain.link_end.size() != spec.joints.size())
    __builtin_trap();
  // Forward kinematics too, for small arms (cheap enough to keep the fuzzer fast).
  if (spec.dof() <= 3) (void)kinegen::link_frames(ring, chain);
  return 0;
}
