#include "support/spec_table.hpp"

#include <stdexcept>

#include "support/robots.hpp"

namespace kinegen::test {

SpecTable spec_table(const std::string& path, const std::map<std::string, double>& values) {
  RobotSpec spec = parse_robot_spec_file(path);
  for (const auto& [name, value] : values)
    if (!spec.find_parameter(name))
      throw std::invalid_argument(path + " has no parameter '" + name + "'");
  SpecTable t;
  for (auto& p : spec.parameters) {
    auto it = values.find(p.name);
    // A floating-point GiNaC number: numeric_robot_of only reads it back with to_double().
    if (it != values.end()) p.value = GiNaC::numeric(it->second);
    t.parameter_names.push_back(p.name);
    t.parameter_values.push_back(p.value.to_double());
  }
  NumericRobot r = numeric_robot_of(std::move(spec));
  t.convention = r.table().convention;
  t.rows = r.rows;
  t.base = r.base;
  t.tool = r.tool;
  return t;
}

}  // namespace kinegen::test
