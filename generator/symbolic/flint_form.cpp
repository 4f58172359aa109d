#include "symbolic/flint_form.hpp"

#include <set>

namespace kinegen {

namespace {

std::vector<GiNaC::symbol> ring_symbols(const Ring& ring) {
  std::set<ex, GiNaC::ex_is_less> seen;
  std::vector<GiNaC::symbol> out;
  auto add = [&](const GiNaC::symbol& s) {
    if (seen.insert(s).second) out.push_back(s);
  };
  for (const auto& t : ring.trig_pairs()) add(t.s);
  for (const auto& a : ring.algebraic_constants()) add(a.sym);
  for (const auto& t : ring.trig_pairs()) add(t.c);
  for (const auto& j : ring.joints()) {
    add(j.c);
    add(j.s);
    add(j.q);
    add(j.qd);  // velocity propagation and J-dot are printed through the normal form too
  }
  for (const auto& [s, v] : ring.parameters()) add(s);
  return out;
}

}  // namespace

FlintNormalForm::FlintNormalForm(const Ring& ring) : fr_(ring_symbols(ring)) {
  for (const auto& t : ring.trig_pairs())
    squares_.push_back({fr_.index_of(t.s), fr_.index_of(t.c), 0});
  for (const auto& a : ring.algebraic_constants())
    squares_.push_back({fr_.index_of(a.sym), -1, a.square});
}

FlintQPoly FlintNormalForm::reduce(const FlintQPoly& a) const {
  FlintQPoly r = a, coeff(fr_), part(fr_), reduced(fr_);
  const auto* ctx = fr_.qctx();
  for (const auto& sq : squares_) {
    const slong deg = fmpq_mpoly_degree_si(r.get(), sq.var, ctx);
    if (deg < 2) continue;
    // x^2 -> 1 - c^2 (a pair) or the square (an algebraic constant).
    FlintQPoly x2(fr_), xv(fr_), power(fr_);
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
  return r;
}

FlintAlgebra::FlintAlgebra(const FlintNormalForm& form, const Chain& chain)
    : nf(form), first_op(chain.ops.data()) {
  for (const auto& op : chain.ops) {
    op_values.emplace_back(nf.from_ex(op.is_rotation() ? op.c : op.length),
                           nf.from_ex(op.is_rotation() ? op.s : ex(0)));
    op_scale.push_back(nf.from_ex(op.scale));
  }
}

FlintAlgebra::V FlintAlgebra::one() const {
  FlintQPoly r(nf.ring());
  fmpq_mpoly_one(r.get(), nf.ring().qctx());
  return V(std::move(r));
}

FlintAlgebra::V FlintAlgebra::add(const V& a, const V& b) const {
  FlintQPoly r(nf.ring());
  fmpq_mpoly_add(r.get(), a->get(), b->get(), nf.ring().qctx());
  return V(std::move(r));
}

FlintAlgebra::V FlintAlgebra::sub(const V& a, const V& b) const {
  FlintQPoly r(nf.ring());
  fmpq_mpoly_sub(r.get(), a->get(), b->get(), nf.ring().qctx());
  return V(std::move(r));
}

FlintAlgebra::V FlintAlgebra::mul(const V& a, const V& b) const {
  FlintQPoly r(nf.ring());
  fmpq_mpoly_mul(r.get(), a->get(), b->get(), nf.ring().qctx());
  return V(std::move(r));
}

FlintAlgebra::V FlintAlgebra::neg(const V& a) const {
  FlintQPoly r(nf.ring());
  fmpq_mpoly_neg(r.get(), a->get(), nf.ring().qctx());
  return V(std::move(r));
}

size_t term_count(const FlintColumns& cols) {
  size_t t = 0;
  for (const auto& col : cols)
    for (const auto& e : col) t += static_cast<size_t>(e->terms());
  return t;
}

}  // namespace kinegen
