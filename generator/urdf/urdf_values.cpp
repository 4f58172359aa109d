#include "urdf/urdf_values.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "urdf/urdf_error.hpp"

namespace kinegen::urdf {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;
constexpr double kNearMiss = 1e-3;
constexpr int kMaxExponent = 400;
constexpr size_t kMaxTokenChars = 100;

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?, exactly.
std::optional<numeric> exact_decimal(const std::string& t) {
  if (t.empty() || t.size() > kMaxTokenChars) return std::nullopt;
  size_t i = 0;
  int sign = 1;
  if (t[i] == '+' || t[i] == '-') sign = t[i++] == '-' ? -1 : 1;
  numeric mant = 0;
  int digits = 0, scale = 0;
  for (; i < t.size() && is_digit(t[i]); ++i, ++digits) mant = mant * 10 + (t[i] - '0');
  if (i < t.size() && t[i] == '.')
    for (++i; i < t.size() && is_digit(t[i]); ++i, ++digits, --scale)
      mant = mant * 10 + (t[i] - '0');
  if (digits == 0) return std::nullopt;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    int esign = 1, e = 0, edigits = 0;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) esign = t[i++] == '-' ? -1 : 1;
    for (; i < t.size() && is_digit(t[i]); ++i, ++edigits) {
      e = e * 10 + (t[i] - '0');
      if (e > kMaxExponent) return std::nullopt;
    }
    if (edigits == 0) return std::nullopt;
    scale += esign * e;
  }
  if (i != t.size()) return std::nullopt;
  return sign * mant * numeric(10).power(scale);
}

std::string pi_text(const numeric& k) {  // k * pi, k rational in (-1, 1]
  if (k.is_zero()) return "0";
  const numeric p = k.numer(), q = k.denom();
  std::string s = p == 1 ? "pi" : p == -1 ? "-pi" : exact_text(p) + "*pi";
  return q == 1 ? s : s + "/" + exact_text(q);
}

struct Special {
  long double value;
  const char* text;
};

// An exact value's text for the log.
const Special kComponents[] = {{0.0L, "0"},
                               {1.0L, "1"},
                               {-1.0L, "-1"},
                               {0.5L, "1/2"},
                               {-0.5L, "-1/2"},
                               {0.70710678118654752440L, "sqrt(2)/2"},
                               {-0.70710678118654752440L, "-sqrt(2)/2"},
                               {0.86602540378443864676L, "sqrt(3)/2"},
                               {-0.86602540378443864676L, "-sqrt(3)/2"}};

ex component_value(int k) {
  switch (k) {
    case 0:
      return 0;
    case 1:
      return 1;
    case 2:
      return -1;
    case 3:
      return numeric(1, 2);
    case 4:
      return numeric(-1, 2);
    case 5:
      return GiNaC::sqrt(ex(2)) / 2;
    case 6:
      return -GiNaC::sqrt(ex(2)) / 2;
    case 7:
      return GiNaC::sqrt(ex(3)) / 2;
    default:
      return -GiNaC::sqrt(ex(3)) / 2;
  }
}

long double to_long_double(const numeric& v) {
  // Numerator and denominator apart keep 1e-51 and 17-digit values accurate.
  const numeric p = v.numer(), q = v.denom();
  if (abs(p) < numeric(1e300) && q < numeric(1e300))
    return static_cast<long double>(p.to_double()) / static_cast<long double>(q.to_double());
  return static_cast<long double>(v.to_double());
}

void log_value(SnapLog& log, bool snapped, const std::string& element, const std::string& written,
               const std::string& exact, long double diff, SourcePos pos) {
  SnappedValue s{element, written, exact, static_cast<double>(diff), "", pos};
  if (snapped) {
    log.snapped.push_back(s);
  } else {
    s.snap_option = snap_option_for(std::fabs(static_cast<double>(diff)));
    log.near_misses.push_back(s);
  }
}

}  // namespace

std::string exact_text(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

std::string snap_option_for(double difference) {
  int e = static_cast<int>(std::ceil(std::log10(difference)));
  if (std::pow(10.0, e) < difference) ++e;
  return "1e" + std::to_string(e);
}

std::vector<std::string> tokens_of(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (!cur.empty()) out.push_back(cur), cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::vector<numeric> read_numbers(const std::string& file, const XmlAttr& a,
                                  const std::string& what, size_t count,
                                  const std::vector<numeric>& fallback) {
  if (!a.value) return fallback;
  const auto toks = tokens_of(*a.value);
  std::vector<numeric> out;
  for (const auto& t : toks) {
    auto v = exact_decimal(t);
    if (!v) break;
    out.push_back(*v);
  }
  if (out.size() != count || toks.size() != count)
    throw UrdfError(file, a.line,
                    what + " must be " + std::to_string(count) +
                        " decimal numbers (e.g. '0 0.1 -1.5e-3', exponents up to 400); found '" +
                        *a.value + "'");
  // As in robot specs: no arm needs more, and angles are reduced by converting to integers.
  for (size_t k = 0; k < out.size(); ++k)
    if (abs(out[k]) > numeric(1000000))
      throw UrdfError(file, a.line,
                      what + ": '" + toks[k] + "' is too large; values are accepted up to 1e6 " +
                          "in magnitude (metres, radians)");
  return out;
}

AngleValue snapped_angle(const numeric& v, const std::string& written, const std::string& element,
                         SourcePos pos, SnapLog& log) {
  AngleValue a;
  a.text = written;
  a.pos = pos;
  if (v.is_zero()) return a;  // PiMultiple 0
  const long double x = to_long_double(v), step = kPi / 12;
  const long double k = std::round(x / step);
  const long double diff = x - k * step;
  if (std::fabs(diff) <= kNearMiss) {
    // Into (-1, 1]: the ring reads multiples of pi there.
    long r = ((static_cast<long>(k) % 24) + 24) % 24;
    if (r > 12) r -= 24;
    const numeric m = numeric(r) / 12;
    const bool snap = std::fabs(diff) <= log.tolerance;
    log_value(log, snap, element, written, pi_text(m), diff, pos);
    if (snap) {
      a.kind = AngleValue::Kind::PiMultiple;
      a.number = m;
      return a;
    }
  }
  a.kind = AngleValue::Kind::Radians;
  a.number = v;
  return a;
}

ex snapped_component(const numeric& v, const std::string& written, const std::string& element,
                     SourcePos pos, SnapLog& log) {
  const long double x = to_long_double(v);
  int best = 0;
  for (int k = 1; k < 9; ++k)
    if (std::fabs(x - kComponents[k].value) < std::fabs(x - kComponents[best].value)) best = k;
  const long double diff = x - kComponents[best].value;
  const bool exact_already = best < 5 && v == ex_to<numeric>(component_value(best));
  if (!exact_already && std::fabs(diff) <= kNearMiss) {
    const bool snap = std::fabs(diff) <= log.tolerance;
    log_value(log, snap, element, written, kComponents[best].text, diff, pos);
    if (snap) return component_value(best);
  }
  return exact_already ? component_value(best) : ex(v);
}

}  // namespace kinegen::urdf
