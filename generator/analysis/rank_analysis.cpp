#include "analysis/rank_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "analysis/rank_branches.hpp"
#include "analysis/shared_minor_factors.hpp"
#include "symbolic/canonical.hpp"
#include "symbolic/factorization.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/numeric_jacobian.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

using Kind = JointValue::Kind;

Statement value_statement(const Ring& ring, int joint, const std::vector<Kind>& kinds) {
  const std::string& q = ring.joints()[joint].name;
  auto has = [&](Kind k) { return std::find(kinds.begin(), kinds.end(), k) != kinds.end(); };
  if (has(Kind::ZeroExtension)) return {q + " = 0 (zero extension)", q, q + " = 0"};
  if (kinds.size() == 2 && has(Kind::Zero) && has(Kind::Pi))
    return {q + " in {0, pi}", "sin(" + q + ")", q + " \\in \\{0, \\pi\\}"};
  if (kinds.size() == 2 && has(Kind::HalfPi) && has(Kind::MinusHalfPi))
    return {q + " = +-pi/2", "cos(" + q + ")", q + " = \\pm\\pi/2"};
  switch (kinds.front()) {
    case Kind::Zero:
      return {q + " = 0", "1 - cos(" + q + ")", q + " = 0"};
    case Kind::Pi:
      return {q + " = pi", "1 + cos(" + q + ")", q + " = \\pi"};
    case Kind::HalfPi:
      return {q + " = pi/2", "1 - sin(" + q + ")", q + " = \\pi/2"};
    default:
      return {q + " = -pi/2", "1 + sin(" + q + ")", q + " = -\\pi/2"};
  }
}

// Exact rank on the set where `values` hold, at two random rational points of the rest.
int rank_on(const Ring& ring, const SymMatrix& J, const std::vector<JointValue>& values,
            std::mt19937_64& rng) {
  exmap fixed = substitution(ring, values);
  int r = 0;
  for (int k = 0; k < 2; ++k)
    r = std::max(r, exact_rank(ring, J, random_rational_point(ring, rng, fixed)).rank);
  return r;
}

std::vector<std::string> explain_null_space(const Ring& ring, const NumericJacobian& J, int rank) {
  const int n = static_cast<int>(ring.joints().size());
  if (rank >= n) return {};
  std::mt19937_64 rng(3);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(J.at(random_configuration(ring, rng)));
  lu.setThreshold(1e-9);
  Eigen::MatrixXd N = lu.kernel();  // n x k
  // Reduced row echelon form of N^T gives a sparse basis of the null space.
  Eigen::MatrixXd B = N.transpose();
  int lead = 0;
  for (int r = 0; r < B.rows() && lead < n; ++r, ++lead) {
    int p = r;
    while (lead < n) {
      B.col(lead).tail(B.rows() - r).cwiseAbs().maxCoeff(&p);
      p += r;
      if (std::fabs(B(p, lead)) > 1e-9) break;
      ++lead;
    }
    if (lead >= n) break;
    B.row(p).swap(B.row(r));
    B.row(r) /= B(r, lead);
    for (int i = 0; i < B.rows(); ++i)
      if (i != r) B.row(i) -= B(i, lead) * B.row(r);
  }
  std::vector<std::string> out;
  for (int r = 0; r < B.rows(); ++r) {
    std::vector<int> nz;
    for (int c = 0; c < n; ++c)
      if (std::fabs(B(r, c)) > 1e-7) nz.push_back(c);
    if (nz.size() == 2 && std::fabs(std::fabs(B(r, nz[0])) - std::fabs(B(r, nz[1]))) < 1e-7) {
      const auto& a = ring.joints()[nz[0]].name;
      const auto& b = ring.joints()[nz[1]].name;
      // (1, -1) in the null space: the two columns are equal, so the joints do the same thing.
      const bool equal_columns = B(r, nz[0]) * B(r, nz[1]) < 0;
      out.push_back(equal_columns ? a + " and " + b +
                                        " move the arm the same way (equal columns of J): " + a +
                                        "' = -" + b + "' leaves the tool still"
                                  : a + " and " + b + " move the arm in opposite ways: " + a +
                                        "' = " + b + "' leaves the tool still");
    } else {
      std::string js, v;
      for (int c : nz) {
        js += (js.empty() ? "" : ", ") + ring.joints()[c].name;
        char buf[32];
        std::snprintf(buf, sizeof buf, "%s%.3g", v.empty() ? "" : ", ", B(r, c));
        v += buf;
      }
      out.push_back("a self-motion of joints " + js + " (velocities proportional to " + v +
                    " at a sample configuration) leaves the tool still");
    }
  }
  return out;
}

}  // namespace

