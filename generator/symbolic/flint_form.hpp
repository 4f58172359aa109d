// The ring's normal form over FLINT, and the chain algorithm's algebra on it. The values are
// those of Ring::reduce (s^k -> s^(k mod 2) (1 - c^2)^(k div 2), sqrt(n)^k -> n^(k div 2)
// sqrt(n)^(k mod 2)) at a fraction of GiNaC's cost: the Jacobians, the frame search (169
// Jacobians of a 6R arm) and the determinants and minors are computed here, and only their
// results become GiNaC expressions.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "symbolic/chain.hpp"
#include "symbolic/flint_poly.hpp"
#include "symbolic/ring.hpp"

namespace kinegen {

class FlintNormalForm {
 public:
  // Every symbol of the ring is a variable, squared ones (s of every pair, the algebraic
  // constants) first, as FLINT's lex order wants nothing of them.
  explicit FlintNormalForm(const Ring& ring);
  const FlintRing& ring() const { return fr_; }
  // Throws std::invalid_argument when e is not a polynomial in the ring's symbols.
  FlintQPoly from_ex(const GiNaC::ex& e) const { return to_flint_q(fr_, e); }
  FlintQPoly reduce(const FlintQPoly& a) const;

 private:
  struct Square {
    int var;
    int other;    // the pair's c, or -1 for an algebraic constant
    long square;  // the algebraic constant's square
  };
  FlintRing fr_;
  std::vector<Square> squares_;
};

struct FlintAlgebra {
  // optional: the chain algorithm default-constructs values before it assigns them.
  using Value = std::optional<FlintQPoly>;
  using V = Value;
  // Throws std::invalid_argument when a constant of the chain is outside the ring's symbols.
  FlintAlgebra(const FlintNormalForm& nf, const Chain& chain);

  V zero() const { return V(FlintQPoly(nf.ring())); }
  V one() const;
  V add(const V& a, const V& b) const;
  V sub(const V& a, const V& b) const;
  V mul(const V& a, const V& b) const;
  V neg(const V& a) const;
  V finish(const V& a) const { return V(nf.reduce(*a)); }
  V cos_of(const ElementaryTransform& e) const { return op_values[index(e)].first; }
  V sin_of(const ElementaryTransform& e) const { return op_values[index(e)].second; }
  V length_of(const ElementaryTransform& e) const { return op_values[index(e)].first; }
  V scale_of(const ElementaryTransform& e) const { return op_scale[index(e)]; }

  const FlintNormalForm& nf;

 private:
  size_t index(const ElementaryTransform& e) const { return static_cast<size_t>(&e - first_op); }
  const ElementaryTransform* first_op;
  std::vector<std::pair<FlintQPoly, FlintQPoly>> op_values;  // per op: (cos or length, sin)
  std::vector<FlintQPoly> op_scale;
};

using FlintColumns = std::vector<std::array<std::optional<FlintQPoly>, 6>>;
size_t term_count(const FlintColumns& cols);

}  // namespace kinegen
