#include "symbolic/ring_divisor.hpp"

#include <flint/fmpz_vec.h>

#include <stdexcept>

#include "symbolic/half_angle.hpp"

namespace kinegen {

namespace {

std::vector<GiNaC::symbol> with_half_angles(const Ring& ring, const FlintRing& r) {
  std::vector<GiNaC::symbol> vars = r.vars();
  for (const auto& tp : ring.trig_pairs()) vars.push_back(GiNaC::symbol("t_" + tp.c.get_name()));
  return vars;
}

}  // namespace

RingDivisor::RingDivisor(const Ring& ring, const FlintNormalForm& nf, const FlintQPoly& factor)
    : hr_(std::make_unique<FlintRing>(with_half_angles(ring, nf.ring()))), f_(*hr_) {
  const size_t first_t = nf.ring().vars().size();
  for (size_t i = 0; i < ring.trig_pairs().size(); ++i) {
    const auto& tp = ring.trig_pairs()[i];
    pairs_.push_back({hr_->index_of(tp.c), hr_->index_of(tp.s), static_cast<int>(first_t + i)});
  }
  f_ = half_angle(factor, f_degrees_);
  // 1 + c has the constant image 2: only the degree condition tells whether it divides.
  if (f_.is_zero()) throw std::invalid_argument("RingDivisor: the factor 0");
  // Primitive: then f divides over Q exactly when it does over Z (Gauss's lemma).
  fmpz_t content;
  fmpz_init(content);
  _fmpz_vec_content(content, f_.get()->coeffs, f_.terms());
  fmpz_mpoly_scalar_divexact_fmpz(f_.get(), f_.get(), content, hr_->ctx());
  fmpz_clear(content);
}

FlintPoly RingDivisor::half_angle(const FlintQPoly& p, std::vector<int>& degrees) const {
  // The integer polynomial of p (its rational content does not change divisibility).
  FlintPoly z(p.ring());
  fmpz_mpoly_set(z.get(), p.get()->zpoly, p.ring().ctx());
  FlintPoly out = in_ring(z, *hr_);
  degrees.assign(pairs_.size(), 0);
  for (size_t i = 0; i < pairs_.size(); ++i) {
    const Pair& pr = pairs_[i];
    if (out.degree(pr.c) <= 0 && out.degree(pr.s) <= 0) continue;
    out = to_half_angle(out, pr.c, pr.s, pr.t, degrees[i]);
  }
  return out;
}

int RingDivisor::multiplicity(const FlintQPoly& g, int max_power) const {
  std::vector<int> dg;
  FlintPoly G = half_angle(g, dg);
  if (G.is_zero()) return max_power;
  int k = 0;
  while (k < max_power) {
    auto q = divides(G, f_);
    if (!q) break;
    for (size_t i = 0; i < pairs_.size(); ++i) {
      dg[i] -= f_degrees_[i];
      if (dg[i] < 0 || q->degree(pairs_[i].t) > 2 * dg[i]) return k;
    }
    G = std::move(*q);
    ++k;
  }
  return k;
}

int multiplicity_in_ring(const Ring& ring, const ex& factor, const ex& polynomial, int max_power) {
  const FlintNormalForm nf(ring);
  const RingDivisor d(ring, nf, nf.reduce(nf.from_ex(factor)));
  return d.multiplicity(nf.reduce(nf.from_ex(polynomial)), max_power);
}

}  // namespace kinegen
