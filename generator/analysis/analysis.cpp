#include "analysis/analysis.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>

#include "symbolic/budget_advice.hpp"
#include "symbolic/exact_rank.hpp"
#include "symbolic/numeric_jacobian.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

// Joint axes (direction, point) in the base frame at configuration q, from the symbolic chain.
struct Axis {
  Eigen::Vector3d z, o;
};

std::vector<Axis> axes_at(const Ring& ring, const Chain& chain, const std::vector<Transform>& rel,
                          const std::vector<double>& q) {
  std::vector<Axis> out;
  for (size_t j = 0; j < chain.joint_op.size(); ++j) {
    const int op = chain.joint_op[j], axis = chain.joint_axis(static_cast<int>(j));
    Axis a;
    for (int k = 0; k < 3; ++k) {
      a.z[k] = ring.evaluate(rel[op].R[k][axis], q);
      a.o[k] = ring.evaluate(rel[op].p[k], q);
    }
    out.push_back(a);
  }
  return out;
}

std::string names(const Ring& ring, const std::vector<int>& js) {
  std::string s;
  for (size_t i = 0; i < js.size(); ++i)
    s += (i == 0 ? "" : (i + 1 == js.size() ? " and " : ", ")) + ring.joints()[js[i]].name;
  return s;
}

// Joint axes at three random configurations: what holds at all three holds structurally.
struct AxisSamples {
  std::vector<std::vector<Axis>> samples;

  AxisSamples(const Ring& ring, const Chain& chain) {
    auto rel = poses_relative_to(ring, chain, 0);
    std::mt19937_64 rng(7);
    for (int k = 0; k < 3; ++k)
      samples.push_back(axes_at(ring, chain, rel, random_configuration(ring, rng)));
  }
  bool parallel(int i, int j) const {
    for (auto& s : samples)
      if (s[i].z.cross(s[j].z).norm() > 1e-9) return false;
    return true;
  }
  bool coincident(int i, int j) const {
    if (!parallel(i, j)) return false;
    for (auto& s : samples)
      if (s[i].z.cross(s[j].o - s[i].o).norm() > 1e-9) return false;
    return true;
  }
};

// Structural reasons for a rank-deficient J.
std::vector<std::string> explain_structure(const Ring& ring, const Chain& chain,
                                           const AxisSamples& axes, int rank) {
  const int n = static_cast<int>(chain.joint_op.size());
  auto revolute = [&](int j) { return ring.joints()[j].type == JointType::Revolute; };
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (revolute(i) && revolute(j) && axes.coincident(i, j))
        out.push_back("the axes of joints " + names(ring, {i, j}) + " coincide: columns " +
                      std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                      " of J are identical, so " + names(ring, {i, j}) +
                      " move the arm the same way");
      if (!revolute(i) && !revolute(j) && axes.parallel(i, j))
        out.push_back("prismatic joints " + names(ring, {i, j}) +
                      " slide along parallel axes: their columns of J are equal");
    }
  std::vector<bool> grouped(n, false);
  for (int i = 0; i < n; ++i) {
    if (!revolute(i) || grouped[i]) continue;
    std::vector<int> g{i};
    for (int j = i + 1; j < n; ++j)
      if (revolute(j) && axes.parallel(i, j)) g.push_back(j);
    for (int j : g) grouped[j] = true;
    if (g.size() > 3)
      out.push_back(std::to_string(g.size()) + " revolute axes are parallel (joints " +
                    names(ring, g) +
                    "): parallel axes contribute at most 3 independent motions (one rotation, two "
                    "translations)");
  }
  if (out.empty())
    out.push_back("no coincident or over-large parallel axis groups were found; the rank is " +
                  std::to_string(rank) + " at every configuration sampled");
  return out;
}

int permutation_sign(const std::vector<int>& rows) {
  if (rows.size() != 6) return 1;  // fewer rows stay in the spec's order (select_rows)
  int inversions = 0;
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = i + 1; j < rows.size(); ++j) inversions += rows[i] > rows[j];
  return inversions % 2 ? -1 : 1;
}

}  // namespace

