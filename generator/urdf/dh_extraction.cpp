#include "urdf/dh_extraction.hpp"

#include <cmath>

#include "urdf/urdf_error.hpp"
#include "urdf/urdf_xml.hpp"

namespace kinegen::urdf {

using GiNaC::numeric;
using Kind = ChainOp::Kind;

namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;

std::pair<Num, Num> cos_sin(const AngleValue& a) {
  switch (a.kind) {
    case AngleValue::Kind::PiMultiple:
      if ((a.number * 12).is_integer()) return cos_sin_15deg((a.number * 12).to_int());
      return {Num::approx(std::cos(a.number.to_double() * kPi)),
              Num::approx(std::sin(a.number.to_double() * kPi))};
    case AngleValue::Kind::Radians:
      return {Num::approx(std::cos(static_cast<long double>(a.number.to_double()))),
              Num::approx(std::sin(static_cast<long double>(a.number.to_double())))};
    case AngleValue::Kind::Constant: {
      const long double x = a.sign * static_cast<long double>(a.radians);
      return {Num::approx(std::cos(x)), Num::approx(std::sin(x))};
    }
    case AngleValue::Kind::Param:
      break;
  }
  throw std::logic_error("DH extraction: a parameter angle in an imported model");
}

Num length_of(const LengthValue& l) {
  if (!l.param.empty()) throw std::logic_error("DH extraction: a parameter in an imported model");
  return Num::rational(l.number);
}

// The pose of one op (at q = 0: its constant part).
Pose op_pose(const ChainOp& op) {
  Pose p = Pose::identity();
  if (!op.is_rotation()) {
    p.p[op.axis()] = length_of(op.length);
    return p;
  }
  const auto [c, s] = cos_sin(op.angle);
  const int k = op.axis(), i = (k + 1) % 3, j = (k + 2) % 3;
  // Rotation about axis k: e_i -> c e_i + s e_j, e_j -> -s e_i + c e_j.
  p.col[i] = Vec{0, 0, 0};
  p.col[j] = Vec{0, 0, 0};
  p.col[i][i] = c;
  p.col[i][j] = s;
  p.col[j][i] = -s;
  p.col[j][j] = c;
  return p;
}

Vec unit(int k) {
  Vec v{0, 0, 0};
  v[k] = 1;
  return v;
}

Vec normalized(const Vec& v) {
  const Num n = sqrt_of(dot(v, v));
  return {v[0] / n, v[1] / n, v[2] / n};
}

// v without its component along the unit vector u.
Vec reject(const Vec& v, const Vec& u) { return v - dot(v, u) * u; }

// A unit vector perpendicular to u: the first of `candidates` that is not along u, projected.
Vec perpendicular(const Vec& u, const std::vector<Vec>& candidates) {
  for (const Vec& c : candidates) {
    const Vec r = reject(c, u);
    if (!is_zero(r, 1e-9L)) return normalized(r);
  }
  return normalized(reject(unit(0), u));
}

Angle about(const Vec& from, const Vec& to, const Vec& axis) {
  return angle_from_cos_sin(dot(from, to), dot(cross(from, to), axis));
}

// The frame's {xyz, rpy} (URDF: R = Rz(yaw) Ry(pitch) Rx(roll)), exact where the angles are
// multiples of 15 degrees.
ExtractedFrame frame_of(const Pose& f) {
  ExtractedFrame out;
  out.xyz = f.p;
  const Num r20 = f.r(2, 0);
  std::optional<int> pitch_k;
  if (r20.exact)
    for (int k = -6; k <= 6 && !pitch_k; ++k)
      if ((cos_sin_15deg(k).second + r20).is_zero()) pitch_k = k;
  Angle pitch;
  Num cp;
  if (pitch_k) {
    pitch.k = pitch_k;
    pitch.rad = *pitch_k * kPi / 12;
    cp = cos_sin_15deg(*pitch_k).first;
  } else {
    const long double h = std::hypot(f.r(0, 0).v, f.r(1, 0).v);
    pitch.rad = std::atan2(-r20.v, h);
    cp = Num::approx(h);
  }
  out.rpy[1] = pitch;
  if (cp.is_zero(1e-12L)) {  // gimbal lock: yaw 0, R = Ry(pitch) Rx(roll)
    out.rpy[2] = Angle{0, 0};
    out.rpy[0] = angle_of(f.r(1, 1), -f.r(1, 2));
  } else {
    out.rpy[2] = angle_of(f.r(0, 0), f.r(1, 0));
    out.rpy[0] = angle_of(f.r(2, 2), f.r(2, 1));
  }
  return out;
}

bool frame_exact(const ExtractedFrame& f) {
  for (int k = 0; k < 3; ++k)
    if (!f.xyz[k].exact || !f.rpy[k].exact()) return false;
  return true;
}

std::string pair_text(const std::vector<ModelJoint>& js, int i) {
  return std::to_string(i + 1) + " and " + std::to_string(i + 2) + " (" + js[i].name + ", " +
         js[i + 1].name + ")";
}

// A joint that moves more than one op has a mimic joint: the first such mimic joint of `master`,
// named at its <mimic> element's line.
[[noreturn]] void refuse_mimic(const ArmModel& m, const ModelJoint& master) {
  std::string mimic;
  int line = master.pos.line;
  if (m.imported) {
    std::string written = master.name;  // the master as the URDF writes it
    for (const auto& [w, id] : m.imported->names)
      if (id == master.name) written = w;
    for (const auto& text : m.imported->mimic) {  // "name = multiplier * master + offset"
      const auto eq = text.find(" = "), times = text.find(" * "), plus = text.rfind(" + ");
      if (eq == std::string::npos || times == std::string::npos || plus == std::string::npos)
        continue;
      if (text.substr(times + 3, plus - times - 3) != written) continue;
      mimic = text.substr(0, eq);
      for (const auto& j : read_urdf_xml(m.file).joints)
        if (j.name == mimic) line = j.mimic_joint.line ? j.mimic_joint.line : j.line;
      break;
    }
  }
  throw UrdfError(m.file, line,
                  "joint '" + (mimic.empty() ? "?" : mimic) + "' mimics joint '" + master.name +
                      "': a DH table has one row, one axis, per joint variable, so a chain "
                      "with mimic joints has no DH description (analyze and plot take it)");
}

}  // namespace