RankAnalysis analyze_rank_drop(Ring& ring, const SymMatrix& J, int rank, const JointRoles& roles,
                               const JointBox& box) {
  RankAnalysis ra;
  ra.rank = rank;
  const int m = static_cast<int>(J.size()), n = J.empty() ? 0 : static_cast<int>(J[0].size());
  std::mt19937_64 rng(2718);
  for (int k = 0; k < 3 && ra.witness.rank < rank; ++k)
    ra.witness = exact_rank(ring, J, random_rational_point(ring, rng));
  const NumericJacobian numeric_J(ring, J);
  ra.null_motion = explain_null_space(ring, numeric_J, rank);
  if (rank == 0) return ra;

  // One locked joint (n = 7): each 6x6 minor is a sub-arm's det, listed with its factors. With
  // more joints each minor locks several and there are C(n, 6) of them (28 to 924): only what
  // they share is found, by exact division.
  const bool locked_joints = m == 6 && n == 7 && rank == 6;
  const SharedMinorFactors shared = shared_minor_factors(ring, J, rank, locked_joints);
  ra.minors = shared.minors;
  ra.nonzero_minors = shared.nonzero_minors;
  if (m == 6 && n > 7 && rank == 6)
    ra.locked_note = "each 6x6 sub-arm locks " + std::to_string(n - 6) + " of the " +
                     std::to_string(n) + " joints; its det is one of the " +
                     std::to_string(shared.minors) +
                     " minors, which are not factored one by one (their shared factors are "
                     "below, found by exact division)";
  for (const auto& [cols, f] : shared.each) {
    LockedJoint lj;
    for (int j = 0; j < n; ++j)
      if (std::find(cols.begin(), cols.end(), j) == cols.end()) lj.joint = j;
    lj.det = f;
    uint64_t seed = 100 + lj.joint;
    for (const auto& g : f.factors)
      lj.conditions.push_back(describe_factor(ring, g, roles, seed++, box));
    ra.locked.push_back(std::move(lj));
  }
  const std::vector<RingFactor>& common = shared.common;
  uint64_t seed = 500;
  std::mt19937_64 branch_rng(4242);
  for (const auto& c : common) {
    SingularCondition sc = describe_factor(ring, {c.expr, 1}, roles, seed++, box);
    ra.common_factors.push_back(sc);
    RankDrop d;
    d.source = "common factor of the minors";
    d.cls = to_string(sc.cls);
    d.limits = sc.limits;
    const SolutionSet& sol = sc.solution;
    if (sol.kind != SolutionSet::Kind::JointValues || sol.values.empty()) {
      d.solution = sol;
      d.plain.push_back(print_polynomial(ring, sc.display, Notation::Plain));
      d.sample = sc.sample;
      d.rank = d.sample.empty() ? rank - 1 : numeric_J.rank_at(d.sample);
      d.rank_exact = false;
      ra.drops.push_back(d);
      continue;
    }
    // A condition solved for one joint is a union of branches (q2 = pi/4 and q2 = -3pi/4 for
    // sin(q2 - pi/4) = 0): the rank on each is checked on its own, and branches of different
    // rank become rows of their own.
    std::vector<Branch> branches;
    for (double v : sol.values)
      branches.push_back(branch_rank(ring, J, numeric_J, sc.factor.expr, sol.joint, v, branch_rng));
    std::map<int, std::vector<Branch>> by_rank;
    for (const auto& b : branches) by_rank[b.rank].push_back(b);
    for (const auto& [r, group] : by_rank) {
      RankDrop row = d;
      row.rank = r;
      row.rank_exact = std::all_of(group.begin(), group.end(), [](auto& b) { return b.exact; });
      row.branch_joint = sol.joint;
      for (const auto& b : group) row.branch_values.push_back(b.value);
      if (by_rank.size() == 1) {
        row.solution = sol;
        row.plain.push_back(print_polynomial(ring, sc.display, Notation::Plain));
      } else {
        row.conditions.push_back(branch_statement(ring, sol.joint, row.branch_values));
        row.plain.push_back(row.conditions.back().plain);
      }
      // One row: the condition's own sample, as before the branch check (same bytes out).
      row.sample = by_rank.size() == 1 && !sc.sample.empty() ? sc.sample : group.front().sample;
      if (by_rank.size() > 1 && !box.empty()) {
        // A split row stands for its own branches: inside the limits where one of them is (the
        // sample moves there, the other joints into their limits), else outside them.
        const JointType type = ring.joints()[sol.joint].type;
        std::optional<double> inside;
        for (const auto& b : group)
          if (!inside) inside = value_within_limits(box, type, sol.joint, b.value);
        row.sample = random_configuration(ring, branch_rng, box);
        row.sample[sol.joint] = inside ? *inside : group.front().value;
        row.limits = !has_limits(box, sol.joint) ? sc.limits
                     : inside                    ? LimitsCheck::Inside
                                                 : LimitsCheck::Outside;
      }
      ra.drops.push_back(row);
    }
  }

  // Conjunctions of up to three simple joint values on distinct joints.
  std::vector<JointValue> atoms;
  for (int j = 0; j < n; ++j) {
    if (ring.joints()[j].type == JointType::Prismatic) {
      atoms.push_back({j, Kind::ZeroExtension});
    } else {
      for (Kind k : {Kind::Zero, Kind::Pi, Kind::HalfPi, Kind::MinusHalfPi})
        atoms.push_back({j, k});
    }
  }
  auto covered_by_common = [&](const JointValue& a) {
    for (const auto& c : ra.common_factors)
      if (c.solution.kind == SolutionSet::Kind::JointValues && c.solution.joint == a.joint)
        for (double v : c.solution.values)
          if (std::fabs(std::remainder(v - joint_value_of(a.kind), 2 * M_PI)) < 1e-12) return true;
    return false;
  };
  const int max_size = n <= 7 ? 3 : 2;
  std::vector<std::vector<JointValue>> found;
  std::vector<int> found_rank;
  auto contains_found = [&](const std::vector<JointValue>& cand) {
    for (const auto& f : found) {
      bool all = true;
      for (const auto& a : f)
        all &= std::any_of(cand.begin(), cand.end(), [&](const JointValue& b) {
          return b.joint == a.joint && b.kind == a.kind;
        });
      if (all) return true;
    }
    return false;
  };
  // A numeric filter before the exact test: where sigma_r of J, at a random point of the set, is
  // far above round-off, the rank there is r (Weyl: rounding moves singular values by ~1e-15), so
  // the set is no rank drop. Only the few candidates that pass go to the exact rank over Q, which
  // alone decides what is reported; on an identically singular 5-joint arm this takes the search
  // from seconds to milliseconds.
  std::mt19937_64 numeric_rng(1618);
  auto clearly_full_rank = [&](const std::vector<JointValue>& values) {
    std::vector<double> q = random_configuration(ring, numeric_rng);
    for (const auto& v : values) q[v.joint] = joint_value_of(v.kind);
    const Eigen::VectorXd sv = numeric_J.singular_values(q);
    return sv.size() >= rank && sv[rank - 1] > 1e-6 * std::max(1.0, sv[0]);
  };
  std::vector<JointValue> cur;
  std::function<void(size_t, int)> search = [&](size_t start, int size) {
    if (static_cast<int>(cur.size()) == size) {
      if (contains_found(cur)) return;
      if (clearly_full_rank(cur)) return;
      int r = rank_on(ring, J, cur, rng);
      if (r < rank) {
        found.push_back(cur);
        found_rank.push_back(r);
      }
      return;
    }
    for (size_t i = start; i < atoms.size(); ++i) {
      if (covered_by_common(atoms[i])) continue;
      if (std::any_of(cur.begin(), cur.end(),
                      [&](const JointValue& b) { return b.joint == atoms[i].joint; }))
        continue;
      cur.push_back(atoms[i]);
      search(i + 1, size);
      cur.pop_back();
    }
  };
  for (int size = 1; size <= max_size; ++size) search(0, size);

  // Merge conjunctions that differ only in q = 0 / q = pi (or +-pi/2) of one joint.
  struct Conj {
    std::map<int, std::vector<Kind>> per_joint;
    int rank;
  };
  std::vector<Conj> conjs;
  for (size_t i = 0; i < found.size(); ++i) {
    Conj c{{}, found_rank[i]};
    for (const auto& a : found[i]) c.per_joint[a.joint] = {a.kind};
    conjs.push_back(c);
  }
  auto pair_of = [](Kind a, Kind b) {
    return (a == Kind::Zero && b == Kind::Pi) || (a == Kind::Pi && b == Kind::Zero) ||
           (a == Kind::HalfPi && b == Kind::MinusHalfPi) ||
           (a == Kind::MinusHalfPi && b == Kind::HalfPi);
  };
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < conjs.size() && !merged; ++i)
      for (size_t k = i + 1; k < conjs.size() && !merged; ++k) {
        auto& A = conjs[i].per_joint;
        auto& B = conjs[k].per_joint;
        if (A.size() != B.size()) continue;
        int differ = -1, ndiff = 0;
        bool same_joints = true;
        for (auto& [j, ks] : A) {
          auto it = B.find(j);
          if (it == B.end()) {
            same_joints = false;
            break;
          }
          if (it->second != ks) differ = j, ++ndiff;
        }
        if (!same_joints || ndiff != 1) continue;
        if (A[differ].size() != 1 || B[differ].size() != 1 || !pair_of(A[differ][0], B[differ][0]))
          continue;
        A[differ].push_back(B[differ][0]);
        std::sort(A[differ].begin(), A[differ].end());
        conjs[i].rank = std::min(conjs[i].rank, conjs[k].rank);
        conjs.erase(conjs.begin() + k);
        merged = true;
      }
  }
  for (const auto& c : conjs) {
    RankDrop d;
    d.source = "joint-value search";
    d.rank = c.rank;
    std::vector<int> js;
    for (const auto& [j, ks] : c.per_joint) {
      Statement s = value_statement(ring, j, ks);
      d.conditions.push_back(s);
      d.plain.push_back(s.plain);
      d.value_sets.push_back(ks);
      d.values.push_back({j, ks.front()});
      js.push_back(j);
    }
    // Each joint's condition classed alone; a conjunction of different kinds (a shoulder and a
    // wrist singularity at once, say) is "other".
    d.cls.clear();
    for (int j : js) {
      const std::string cls = to_string(classify_joint_set(ring, {j}, roles).cls);
      d.cls = d.cls.empty() || d.cls == cls ? cls : "other";
    }
    // Each joint at one of its merged values inside its limits (any turn), where there is one.
    d.sample = random_configuration(ring, rng, box);
    bool limited = false, outside = false;
    for (size_t i = 0; i < d.values.size(); ++i) {
      const int j = d.values[i].joint;
      std::optional<double> v;
      for (Kind k : d.value_sets[i])
        if (!v) v = value_within_limits(box, ring.joints()[j].type, j, joint_value_of(k));
      limited |= has_limits(box, j);
      outside |= !v;
      d.sample[j] = v ? *v : joint_value_of(d.values[i].kind);
    }
    if (limited) d.limits = outside ? LimitsCheck::Outside : LimitsCheck::Inside;
    ra.drops.push_back(d);
  }
  ra.search_statement =
      "searched every conjunction of up to " + std::to_string(max_size) +
      " simple joint values on distinct joints (revolute q in {0, pi/2, pi, -pi/2}, "
      "prismatic q = 0), exactly (rank over Q at random rational points of the other joints); "
      "rank drops that need other special values, or more joints at special values at once, are "
      "not covered by this search";
  return ra;
}

}  // namespace kinegen
