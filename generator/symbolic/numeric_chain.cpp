#include "symbolic/numeric_chain.hpp"

#include <cmath>
#include <random>

#include "symbolic/chain_algorithm.hpp"

namespace kinegen {

namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;

long double parameter_value(const ArmModel& m, const std::string& name) {
  if (const ParameterSpec* p = m.find_parameter(name)) return p->value.to_double();
  throw std::logic_error("arm model: undefined parameter " + name);
}

long double constant_angle(const ArmModel& m, const AngleValue& a) {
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

long double constant_length(const ArmModel& m, const LengthValue& l) {
  return l.param.empty() ? static_cast<long double>(l.number.to_double())
                         : l.sign * parameter_value(m, l.param);
}

// The chain algorithm's view of a model: its ops, and each joint's first op.
struct ModelChain {
  const std::vector<ChainOp>& ops;
  std::vector<int> joint_op;
};

// Long doubles at one configuration: an op's angle or length is its constant plus scale * q.
class LongDoubleAlgebra {
 public:
  using Value = long double;
  LongDoubleAlgebra(const ArmModel& m, const std::vector<double>& q) : m_(m), q_(q) {}
  Value zero() const { return 0; }
  Value one() const { return 1; }
  Value add(Value x, Value y) const { return x + y; }
  Value sub(Value x, Value y) const { return x - y; }
  Value mul(Value x, Value y) const { return x * y; }
  Value neg(Value x) const { return -x; }
  Value finish(Value x) const { return x; }
  Value scale_of(const ChainOp& op) const { return op.scale.to_double(); }
  Value cos_of(const ChainOp& op) const { return std::cos(angle(op)); }
  Value sin_of(const ChainOp& op) const { return std::sin(angle(op)); }
  Value length_of(const ChainOp& op) const { return constant_length(m_, op.length) + move(op); }

 private:
  Value move(const ChainOp& op) const { return op.joint >= 0 ? scale_of(op) * q_[op.joint] : 0; }
  Value angle(const ChainOp& op) const { return constant_angle(m_, op.angle) + move(op); }
  const ArmModel& m_;
  const std::vector<double>& q_;
};

}  // namespace

NumericKinematics numeric_kinematics(const ArmModel& m, const std::vector<double>& q) {
  ModelChain chain{m.ops, std::vector<int>(m.dof(), -1)};
  for (size_t k = m.ops.size(); k-- > 0;)
    if (m.ops[k].joint >= 0) chain.joint_op[m.ops[k].joint] = static_cast<int>(k);
  LongDoubleAlgebra alg(m, q);
  const auto poses = chain_poses(alg, chain);
  const auto& tool = poses.back();
  NumericKinematics out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.T[r][c] = tool.R[r][c];
    out.T[r][3] = tool.p[r];
  }
  out.J = jacobian_columns(alg, chain, poses, static_cast<int>(m.ops.size()));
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
