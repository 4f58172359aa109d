#include "symbolic/kinematics.hpp"

#include <algorithm>
#include <optional>
#include <set>

#include "symbolic/budget.hpp"
#include "symbolic/flint_form.hpp"

namespace kinegen {

namespace {

SymMatrix to_matrix(const FlintColumns& cols) {
  SymMatrix J(6, std::vector<ex>(cols.size(), 0));
  for (size_t j = 0; j < cols.size(); ++j)
    for (int r = 0; r < 6; ++r) J[r][j] = from_flint(*cols[j][r]);
  return J;
}

}  // namespace

std::vector<Transform> poses_relative_to(const Ring& ring, const Chain& chain, int frame) {
  RingAlgebra alg{ring};
  return chain_poses(alg, chain, frame);
}

SymMatrix jacobian_about(const Ring& ring, const Chain& chain, const std::vector<Transform>& rel,
                         int point) {
  RingAlgebra alg{ring};
  const auto cols = jacobian_columns(alg, chain, rel, point);
  SymMatrix J(6, std::vector<ex>(cols.size(), 0));
  for (size_t j = 0; j < cols.size(); ++j)
    for (int r = 0; r < 6; ++r) J[r][j] = cols[j][r];
  return J;
}

std::vector<Transform> link_frames(const Ring& ring, const Chain& chain) {
  auto rel = poses_relative_to(ring, chain, 0);
  std::vector<Transform> out;
  for (int e : chain.link_end) out.push_back(rel[e]);
  return out;
}

SymMatrix base_jacobian(const Ring& ring, const Chain& chain) {
  try {
    const FlintNormalForm nf(ring);
    FlintAlgebra alg(nf, chain);
    return to_matrix(jacobian_columns(alg, chain, chain_poses(alg, chain, 0), chain.tool_pose()));
  } catch (const std::invalid_argument&) {  // a constant outside the ring's symbols: GiNaC
  }
  auto rel = poses_relative_to(ring, chain, 0);
  return jacobian_about(ring, chain, rel, chain.tool_pose());
}

SymMatrix select_rows(const SymMatrix& m, const std::vector<int>& rows) {
  SymMatrix out;
  for (int r : rows) out.push_back(m[r]);
  return out;
}

size_t term_count(const ex& e) {
  if (e.is_zero()) return 0;
  return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1;
}

size_t term_count(const SymMatrix& m) {
  size_t t = 0;
  for (const auto& row : m)
    for (const auto& e : row) t += term_count(e);
  return t;
}

DeterminantFrame choose_determinant_frame(const Ring& ring, const Chain& chain,
                                          const std::vector<int>& task_rows) {
  DeterminantFrame best;
  if (task_rows.size() != 6) {
    // A change of frame or point mixes in rows outside the task space: stay in the base frame.
    best.frame = 0;
    best.point = chain.tool_pose();
    best.J = select_rows(base_jacobian(ring, chain), task_rows);
    best.terms = term_count(best.J);
    return best;
  }
  std::set<int> candidates{0, chain.tool_pose()};
  for (int p : chain.joint_op) candidates.insert(p);
  for (int p : chain.link_end) candidates.insert(p);
  // In FLINT; a constant outside the ring's symbols (none is expected) leaves it to GiNaC.
  try {
    const FlintNormalForm nf(ring);
    FlintAlgebra alg(nf, chain);
    bool first = true;
    FlintColumns best_cols;
    // With one op per joint a column is final when written, so the terms counted so far bound
    // the total from below: a candidate stops once it cannot beat the best (ties keep the first).
    std::vector<int> ops_of(chain.joint_op.size(), 0);
    for (const auto& op : chain.ops)
      if (op.joint >= 0) ++ops_of[op.joint];
    const bool columns_final =
        std::all_of(ops_of.begin(), ops_of.end(), [](int k) { return k == 1; });
    for (int f : candidates) {
      const auto rel = chain_poses(alg, chain, f);
      for (int p : candidates) {
        budget_check("determinant");  // --max-seconds: 169 candidates on a 6R arm
        size_t counted = 0;
        bool stopped = false;
        auto hopeless = [&](const std::array<std::optional<FlintQPoly>, 6>& col) {
          if (!columns_final || first) return false;
          for (const auto& e : col) counted += static_cast<size_t>(e->terms());
          return stopped = counted >= best.terms;
        };
        auto cols = jacobian_columns(alg, chain, rel, p, hopeless);
        if (stopped) continue;
        const size_t t = term_count(cols);
        if (first || t < best.terms) {
          best.terms = t;
          best.frame = f, best.point = p;
          best_cols = std::move(cols);
          first = false;
        }
      }
    }
    // Six task rows: J keeps the order vx..wz (the caller accounts for the permutation's sign).
    best.J = to_matrix(best_cols);
    return best;
  } catch (const std::invalid_argument&) {
  }
  best = {};
  bool first = true;
  for (int f : candidates) {
    auto rel = poses_relative_to(ring, chain, f);
    for (int p : candidates) {
      budget_check("determinant");  // --max-seconds: 169 candidates on a 6R arm
      SymMatrix J = jacobian_about(ring, chain, rel, p);
      size_t t = term_count(J);
      if (first || t < best.terms) {
        best = {f, p, t, std::move(J)};
        first = false;
      }
    }
  }
  return best;
}

}  // namespace kinegen
