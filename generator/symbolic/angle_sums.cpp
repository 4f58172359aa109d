#include "symbolic/angle_sums.hpp"

#include <memory>

#include "symbolic/flint_form.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

size_t size_of(const FlintQPoly& e) {
  // Fewer terms first; among equal term counts, fewer symbol occurrences.
  const auto* ctx = e.ring().qctx();
  const size_t n = e.ring().vars().size();
  std::vector<ulong> exp(std::max<size_t>(1, n));
  size_t atoms = 0;
  for (long i = 0; i < e.terms(); ++i) {
    fmpq_mpoly_get_term_exp_ui(exp.data(), e.get(), i, ctx);
    for (size_t v = 0; v < n; ++v) atoms += exp[v] != 0;
  }
  return static_cast<size_t>(e.terms()) * 1000 + atoms;
}

bool has(const FlintQPoly& e, const symbol& x) {
  const int v = e.ring().index_of(x);
  return v >= 0 && fmpq_mpoly_degree_si(e.get(), v, e.ring().qctx()) > 0;
}

FlintQPoly symbol_poly(const FlintRing& r, const ex& x) {
  FlintQPoly p(r);
  fmpq_mpoly_gen(p.get(), r.index_of(x), r.qctx());
  return p;
}

// p with c -> cv and s -> sv.
FlintQPoly substitute_pair(const FlintQPoly& p, const symbol& c, const symbol& s,
                           const FlintQPoly& cv, const FlintQPoly& sv) {
  const FlintRing& r = p.ring();
  const auto* ctx = r.qctx();
  const slong vars[2] = {r.index_of(s), r.index_of(c)};
  const slong ds = fmpq_mpoly_degree_si(p.get(), vars[0], ctx),
              dc = fmpq_mpoly_degree_si(p.get(), vars[1], ctx);
  FlintQPoly out(r), coeff(r), power(r);
  for (slong b = 0; b <= ds; ++b)
    for (slong a = 0; a <= dc; ++a) {
      const ulong exps[2] = {static_cast<ulong>(b), static_cast<ulong>(a)};
      fmpq_mpoly_get_coeff_vars_ui(coeff.get(), p.get(), vars, exps, 2, ctx);
      if (fmpq_mpoly_is_zero(coeff.get(), ctx)) continue;
      fmpq_mpoly_pow_ui(power.get(), cv.get(), exps[1], ctx);
      fmpq_mpoly_mul(coeff.get(), coeff.get(), power.get(), ctx);
      fmpq_mpoly_pow_ui(power.get(), sv.get(), exps[0], ctx);
      fmpq_mpoly_mul(coeff.get(), coeff.get(), power.get(), ctx);
      fmpq_mpoly_add(out.get(), out.get(), coeff.get(), ctx);
    }
  return out;
}

}  // namespace

// In FLINT's normal form (symbolic/flint_form): the substitutions and reductions in GiNaC were a
// third of a large arm's analysis. The normal form's ring is rebuilt when a new angle-sum pair
// joins the ring.
ex rewrite_angle_sums(Ring& ring, const ex& input) {
  auto nf = std::make_unique<FlintNormalForm>(ring);
  FlintQPoly e = nf->reduce(nf->from_ex(input));
  const auto& joints = ring.joints();
  const int n = static_cast<int>(joints.size());
  for (int i = 0; i < n; ++i) {
    if (joints[i].type != JointType::Revolute) continue;
    std::vector<int> run{i};
    symbol cA = joints[i].c, sA = joints[i].s;
    for (int j = i + 1; j < n && joints[j].type == JointType::Revolute; ++j) {
      if (!has(e, joints[j].c) && !has(e, joints[j].s)) break;
      if (!has(e, cA) && !has(e, sA)) break;
      std::vector<int> next = run;
      next.push_back(j);
      const TrigPair S = ring.angle_sum_pair(next);
      if (nf->ring().index_of(S.c) < 0) {
        auto wider = std::make_unique<FlintNormalForm>(ring);
        e = in_ring(e, wider->ring());
        nf = std::move(wider);
      }
      const FlintRing& r = nf->ring();
      const auto* ctx = r.qctx();
      // q_j = (q_A + q_j) - q_A
      FlintQPoly cv(r), sv(r), t(r);
      fmpq_mpoly_mul(cv.get(), symbol_poly(r, S.c).get(), symbol_poly(r, cA).get(), ctx);
      fmpq_mpoly_mul(t.get(), symbol_poly(r, S.s).get(), symbol_poly(r, sA).get(), ctx);
      fmpq_mpoly_add(cv.get(), cv.get(), t.get(), ctx);
      fmpq_mpoly_mul(sv.get(), symbol_poly(r, S.s).get(), symbol_poly(r, cA).get(), ctx);
      fmpq_mpoly_mul(t.get(), symbol_poly(r, S.c).get(), symbol_poly(r, sA).get(), ctx);
      fmpq_mpoly_sub(sv.get(), sv.get(), t.get(), ctx);
      FlintQPoly candidate = nf->reduce(substitute_pair(e, joints[j].c, joints[j].s, cv, sv));
      if (size_of(candidate) >= size_of(e)) break;
      e = std::move(candidate);
      run = next;
      cA = S.c;
      sA = S.s;
    }
  }
  return from_flint(e);
}

}  // namespace kinegen
