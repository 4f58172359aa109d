// The tests' shorthand: analyze a parsed DH spec (the CLI does the same through read_model).
#pragma once

#include "analysis/analysis.hpp"
#include "spec/dh_model.hpp"

namespace kinegen {

inline Analysis analyze(const RobotSpec& spec, const AnalysisOptions& opt = {}) {
  return analyze(dh_arm_model(spec), opt);
}

}  // namespace kinegen
