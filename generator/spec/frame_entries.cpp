#include "spec/frame_entries.hpp"

namespace kinegen::spec_detail {
namespace {

const char* const kFrameForm = "{xyz: [x, y, z], rpy: [roll, pitch, yaw]}";

// The frames are constant: a joint variable in one would make it another joint.
SpecReader::VariableCheck constant_check(const SpecReader& r, const std::string& key,
                                         const std::string& field) {
  return [&r, key, field](const std::string& raw) {
    for (const auto& w : words_in(raw)) {
      auto it = r.joint_names.find(w);
      if (it == r.joint_names.end() || r.spec.find_parameter(w)) continue;
      throw ValueError(field + " must be a constant; found '" + raw +
                       "', which uses the variable of joint " + std::to_string(it->second + 1) +
                       " (" + w + "): the " + key + " frame is fixed (write a number, an angle " +
                       "or a parameter)");
    }
  };
}

// The three entries of xyz or rpy, or a SpecError saying what the list must look like.
YAML::Node triple(const SpecReader& r, const YAML::Node& list, const std::string& field,
                  const std::string& example) {
  const std::string want = field + " must be a list of three values " + example;
  if (list.IsNull()) r.fail(list, want + "; found an empty value (leave the key out for zeros)");
  if (!list.IsSequence()) r.fail(list, want + "; found " + kind(list));
  if (list.size() != 3)
    r.fail(list, want + "; found " + std::to_string(list.size()) + " value" +
                     (list.size() == 1 ? "" : "s"));
  return list;
}

}  // namespace

FrameSpec read_frame(SpecReader& r, const YAML::Node& n, const std::string& key) {
  FrameSpec f;
  f.pos = pos_of(n);
  for (auto& a : f.rpy) a.text = "0";
  if (!n.IsMap())
    r.fail(n, key + " must be a mapping " + kFrameForm + " (either key may be left out for " +
                  "zeros); found " + kind(n));
  check_keys(r.file, n, {"xyz", "rpy"}, key);
  static const char* const kAxes[3] = {"x", "y", "z"};
  static const char* const kAngles[3] = {"roll", "pitch", "yaw"};
  if (const YAML::Node xyz = n["xyz"]) {
    const YAML::Node list =
        triple(r, xyz, key + ": 'xyz'", "[x, y, z] in metres (numbers or parameters)");
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string field = key + ": xyz[" + std::to_string(i) + "] (" + kAxes[i] + ")";
      f.xyz[i] = r.length(list[i], field, constant_check(r, key, field));
    }
  }
  if (const YAML::Node rpy = n["rpy"]) {
    const YAML::Node list =
        triple(r, rpy, key + ": 'rpy'", "[roll, pitch, yaw] (angles such as 0, 90deg, pi/2)");
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string field = key + ": rpy[" + std::to_string(i) + "] (" + kAngles[i] + ")";
      f.rpy[i] = r.angle(list[i], field, constant_check(r, key, field));
    }
  }
  return f;
}

}  // namespace kinegen::spec_detail
