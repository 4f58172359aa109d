#include "symbolic/kinematics.hpp"

#include <optional>
#include <set>

#include "symbolic/budget.hpp"
#include "symbolic/flint_poly.hpp"

namespace kinegen {

namespace {

// The ring as an algebra over FLINT's polynomials: the same normal form as Ring::reduce (s^k ->
// s^(k mod 2) (1 - c^2)^(k div 2), sqrt(n)^k -> n^(k div 2) sqrt(n)^(k mod 2)), so term counts
// equal those of the GiNaC values, at a fraction of the cost (the frame search builds 169
// Jacobians of a 6R arm).
struct FlintAlgebra {
  // optional: the chain algorithm default-constructs values before it assigns them.
  using Value = std::optional<FlintQPoly>;
  using V = Value;
  const FlintRing& fr;
  struct Square {
    int var;
    int other;    // the pair's c, or -1 for an algebraic constant
    long square;  // the algebraic constant's square
  };
  std::vector<Square> squares;
  std::vector<std::pair<FlintQPoly, FlintQPoly>> op_values;  // per op: (cos or length, sin)
  std::vector<FlintQPoly> op_scale;

  V zero() const { return V(FlintQPoly(fr)); }
  V one() const {
    FlintQPoly r(fr);
    fmpq_mpoly_one(r.get(), fr.qctx());
    return V(std::move(r));
  }
  V add(const V& a, const V& b) const {
    FlintQPoly r(fr);
    fmpq_mpoly_add(r.get(), a->get(), b->get(), fr.qctx());
    return V(std::move(r));
  }
  V sub(const V& a, const V& b) const {
    FlintQPoly r(fr);
    fmpq_mpoly_sub(r.get(), a->get(), b->get(), fr.qctx());
    return V(std::move(r));
  }
  V mul(const V& a, const V& b) const {
    FlintQPoly r(fr);
    fmpq_mpoly_mul(r.get(), a->get(), b->get(), fr.qctx());
    return V(std::move(r));
  }
  V neg(const V& a) const {
    FlintQPoly r(fr);
    fmpq_mpoly_neg(r.get(), a->get(), fr.qctx());
    return V(std::move(r));
  }
  V finish(const V& a) const {
    FlintQPoly r = *a, coeff(fr), part(fr), reduced(fr);
    const auto* ctx = fr.qctx();
    for (const auto& sq : squares) {
      const slong deg = fmpq_mpoly_degree_si(r.get(), sq.var, ctx);
      if (deg < 2) continue;
      // x^2 -> 1 - c^2 (a pair) or the square (an algebraic constant).
      FlintQPoly x2(fr), xv(fr), power(fr);
      fmpq_mpoly_gen(xv.get(), sq.var, ctx);
      if (sq.other >= 0) {
        fmpq_mpoly_gen(x2.get(), sq.other, ctx);
        fmpq_mpoly_mul(x2.get(), x2.get(), x2.get(), ctx);
        fmpq_mpoly_neg(x2.get(), x2.get(), ctx);
        fmpq_mpoly_add_si(x2.get(), x2.get(), 1, ctx);
      } else {
        fmpq_mpoly_set_si(x2.get(), sq.square, ctx);
      }
      fmpq_mpoly_zero(reduced.get(), ctx);
      const slong var = sq.var;
      for (slong k = 0; k <= deg; ++k) {
        const ulong kk = static_cast<ulong>(k);
        fmpq_mpoly_get_coeff_vars_ui(coeff.get(), r.get(), &var, &kk, 1, ctx);
        if (fmpq_mpoly_is_zero(coeff.get(), ctx)) continue;
        if (k % 2) fmpq_mpoly_mul(coeff.get(), coeff.get(), xv.get(), ctx);
        fmpq_mpoly_pow_ui(power.get(), x2.get(), static_cast<ulong>(k / 2), ctx);
        fmpq_mpoly_mul(part.get(), coeff.get(), power.get(), ctx);
        fmpq_mpoly_add(reduced.get(), reduced.get(), part.get(), ctx);
      }
      r = reduced;
    }
    return V(std::move(r));
  }
  size_t index(const ElementaryTransform& e) const { return static_cast<size_t>(&e - first_op); }
  const ElementaryTransform* first_op = nullptr;
  V cos_of(const ElementaryTransform& e) const { return op_values[index(e)].first; }
  V sin_of(const ElementaryTransform& e) const { return op_values[index(e)].second; }
  V length_of(const ElementaryTransform& e) const { return op_values[index(e)].first; }
  V scale_of(const ElementaryTransform& e) const { return op_scale[index(e)]; }
};

std::vector<GiNaC::symbol> ring_symbols(const Ring& ring) {
  std::set<ex, GiNaC::ex_is_less> seen;
  std::vector<GiNaC::symbol> out;
  auto add = [&](const GiNaC::symbol& s) {
    if (seen.insert(s).second) out.push_back(s);
  };
  // Squared symbols first (s of every pair, the algebraic constants), as FLINT's lex order wants
  // nothing of them; then the rest.
  for (const auto& t : ring.trig_pairs()) add(t.s);
  for (const auto& a : ring.algebraic_constants()) add(a.sym);
  for (const auto& t : ring.trig_pairs()) add(t.c);
  for (const auto& j : ring.joints()) {
    add(j.c);
    add(j.s);
    add(j.q);
  }
  for (const auto& [s, v] : ring.parameters()) add(s);
  return out;
}

size_t flint_term_count(const std::vector<std::array<std::optional<FlintQPoly>, 6>>& cols) {
  size_t t = 0;
  for (const auto& col : cols)
    for (const auto& e : col) t += static_cast<size_t>(e->terms());
  return t;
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
  // Term counts in FLINT; the winner's Jacobian in GiNaC. A constant outside the ring's
  // symbols (none is expected) leaves the search to GiNaC.
  try {
    const FlintRing fr(ring_symbols(ring));
    FlintAlgebra alg{fr, {}, {}, {}, chain.ops.data()};
    for (const auto& t : ring.trig_pairs())
      alg.squares.push_back({fr.index_of(t.s), fr.index_of(t.c), 0});
    for (const auto& a : ring.algebraic_constants())
      alg.squares.push_back({fr.index_of(a.sym), -1, a.square});
    for (const auto& op : chain.ops) {
      alg.op_values.emplace_back(to_flint_q(fr, op.is_rotation() ? op.c : op.length),
                                 to_flint_q(fr, op.is_rotation() ? op.s : ex(0)));
      alg.op_scale.push_back(to_flint_q(fr, op.scale));
    }
    bool first = true;
    int best_f = 0, best_p = 0;
    for (int f : candidates) {
      const auto rel = chain_poses(alg, chain, f);
      for (int p : candidates) {
        budget_check("determinant");  // --max-seconds: 169 candidates on a 6R arm
        const size_t t = flint_term_count(jacobian_columns(alg, chain, rel, p));
        if (first || t < best.terms) {
          best.terms = t;
          best_f = f, best_p = p;
          first = false;
        }
      }
    }
    best.frame = best_f;
    best.point = best_p;
    best.J = jacobian_about(ring, chain, poses_relative_to(ring, chain, best_f), best_p);
    if (term_count(best.J) == best.terms) return best;
    // Not the count GiNaC gets: a normal form that differs is a defect; the GiNaC search decides.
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
