// Test support for the generated-code tests: the numeric DH table of a spec file at parameter
// values the test chooses, for the runtime's reference. Built from the parsed spec alone (no
// symbolic core, no generated code), and behind a header free of GiNaC and yaml-cpp so that the
// generated-code tests stay plain runtime + Eigen code.
#pragma once

#include <array>
#include <kinegen/runtime/dh_table.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace kinegen::test {

struct SpecTable {
  runtime::Convention convention = runtime::Convention::Standard;
  std::vector<runtime::DhRow> rows;
  std::vector<std::string> parameter_names;         // in the spec's order
  std::vector<double> parameter_values;             // as used for rows
  std::optional<std::array<double, 6>> base, tool;  // {x, y, z, roll, pitch, yaw}
  runtime::DhTable table() const {
    return {convention, static_cast<int>(rows.size()), rows.data(), base ? base->data() : nullptr,
            tool ? tool->data() : nullptr};
  }
};

// The spec at `path` with the parameters named in `values` set to those values (radians for
// angles, metres for lengths) and the others at the spec's defaults. Throws std::invalid_argument
// for a name the spec does not define.
SpecTable spec_table(const std::string& path, const std::map<std::string, double>& values = {});

}  // namespace kinegen::test
