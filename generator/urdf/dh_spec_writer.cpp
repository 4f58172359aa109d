#include "urdf/dh_spec_writer.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "util/shortest_double.hpp"

namespace kinegen::urdf {

using GiNaC::numeric;

namespace {

constexpr int kDigits = 15;  // the spec's limit (a double's exact decimals)
constexpr const char* kAngleNote = "radians (not a multiple of 15deg)";

// The exact decimal of a rational, where it terminates within the spec's limits (or, for messages,
// at all: checked = false).
std::optional<std::string> exact_decimal(const numeric& r, bool checked = true) {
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
  if (checked && static_cast<int>(sig.size()) > kDigits) return std::nullopt;
  if (checked && (abs(r) < numeric(1, 1000000000000LL) || abs(r) > 1000000)) return std::nullopt;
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

// A joint limit as the URDF gives it. A revolute limit beyond a turn (which the spec reader would
// take for degrees without their unit) within 1e-9 of a multiple of pi/12 (6.28318530718) is
// written as that multiple (2*pi), and noted.
std::string limit_text(double x, bool revolute, std::vector<std::string>& notes,
                       const std::string& where) {
  std::string s = shortest_double(x);
  if (revolute && std::fabs(x) > 2 * M_PI) {
    const long k = std::lround(x / (M_PI / 12));
    if (std::fabs(x - static_cast<double>(k) * M_PI / 12) < 1e-9) {
      const numeric m = numeric(k) / 12;
      const numeric p = m.numer(), q = m.denom();
      std::ostringstream os;
      if (p == -1)
        os << "-";
      else if (p != 1)
        os << p << "*";
      os << "pi";
      if (q != 1) os << "/" << q;
      notes.push_back(where + ": " + s + " written " + os.str());
      return os.str();
    }
  }
  int digits = 0;
  for (char c : s.substr(0, s.find_first_of("eE")))
    if (c >= '0' && c <= '9') ++digits;
  if (digits <= kDigits) return s;
  notes.push_back(where + ": " + s + " rounded");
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
    if (rounded) notes.push_back(key + " " + kAngles[k] + ": " + kAngleNote);
  }
  return key + ": {xyz: [" + xyz + "], rpy: [" + rpy + "]}\n";
}

// Appends `text` as comment lines of at most 100 columns ("# ", indented by `indent` more, and
// continuation lines by two more).
void comment(std::string& out, const std::string& text, int indent = 0) {
  const std::string first = "# " + std::string(indent, ' ');
  const std::string next = first + "  ";
  std::string line = first;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    const std::string word = text.substr(i, j - i);
    const bool fresh = line == first || line == next;
    if (!fresh && line.size() + 1 + word.size() > 100) {
      out += line + "\n";
      line = next;
    }
    line += (line == first || line == next ? "" : " ") + word;
    i = j + 1;
  }
  out += line + "\n";
}

}  // namespace

std::string length_text(const Num& v, std::string* rounded) {
  if (v.exact && v.is_rational())
    if (auto s = exact_decimal(v.q[0])) return *s;
  if (rounded) {
    *rounded = v.exact ? "exactly " + v.exact_text() : "numeric";
    if (v.exact && v.is_rational())
      if (auto s = exact_decimal(v.q[0], false)) *rounded = "exactly " + *s;
  }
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
  std::vector<std::string> notes, limit_notes;
  for (size_t i = 0; i < dh.rows.size(); ++i) {
    const ExtractedRow& r = dh.rows[i];
    const std::string j = "joint " + std::to_string(i + 1) + " (" + r.name + ")";
    const bool revolute = r.type == JointType::Revolute;
    std::string why_a, why_d;
    bool alpha_rounded = false, theta_rounded = false;
    body += "  - {name: " + r.name + ", type: " + (revolute ? "revolute" : "prismatic") +
            ", a: " + length_text(r.a, &why_a) + ", alpha: " + angle_text(r.alpha, &alpha_rounded) +
            ", d: " + length_text(r.d, &why_d) + ", theta: " + angle_text(r.theta, &theta_rounded);
    if (r.limits) {
      const std::string lo = limit_text(r.limits->first, revolute, limit_notes, j + " lower");
      const std::string hi = limit_text(r.limits->second, revolute, limit_notes, j + " upper");
      body += ", limits: [" + lo + ", " + hi + "]";
    }
    body += "}\n";
    if (!why_a.empty()) notes.push_back(j + " a: " + why_a);
    if (!why_d.empty()) notes.push_back(j + " d: " + why_d);
    if (alpha_rounded) notes.push_back(j + " alpha: " + kAngleNote);
    if (theta_rounded) notes.push_back(j + " theta: " + kAngleNote);
  }
  body += frame_text(dh.base, "base", notes);
  body += frame_text(dh.tool, "tool", notes);

  std::string head;
  const auto& c = m.imported;
  const std::string n = std::to_string(dh.rows.size());
  comment(head, m.name + ": converted from " + source + " by kinegen convert" +
                    (c ? " (chain '" + c->base + "' to '" + c->tip + "')" : "") + ". " +
                    (standard ? "Standard DH: T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha)"
                              : "Modified DH: T_i = Rx(alpha) Tx(a) Rz(theta) Tz(d)") +
                    "; base: the URDF's base link to frame 0; tool: frame " + n +
                    " to the tip link. The joint variables are the URDF's.");
  if (c && !c->names.empty()) {
    std::string names = "Joint names made identifiers:";
    for (const auto& [written, id] : c->names) names += " " + written + " -> " + id + ";";
    comment(head, names);
  }
  if (c && !c->snapped.empty()) {
    comment(head, "Read exactly (snapped within " + shortest_double(c->snap_tolerance) + "):");
    for (const auto& s : c->snapped)
      comment(head, s.element + " = " + s.written + " -> " + s.exact, 2);
  }
  comment(head, "Free choices:");
  for (const auto& ch : dh.choices) comment(head, ch, 2);
  if (notes.empty()) {
    comment(head, "Every value is exact.");
  } else {
    comment(head, "Not exact, rounded to " + std::to_string(kDigits) +
                      " significant digits (the spec's limit; 'numeric': computed in long double "
                      "where the URDF's geometry is not exact, as with angles that are not "
                      "multiples of 15deg):");
    for (const auto& note : notes) comment(head, note, 2);
  }
  if (!limit_notes.empty()) {
    comment(head, "Limits:");
    for (const auto& note : limit_notes) comment(head, note, 2);
  }
  for (const auto& e : extra) comment(head, e);
  return head + body;
}

}  // namespace kinegen::urdf
