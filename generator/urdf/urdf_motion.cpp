// The motion of an actuated URDF joint as ops: about or along its (normalised) axis, by
// scale * q + offset.
#include <cmath>

#include "model/arm_model.hpp"
#include "urdf/urdf_error.hpp"
#include "urdf/urdf_values.hpp"

namespace kinegen::urdf {

using GiNaC::ex;
using GiNaC::numeric;
using Kind = ChainOp::Kind;

namespace {

double value_of(const ex& e) { return GiNaC::ex_to<numeric>(GiNaC::evalf(e)).to_double(); }

std::string text_of(const ex& e) { return exact_text(e); }

// atan2(y, x) for exact y, x: a multiple of pi/12 where it is one exactly (checked in
// Q(sqrt(2), sqrt(3))), else a constant angle known by its text.
AngleValue direction_angle(const ex& y, const ex& x, const std::string& y_text) {
  AngleValue a;
  const long double angle =
      std::atan2(static_cast<long double>(value_of(y)), static_cast<long double>(value_of(x)));
  const long double step = 3.141592653589793238462643383279502884L / 12;
  const long k = std::lround(static_cast<double>(angle / step));
  const ex c = GiNaC::cos(k * GiNaC::Pi / 12), s = GiNaC::sin(k * GiNaC::Pi / 12);
  const bool same_line = GiNaC::expand(x * s - y * c).is_zero();
  const bool same_side = value_of(x) * value_of(c) + value_of(y) * value_of(s) > 0;
  if (same_line && same_side) {
    long r = ((k % 24) + 24) % 24;
    if (r > 12) r -= 24;
    a.kind = AngleValue::Kind::PiMultiple;
    a.number = numeric(r) / 12;
    a.text = exact_text(a.number) + "*pi";
    return a;
  }
  a.kind = AngleValue::Kind::Constant;
  a.text = "atan2(" + y_text + ", " + text_of(x) + ")";
  a.radians = static_cast<double>(angle);
  return a;
}

void push_angle(std::vector<ChainOp>& ops, Kind kind, const AngleValue& a, int sign) {
  if (a.is_zero()) return;
  AngleValue b = a;
  if (sign < 0) {
    if (b.kind == AngleValue::Kind::Constant)
      b.sign = -b.sign;
    else if (b.number != 1)
      b.number = -b.number;
  }
  ops.push_back({kind, b, {}, -1});
}

}  // namespace

void push_motion(const std::string& file, const UrdfJointXml& j, int joint, const numeric& scale,
                 const numeric& offset, SnapLog& log, std::vector<ChainOp>& ops) {
  const bool prismatic = j.type == "prismatic";
  const std::string where = "joint '" + j.name + "' <axis> xyz";
  const auto axis = read_numbers(file, j.axis, where, 3, {1, 0, 0});
  const auto written =
      j.axis.value ? tokens_of(*j.axis.value) : std::vector<std::string>{"1", "0", "0"};
  std::array<ex, 3> a;
  for (int k = 0; k < 3; ++k)
    a[k] = snapped_component(axis[k], written[k], where + "[" + std::to_string(k) + "]",
                             {j.axis.line, 0}, log);
  if (a[0].is_zero() && a[1].is_zero() && a[2].is_zero())
    throw UrdfError(file, j.axis.line,
                    "joint '" + j.name + "' is " + j.type +
                        " with a zero axis; an actuated joint needs a direction (e.g. '0 0 1')");
  int nonzero = 0, along = 0;
  for (int k = 0; k < 3; ++k)
    if (!a[k].is_zero()) ++nonzero, along = k;
  // A negative axis reverses the whole joint value, scale * q + offset.
  const int sign = nonzero == 1 && value_of(a[along]) < 0 ? -1 : 1;
  ChainOp motion;
  motion.joint = joint;
  motion.scale = scale * sign;
  if (prismatic) {
    motion.length.number = offset * sign;
  } else if (!offset.is_zero()) {
    motion.angle =
        snapped_angle(offset * sign, exact_text(offset * sign),
                      "joint '" + j.name + "' <mimic> offset", {j.mimic_joint.line, 0}, log);
  }
  if (nonzero == 1) {  // +-x, +-y, +-z: the motion itself
    motion.kind = static_cast<Kind>((prismatic ? 3 : 0) + along);
    ops.push_back(motion);
    return;
  }
  // M = Rz(phi) Ry(theta) turns z onto the axis; the motion is M Rz(q) M^-1 (or Tz).
  const ex rho2 = GiNaC::expand(a[0] * a[0] + a[1] * a[1]);
  const AngleValue phi = direction_angle(a[1], a[0], text_of(a[1]));
  const AngleValue theta = direction_angle(GiNaC::sqrt(rho2), a[2], "sqrt(" + text_of(rho2) + ")");
  push_angle(ops, Kind::Rz, phi, 1);
  push_angle(ops, Kind::Ry, theta, 1);
  motion.kind = prismatic ? Kind::Tz : Kind::Rz;
  ops.push_back(motion);
  push_angle(ops, Kind::Ry, theta, -1);
  push_angle(ops, Kind::Rz, phi, -1);
}

}  // namespace kinegen::urdf
