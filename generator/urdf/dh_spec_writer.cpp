#include "urdf/dh_spec_writer.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "util/shortest_double.hpp"

namespace kinegen::urdf {

using GiNaC::numeric;

namespace {

constexpr int kDigits = 15;  // the spec's limit (a double's exact decimals)

// The exact decimal of a rational, where it terminates within the spec's limits.
std::optional<std::string> exact_decimal(const numeric& r) {
  if (r.is_zero()) return "0";
  numeric scaled = abs(r);
  int k = 0;
  for (; k <= 40 && !scaled.is_integer(); ++k) scaled *= 10;
  if (!scaled.is_integer()) return std::nullopt;
  std::ostringstream os;
  os << scaled;
  std::string digits = os.str();
  std::string sig = digits;
  sig.erase(0, sig.find_first_not_of('0'));
  while (!sig.empty() && sig.back() == '0') sig.pop_back();
  if (static_cast<int>(sig.size()) > kDigits) return std::nullopt;
  if (abs(r) < numeric(1, 1000000000000LL) || abs(r) > 1000000) return std::nullopt;
  if (static_cast<int>(digits.size()) <= k)
    digits = std::string(k + 1 - digits.size(), '0') + digits;
  std::string out = digits;
  if (k > 0) out.insert(out.size() - k, ".");
  return (r < 0 ? "-" : "") + out;
}

std::string rounded_text(long double x) {
  if (std::fabs(x) < 1e-12L) return "0";
  char b[48];
  std::snprintf(b, sizeof b, "%.*Lg", kDigits, x);
  return b;
}

std::string limit_text(double x) {
  std::string s = shortest_double(x);
  int digits = 0;
  for (char c : s.substr(0, s.find_first_of("eE")))
    if (c >= '0' && c <= '9') ++digits;
  if (digits <= kDigits) return s;
  return rounded_text(x);
}

std::string frame_text(const ExtractedFrame& f, const std::string& key,
                       std::vector<std::string>& notes) {
  std::string xyz, rpy;
  static const char* const kAxes[3] = {"x", "y", "z"};
  static const char* const kAngles[3] = {"roll", "pitch", "yaw"};
  for (int k = 0; k < 3; ++k) {
    std::string why;
    xyz += (k ? ", " : "") + length_text(f.xyz[k], &why);
    if (!why.empty()) notes.push_back(key + " " + kAxes[k] + ": " + why);
    bool rounded = false;
    rpy += (k ? ", " : "") + angle_text(f.rpy[k], &rounded);
    if (rounded) notes.push_back(key + " " + kAngles[k] + ": numeric");
  }
  return key + ": {xyz: [" + xyz + "], rpy: [" + rpy + "]}\n";
}

}  // namespace

std::string length_text(const Num& v, std::string* rounded) {
  if (v.exact && v.is_rational())
    if (auto s = exact_decimal(v.q[0])) return *s;
  if (rounded) *rounded = v.exact ? "exactly " + v.exact_text() : "numeric";
  return rounded_text(v.v);
}

std::string angle_text(const Angle& a, bool* rounded) {
  if (a.k) return *a.k == 0 ? "0" : std::to_string(15 * *a.k) + "deg";
  if (rounded) *rounded = true;
  return rounded_text(a.rad);
}

std::string dh_spec_text(const ArmModel& m, const DhExtraction& dh, const std::string& source,
                         const std::vector<std::string>& extra) {
  const bool standard = dh.convention == Convention::Standard;
  std::string body =
      "name: " + m.name + "\nconvention: " + (standard ? "standard" : "modified") + "\njoints:\n";
  std::vector<std::string> notes;
  for (size_t i = 0; i < dh.rows.size(); ++i) {
    const ExtractedRow& r = dh.rows[i];
    const std::string j = "joint " + std::to_string(i + 1) + " (" + r.name + ")";
    std::string why_a, why_d;
    bool alpha_rounded = false, theta_rounded = false;
    body += "  - {name: " + r.name +
            ", type: " + (r.type == JointType::Prismatic ? "prismatic" : "revolute") +
            ", a: " + length_text(r.a, &why_a) + ", alpha: " + angle_text(r.alpha, &alpha_rounded) +
            ", d: " + length_text(r.d, &why_d) + ", theta: " + angle_text(r.theta, &theta_rounded);
    if (r.limits)
      body +=
          ", limits: [" + limit_text(r.limits->first) + ", " + limit_text(r.limits->second) + "]";
    body += "}\n";
    if (!why_a.empty()) notes.push_back(j + " a: " + why_a);
    if (!why_d.empty()) notes.push_back(j + " d: " + why_d);
    if (alpha_rounded) notes.push_back(j + " alpha: numeric");
    if (theta_rounded) notes.push_back(j + " theta: numeric");
  }
  body += frame_text(dh.base, "base", notes);
  body += frame_text(dh.tool, "tool", notes);

  std::string head;
  const auto& c = m.imported;
  head += "# " + m.name + ": converted from " + source + " by kinegen convert";
  if (c) head += " (chain '" + c->base + "' to '" + c->tip + "')";
  head += ".\n# " +
          std::string(standard ? "Standard DH: T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha)"
                               : "Modified DH: T_i = Rx(alpha) Tx(a) Rz(theta) Tz(d)") +
          "; base: the URDF base link to\n# frame 0; tool: frame " +
          std::to_string(dh.rows.size()) + " to the tip link. Joint variables are the URDF's.\n";
  if (c && !c->names.empty()) {
    head += "# Joint names made identifiers:";
    for (const auto& [written, id] : c->names) head += " " + written + " -> " + id + ";";
    head += "\n";
  }
  if (c && !c->snapped.empty()) {
    head += "# Read exactly (snapped within " + shortest_double(c->snap_tolerance) + "):\n";
    for (const auto& s : c->snapped)
      head += "#   " + s.element + " = " + s.written + " -> " + s.exact + "\n";
  }
  head += "# Free choices:\n";
  for (const auto& ch : dh.choices) head += "#   " + ch + "\n";
  if (notes.empty()) {
    head += "# Every value is exact.\n";
  } else {
    head += "# Not exact, rounded to " + std::to_string(kDigits) +
            " significant digits (the spec's limit); numeric: computed in\n# long double from "
            "values that are not exact (angles that are not multiples of 15deg):\n";
    for (const auto& n : notes) head += "#   " + n + "\n";
  }
  for (const auto& e : extra) head += "# " + e + "\n";
  return head + body;
}

}  // namespace kinegen::urdf