std::string Analysis::pose_name(int pose) const {
  if (pose == 0) return "the base frame";
  for (size_t i = 0; i < chain.link_end.size(); ++i)
    if (chain.link_end[i] == pose) return "frame " + std::to_string(i + 1);
  for (size_t j = 0; j < chain.joint_op.size(); ++j)
    if (chain.joint_op[j] == pose) return "the axis frame of joint " + std::to_string(j + 1);
  return "pose " + std::to_string(pose);
}

Analysis analyze(const ArmModel& spec, const AnalysisOptions& opt) {
  // Checked in the long loops and between phases; its messages advise on this spec.
  const Budget budget(opt.max_seconds, opt.max_terms, budget_advice(spec));
  const Budget::Scope budget_scope(budget);
  Progress progress(opt.quiet);
  Analysis a;
  a.model = spec;
  a.ring = std::make_unique<Ring>(spec);
  Ring& ring = *a.ring;

  progress.phase("forward kinematics");
  a.chain = lower_to_chain(spec, ring);
  a.frames = link_frames(ring, a.chain);

  budget_check("forward kinematics");
  progress.phase("Jacobian");
  a.jacobian = base_jacobian(ring, a.chain);
  const SymMatrix task = select_rows(a.jacobian, spec.task_rows);
  a.square = task.size() == static_cast<size_t>(spec.dof());
  a.numeric_task = std::make_shared<const NumericJacobian>(ring, task);

  budget_check("Jacobian");
  progress.phase("generic rank");
  std::mt19937_64 rng(12345);
  for (int k = 0; k < 3; ++k)
    a.generic_rank =
        std::max(a.generic_rank, exact_rank(ring, task, random_rational_point(ring, rng)).rank);

  const AxisSamples axes(ring, a.chain);
  const JointBox box = joint_box(spec);  // where samples of singular sets are drawn
  a.roles = joint_roles(ring, [&](int i, int j) { return axes.parallel(i, j); });
  if (a.square) {
    budget_check("generic rank");
    progress.phase("determinant");
    a.det_frame = choose_determinant_frame(ring, a.chain, spec.task_rows);
    // The frame and point change keeps the six rows in the order vx..wz; det J of the task rows
    // in the spec's order differs from it by the sign of that permutation.
    a.det = permutation_sign(spec.task_rows) * determinant(ring, a.det_frame.J);
    a.identically_singular = a.det.is_zero();
    if (!a.identically_singular) {
      progress.phase("factoring");
      a.factorization = factor_in_ring(ring, a.det);
      budget_check("factoring");
      progress.phase("conditions");
      uint64_t seed = 1;
      for (const auto& f : a.factorization.factors)
        a.conditions.push_back(describe_factor(ring, f, a.roles, seed++, box));
    }
  }
  if (a.square && spec.dof() == 6) {
    progress.phase("block determinants");
    a.blocks = analyze_blocks(ring, a.chain, a.det, a.det_frame, a.roles, box);
  }
  if (a.generic_rank < static_cast<int>(std::min(task.size(), static_cast<size_t>(spec.dof()))) ||
      a.identically_singular) {
    progress.phase("structure");
    a.structure = explain_structure(ring, a.chain, axes, a.generic_rank);
  }
  if (opt.rank_drop && (!a.square || a.identically_singular)) {
    progress.phase("rank drop");
    const SymMatrix& J =
        a.square
            ? a.det_frame.J
            : (task.size() == 6 ? choose_determinant_frame(ring, a.chain, spec.task_rows).J : task);
    a.rank_drop = analyze_rank_drop(ring, J, a.generic_rank, a.roles, box);
  }
  progress.finish();
  a.timings = progress.timings();
  if (opt.print_timings)
    for (const auto& [phase, seconds] : a.timings)
      std::fprintf(stderr, "kinegen: phase %-20s %9.3f ms\n", phase.c_str(), seconds * 1e3);
  return a;
}

}  // namespace kinegen
