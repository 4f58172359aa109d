#include "spec/spec_reader.hpp"

#include "spec/spec_error.hpp"

namespace kinegen::spec_detail {

ValueScope SpecReader::scope(std::vector<std::string>& warnings, VariableCheck check) {
  ValueScope s;
  s.parameters = &spec.parameters;
  s.used = &used;
  s.warnings = &warnings;
  s.check_not_variable = std::move(check);
  return s;
}

void SpecReader::add_warnings(const std::vector<std::string>& warnings, SourcePos pos) {
  for (const auto& w : warnings) spec.warnings.push_back(spec_diagnostic(file, pos, w));
}

LengthValue SpecReader::length(const YAML::Node& n, const std::string& field, VariableCheck check) {
  if (!n) return {};
  const std::string raw = trim(scalar(n, field, kLengthValid));
  std::vector<std::string> warnings;
  ValueScope s = scope(warnings, std::move(check));
  try {
    LengthValue v = read_length(raw, field, s);
    v.pos = pos_of(n);
    add_warnings(warnings, v.pos);
    return v;
  } catch (const ValueError& e) {
    fail(n, e.what());
  }
}

AngleValue SpecReader::angle(const YAML::Node& n, const std::string& field, VariableCheck check,
                             bool reduce) {
  if (!n) {
    AngleValue zero;
    zero.text = "0";
    return zero;
  }
  const std::string raw = trim(scalar(n, field, kAngleValid));
  std::vector<std::string> warnings;
  ValueScope s = scope(warnings, std::move(check));
  try {
    AngleValue v = read_angle(raw, field, s, reduce);
    v.pos = pos_of(n);
    add_warnings(warnings, v.pos);
    return v;
  } catch (const ValueError& e) {
    fail(n, e.what());
  }
}

}  // namespace kinegen::spec_detail
