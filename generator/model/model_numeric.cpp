#include "model/model_numeric.hpp"

#include <cmath>
#include <random>

namespace kinegen {

namespace {

using M3 = std::array<std::array<long double, 3>, 3>;
using V3 = std::array<long double, 3>;
constexpr long double kPi = 3.141592653589793238462643383279502884L;

long double parameter_value(const ArmModel& m, const std::string& name) {
  if (const ParameterSpec* p = m.find_parameter(name)) return p->value.to_double();
  throw std::logic_error("arm model: undefined parameter " + name);
}

long double angle_of(const ArmModel& m, const AngleValue& a) {
  switch (a.kind) {
    case AngleValue::Kind::PiMultiple:
      return a.number.to_double() * kPi;
    case AngleValue::Kind::Radians:
      return a.number.to_double();
    case AngleValue::Kind::Constant:
      return a.sign * static_cast<long double>(a.radians);
    case AngleValue::Kind::Param:
      return a.sign * parameter_value(m, a.param);
  }
  return 0;
}

long double length_of(const ArmModel& m, const LengthValue& l) {
  return l.param.empty() ? static_cast<long double>(l.number.to_double())
                         : l.sign * parameter_value(m, l.param);
}

V3 column(const M3& R, int k) { return {R[0][k], R[1][k], R[2][k]}; }

}  // namespace

NumericKinematics numeric_kinematics(const ArmModel& m, const std::vector<double>& q) {
  M3 R{};
  for (int k = 0; k < 3; ++k) R[k][k] = 1;
  V3 p{0, 0, 0};
  struct Axis {
    int joint;
    bool rotation;
    V3 z, o;
  };
  std::vector<Axis> axes;
  for (const ChainOp& op : m.ops) {
    const int k = op.axis();
    const long double scale = op.scale.to_double();
    if (op.joint >= 0) {
      V3 z = column(R, k);
      for (auto& c : z) c *= scale;
      axes.push_back({op.joint, op.is_rotation(), z, p});
    }
    const long double move = op.joint >= 0 ? scale * q[op.joint] : 0;
    if (!op.is_rotation()) {
      const long double l = length_of(m, op.length) + move;
      for (int r = 0; r < 3; ++r) p[r] += R[r][k] * l;
      continue;
    }
    const long double t = angle_of(m, op.angle) + move, c = std::cos(t), s = std::sin(t);
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (int r = 0; r < 3; ++r) {
      const long double ri = R[r][i], rj = R[r][j];
      R[r][i] = c * ri + s * rj;
      R[r][j] = -s * ri + c * rj;
    }
  }
  NumericKinematics out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.T[r][c] = R[r][c];
    out.T[r][3] = p[r];
  }
  out.J.assign(m.dof(), {0, 0, 0, 0, 0, 0});
  for (const Axis& a : axes) {
    auto& col = out.J[a.joint];
    if (!a.rotation) {
      for (int r = 0; r < 3; ++r) col[r] += a.z[r];
      continue;
    }
    const V3 d{p[0] - a.o[0], p[1] - a.o[1], p[2] - a.o[2]};
    col[0] += a.z[1] * d[2] - a.z[2] * d[1];
    col[1] += a.z[2] * d[0] - a.z[0] * d[2];
    col[2] += a.z[0] * d[1] - a.z[1] * d[0];
    for (int r = 0; r < 3; ++r) col[3 + r] += a.z[r];
  }
  return out;
}

Residual model_residual(const ArmModel& a, const ArmModel& b, int count, unsigned seed) {
  Residual res;
  res.count = count;
  res.seed = seed;
  if (a.dof() != b.dof()) throw std::logic_error("model_residual: different numbers of joints");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), slide(-0.5, 0.5);
  for (int t = 0; t < count; ++t) {
    std::vector<double> q(a.dof());
    for (int j = 0; j < a.dof(); ++j)
      q[j] = a.joints[j].type == JointType::Prismatic ? slide(rng) : angle(rng);
    const NumericKinematics x = numeric_kinematics(a, q), y = numeric_kinematics(b, q);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) res.fk = std::max(res.fk, std::fabs(x.T[r][c] - y.T[r][c]));
    for (int j = 0; j < a.dof(); ++j)
      for (int r = 0; r < 6; ++r)
        res.jacobian = std::max(res.jacobian, std::fabs(x.J[j][r] - y.J[j][r]));
  }
  return res;
}

}  // namespace kinegen
