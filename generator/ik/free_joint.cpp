#include "ik/free_joint.hpp"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <random>
#include <stdexcept>

#include "symbolic/chain.hpp"
#include "symbolic/exact_rank.hpp"
#include "symbolic/kinematics.hpp"

namespace kinegen {

std::unique_ptr<FreeJointArm> free_joint_arm(const ArmModel& model, int free) {
  auto arm = std::make_unique<FreeJointArm>();
  ArmModel& m = arm->model;
  m.file = model.file;
  m.name = model.name;
  m.parameters = model.parameters;
  m.parameters.push_back({kFreeJointParameter, 0, {}});
  m.task_rows = model.task_rows;
  for (int j = 0; j < model.dof(); ++j)
    if (j != free) m.joints.push_back(model.joints[j]);
  const bool revolute = model.joints[free].type == JointType::Revolute;
  for (const ChainOp& op : model.ops) {
    ChainOp kept = op;
    if (op.joint == free) {
      // The op's constant part stays; the free variable (times the op's scale, 1 or -1) becomes a
      // constant op about the same axis after it (rotations about one axis commute, as do
      // translations along one).
      kept.joint = -1;
      ChainOp var;
      var.kind = op.kind;
      if (revolute) {
        var.angle.kind = AngleValue::Kind::Param;
        var.angle.param = kFreeJointParameter;
        var.angle.sign = op.scale < 0 ? -1 : 1;
        var.angle.text = kFreeJointParameter;
      } else {
        if (op.scale != 1 && op.scale != -1)
          throw std::logic_error("free_joint_arm: a free slide scaled by other than 1 or -1");
        var.length.param = kFreeJointParameter;
        var.length.sign = op.scale < 0 ? -1 : 1;
      }
      m.ops.push_back(kept);
      m.ops.push_back(var);
    } else {
      if (kept.joint > free) --kept.joint;
      m.ops.push_back(kept);
    }
  }
  // Each kept joint's link frame: its ops in the original model plus those inserted before them.
  int inserted = 0, k = 0;
  std::vector<int> shift(model.ops.size() + 1, 0);
  for (const ChainOp& op : model.ops) {
    shift[k++] = inserted;
    if (op.joint == free) ++inserted;
  }
  shift[k] = inserted;
  for (int j = 0; j < model.dof(); ++j)
    if (j != free) {
      const int e = model.link_end[j];
      m.link_end.push_back(e + shift[e]);
    }
  arm->ring = std::make_unique<Ring>(m);
  arm->chain = lower_to_chain(m, *arm->ring);
  return arm;
}

namespace {

// The generic rank of the six-joint arm's Jacobian: exact at random rational points, the highest
// of up to six (a nonzero minor at one proves rank 6; a point of small rationals lands on a
// singular set, t = tan(q/2) = 0 for one, often enough that one or two points are not enough).
int generic_rank(const FreeJointArm& arm) {
  const SymMatrix J = base_jacobian(*arm.ring, arm.chain);
  std::mt19937_64 rng(15);
  int r = 0;
  for (int k = 0; k < 6 && r < 6; ++k)
    r = std::max(r, exact_rank(*arm.ring, J, random_rational_point(*arm.ring, rng)).rank);
  return r;
}

// The closed-form family of the arm with joint `free` fixed, or Family::None with the reason.
IkMethod with_free(const ArmModel& model, int free) {
  std::shared_ptr<FreeJointArm> arm = free_joint_arm(model, free);
  IkMethod m = derive_ik(*arm->ring, arm->chain, arm->model);
  if (m.family != IkMethod::Family::None && generic_rank(*arm) < 6) {
    m = IkMethod{};
    m.reason =
        "the other six joints have a Jacobian of generic rank below 6 (they reach no open "
        "set of poses)";
  }
  m.free_joint = free;
  m.sub = std::move(arm);
  return m;
}

std::string joint_list(const ArmModel& model) {
  std::string s;
  for (int j = 0; j < model.dof(); ++j) s += (j ? ", " : "") + model.joints[j].name;
  return s;
}

}  // namespace

IkMethod derive_free_joint_ik(const ArmModel& model) {
  const int n = model.dof();
  if (model.ik_free_joint >= 0) {
    IkMethod m = with_free(model, model.ik_free_joint);
    const std::string name = model.joints[model.ik_free_joint].name;
    m.free_choice = "given by --ik-free";
    if (m.family == IkMethod::Family::None)
      m.reason = "with joint " + name + " free (--ik-free): " + m.reason;
    return m;
  }
  std::vector<int> order(n);
  for (int j = 0; j < n; ++j) order[j] = j;
  const int middle = (n - 1) / 2;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::abs(a - middle) < std::abs(b - middle); });
  // A closed form first; the general 6R elimination (16 solutions, slower) only where no joint
  // leaves one.
  std::string tried;
  std::optional<IkMethod> general;
  for (int j : order) {
    IkMethod m = with_free(model, j);
    const std::string name = model.joints[j].name;
    if (m.family == IkMethod::Family::General6R) {
      if (!general) general = std::move(m);
    } else if (m.family != IkMethod::Family::None) {
      m.free_choice =
          "the first joint, by distance from the middle joint (ties: the lower), "
          "whose fixing leaves a closed-form six-joint arm of rank 6" +
          (tried.empty() ? "" : " (not " + tried + ")");
      return m;
    }
    tried += (tried.empty() ? "" : ", ") + name;
  }
  if (general) {
    general->free_choice =
        "no joint leaves a closed-form six-joint arm when fixed; the first joint, by distance "
        "from the middle joint (ties: the lower), whose fixing leaves a general six-joint arm of "
        "rank 6";
    return std::move(*general);
  }
  IkMethod m;
  m.reason =
      "seven joints: no joint (of " + joint_list(model) +
      ") leaves, when fixed, a six-joint arm of rank 6 with an analytic inverse (a closed form, "
      "or the general 6R elimination for six revolute joints)";
  return m;
}

}  // namespace kinegen
