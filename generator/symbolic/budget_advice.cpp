#include "symbolic/budget_advice.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

namespace kinegen {

std::string budget_advice(const ArmModel& spec) {
  // What makes the expressions large: each length parameter is one more symbol, each constant
  // angle other than a multiple of 90deg brings its own sine and cosine symbols (ring.cpp), and
  // each task row is one more row of J. Advice about anything the spec does not have misleads.
  std::vector<std::string> lengths;
  std::vector<SourcePos> first_use;  // of each length parameter: names in the order written
  std::set<std::string> odd_angles;  // distinct, as the ring shares one (c, s) pair per value
  const auto before = [](const SourcePos& a, const SourcePos& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  };
  auto use_length = [&](const LengthValue& v) {
    if (v.param.empty()) return;
    const auto it = std::find(lengths.begin(), lengths.end(), v.param);
    if (it == lengths.end()) {
      lengths.push_back(v.param);
      first_use.push_back(v.pos);
    } else if (before(v.pos, first_use[it - lengths.begin()])) {
      first_use[it - lengths.begin()] = v.pos;
    }
  };
  auto use_angle = [&](const AngleValue& v) {
    if (v.kind == AngleValue::Kind::Param)
      odd_angles.insert((v.sign < 0 ? "-" : "") + v.param);
    else if (!(v.number * 2).is_integer())  // not 0, 90deg, 180deg, -90deg
      odd_angles.insert((v.kind == AngleValue::Kind::PiMultiple ? "pi*" : "") +
                        (std::ostringstream() << v.number).str());
  };
  for (const ChainOp& op : spec.ops) {
    if (op.is_rotation())
      use_angle(op.angle);
    else
      use_length(op.length);
  }
  {  // the order they are written in (the model's op order puts a DH row's d before its a)
    std::vector<size_t> order(lengths.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t x, size_t y) { return before(first_use[x], first_use[y]); });
    std::vector<std::string> sorted;
    for (size_t i : order) sorted.push_back(lengths[i]);
    lengths = std::move(sorted);
  }
  std::vector<std::string> items;
  if (!lengths.empty()) {
    std::string names;
    for (size_t i = 0; i < lengths.size() && i < 4; ++i) names += (i ? ", " : "") + lengths[i];
    if (lengths.size() > 4) names += ", ...";
    items.push_back(
        "give link parameters numeric values in the joints instead of parameter names (" + names +
        (lengths.size() == 1 ? ": the name is" : ": each name is") + " one more symbol)");
  }
  if (!odd_angles.empty())
    items.push_back("write twists and offsets as multiples of 90deg where the arm has them (" +
                    std::to_string(odd_angles.size()) +
                    (odd_angles.size() == 1 ? " angle here is not: it brings"
                                            : " distinct angles here are not: each brings") +
                    " its own sine and cosine symbols or square roots)");
  const size_t rows = spec.task_rows.size(), dof = static_cast<size_t>(spec.dof());
  if (rows > 3 || rows > dof) {
    std::string fewer;
    for (size_t i = 0; i < std::min<size_t>({3, dof, rows - 1}); ++i)
      fewer += std::string(i ? ", " : "") + kTaskRowNames[spec.task_rows[i]];
    items.push_back("choose fewer task_rows (e.g. task_rows: [" + fewer +
                    "]) so that J is smaller");
  }
  if (items.empty())
    return "the symbolic expressions of this spec grow too large, and it has nothing to simplify "
           "(no named lengths, no angles other than multiples of 90deg, at most three task rows): "
           "raise the limit";
  std::string out = "the symbolic expressions of this spec grow too large: ";
  for (const auto& it : items) out += it + ", ";
  return out + "or raise the limit";
}

}  // namespace kinegen
