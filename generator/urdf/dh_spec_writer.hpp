// An extracted DH table as a robot spec (the schema of robots/*.yaml): joints with the URDF's
// names and limits, base and tool frames, and comments that say where it came from, which
// choices were free and which values are not exact.
#pragma once

#include <string>
#include <vector>

#include "model/arm_model.hpp"
#include "urdf/dh_extraction.hpp"

namespace kinegen::urdf {

// The spec's text. `source` names the URDF as given on the command line; `extra` are further
// comment lines (the residual), written after the header.
std::string dh_spec_text(const ArmModel& model, const DhExtraction& dh, const std::string& source,
                         const std::vector<std::string>& extra);

// A value as the spec's grammar writes it: exact where it can be (a decimal of at most 15
// significant digits; an angle as a multiple of 15deg), else rounded to 15 significant digits.
// `rounded` is set to what the value is exactly ("1/3", "1/10*sqrt(2)", "numeric") when rounded.
std::string length_text(const Num& v, std::string* rounded);
std::string angle_text(const Angle& a, bool* rounded);

}  // namespace kinegen::urdf