DhExtraction extract_dh(const ArmModel& m, Convention convention) {
  const int n = m.dof();
  DhExtraction out;
  out.convention = convention;
  // The axes at q = 0 in the base link's frame: a point and a unit direction, signed so that the
  // joint's variable turns (slides) positively about (along) it.
  std::vector<Vec> point(n), dir(n);
  std::vector<int> ops_of(n, 0);
  Pose pose = Pose::identity();
  for (const ChainOp& op : m.ops) {
    if (op.joint >= 0 && ops_of[op.joint]++ == 0) {
      point[op.joint] = pose.p;
      dir[op.joint] = Num::rational(op.scale) * pose.col[op.axis()];
    }
    pose = compose(pose, op_pose(op));
  }
  for (int j = 0; j < n; ++j)
    if (ops_of[j] != 1) refuse_mimic(m, m.joints[j]);
  const Pose tip = pose;

  // Per pair of consecutive axes i, i+1: the common normal from f[i] on axis i to g[i] on axis
  // i+1, along x[i], of length a[i], twist alpha[i]. g[-1] and x[-1] are frame 0's origin and
  // x axis; f[n-1] and x[n-1] frame n's.
  std::vector<Vec> f(n), g(n), x(n);
  std::vector<Num> a(n, 0);
  std::vector<Angle> alpha(n, Angle{0, 0});
  const Vec g0 = reject(point[0], dir[0]);  // frame 0: the point of axis 1 nearest the origin
  const Vec x0 = perpendicular(dir[0], {unit(0), unit(1)});
  out.choices.push_back(
      "frame 0 (free): z along the axis of joint 1, origin the point of it nearest the base "
      "link's origin, x the base link's x (y where x is along the axis) made perpendicular");
  for (int i = 0; i + 1 < n; ++i) {
    const Vec& prev_g = i == 0 ? g0 : g[i - 1];
    const Vec& prev_x = i == 0 ? x0 : x[i - 1];
    const Vec& u = dir[i];
    const Vec& v = dir[i + 1];
    const Vec nn = cross(u, v);
    const Num n2 = dot(nn, nn);
    if (!n2.is_zero(1e-24L)) {
      const Vec w = point[i + 1] - point[i];
      const Num t = dot(cross(w, v), nn) / n2, s = dot(cross(w, u), nn) / n2;
      f[i] = point[i] + t * u;
      g[i] = point[i + 1] + s * v;
      const Num len = sqrt_of(n2);
      x[i] = {nn[0] / len, nn[1] / len, nn[2] / len};
      a[i] = dot(g[i] - f[i], x[i]);
      if (a[i].is_zero()) {
        a[i] = 0;
        g[i] = f[i];
        const bool flip = dot(x[i], prev_x).v < 0;
        if (flip) x[i] = -1 * x[i];
        out.choices.push_back("axes " + pair_text(m.joints, i) + " intersect: the sign of x" +
                              std::to_string(i + 1) + " is free (chose " + (flip ? "-" : "+") +
                              "axis " + std::to_string(i + 1) + " x axis " + std::to_string(i + 2) +
                              ", theta" + std::to_string(i + 1) + " within +-90deg)");
      } else if (a[i].v < 0) {
        x[i] = -1 * x[i];
        a[i] = -a[i];
      }
    } else {
      const Vec r = reject(point[i + 1] - prev_g, u);
      f[i] = prev_g;
      if (is_zero(r)) {
        g[i] = prev_g;
        x[i] = prev_x;
        a[i] = 0;
        out.choices.push_back("axes " + pair_text(m.joints, i) + " coincide: x" +
                              std::to_string(i + 1) + " is free (chose x" + std::to_string(i) +
                              "), and so is d" + std::to_string(i + 1) + " (chose 0)");
      } else {
        a[i] = sqrt_of(dot(r, r));
        x[i] = {r[0] / a[i], r[1] / a[i], r[2] / a[i]};
        g[i] = prev_g + r;
        out.choices.push_back("axes " + pair_text(m.joints, i) + " are parallel: d" +
                              std::to_string(i + 1) + " is free (chose 0)");
      }
    }
    alpha[i] = about(u, v, x[i]);
  }
  // Frame n: z along the last axis, origin the point of it nearest the tip's origin, x the tip's
  // x (or y) made perpendicular; the tool frame takes the rest.
  const Vec& un = dir[n - 1];
  f[n - 1] = point[n - 1] + dot(tip.p - point[n - 1], un) * un;
  x[n - 1] = perpendicular(un, {tip.col[0], tip.col[1]});
  out.choices.push_back("frame " + std::to_string(n) + " (free): z along the axis of joint " +
                        std::to_string(n) +
                        ", origin the point of it nearest the tip's origin, x the tip's x (y "
                        "where x is along the axis) made perpendicular");

  for (int i = 0; i < n; ++i) {
    const Vec& prev_g = i == 0 ? g0 : g[i - 1];
    const Vec& prev_x = i == 0 ? x0 : x[i - 1];
    ExtractedRow row;
    row.type = m.joints[i].type;
    row.name = m.joints[i].name;
    row.limits = m.joints[i].limits;
    row.d = dot(f[i] - prev_g, dir[i]);
    if (row.d.is_zero()) row.d = 0;
    row.theta = about(prev_x, x[i], dir[i]);
    const int k = convention == Convention::Standard ? i : i - 1;  // the normal of the row
    row.a = k >= 0 && k + 1 < n ? a[k] : Num(0);
    row.alpha = k >= 0 && k + 1 < n ? alpha[k] : Angle{0, 0};
    out.exact = out.exact && row.a.exact && row.d.exact && row.alpha.exact() && row.theta.exact();
    out.rows.push_back(row);
  }
  auto axes = [](const Vec& o, const Vec& xa, const Vec& z) {
    Pose p;
    p.col = {xa, cross(z, xa), z};
    p.p = o;
    return p;
  };
  out.base = frame_of(axes(g0, x0, dir[0]));
  out.tool = frame_of(compose(inverse(axes(f[n - 1], x[n - 1], un)), tip));
  out.exact = out.exact && frame_exact(out.base) && frame_exact(out.tool);
  return out;
}

}  // namespace kinegen::urdf
