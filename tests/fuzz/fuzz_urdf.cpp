// libFuzzer target: the URDF importer (XML guards, chain extraction, exact values and snapping,
// fixed and mimic folding) and the lowering of its model to the elementary-transform chain.
// Any input must either import or be refused with a UrdfError; anything else (another exception,
// a crash, a sanitizer report, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "symbolic/chain.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/ring.hpp"
#include "urdf/urdf_error.hpp"
#include "urdf/urdf_model.hpp"
#include "urdf/urdf_xml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  kinegen::ArmModel model;
  try {
    model = kinegen::urdf::urdf_arm_model_of(
        kinegen::urdf::parse_urdf_xml("fuzz.urdf", std::move(text)), {});
  } catch (const kinegen::urdf::UrdfError&) {
    return 0;
  }
  kinegen::Ring ring(model);
  kinegen::Chain chain = kinegen::lower_to_chain(model, ring);
  if (static_cast<int>(chain.joint_op.size()) != model.dof()) __builtin_trap();
  // Forward kinematics too, for small arms (cheap enough to keep the fuzzer fast).
  if (model.dof() <= 3) (void)kinegen::link_frames(ring, chain);
  return 0;
}
