// FLINT's fmpz_mpoly under the GiNaC front end: GiNaC keeps the expressions, the ring of c_i/s_i
// and the printing; the heavy exact work (multivariate factoring, GCDs, divisibility) is FLINT's,
// which is orders of magnitude faster than GiNaC's factor() and independent of memory layout.
// Conversion at the boundary is exact: an expanded polynomial with rational coefficients becomes
// an integer polynomial and a common denominator, every symbol a variable in a fixed order.
#pragma once

#include <flint/fmpq_mpoly.h>
#include <flint/fmpz_mpoly.h>
#include <flint/fmpz_mpoly_factor.h>
#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <vector>

namespace kinegen {

// The polynomial ring Z[vars]; the order of `vars` is FLINT's variable order (deterministic
// results need a deterministic order: the callers give a canonical one).
class FlintRing {
 public:
  explicit FlintRing(std::vector<GiNaC::symbol> vars);
  ~FlintRing();
  FlintRing(const FlintRing&) = delete;
  FlintRing& operator=(const FlintRing&) = delete;

  const std::vector<GiNaC::symbol>& vars() const { return vars_; }
  // -1 if the symbol is not a variable of this ring.
  int index_of(const GiNaC::ex& sym) const;
  const fmpz_mpoly_ctx_struct* ctx() const { return ctx_; }
  const fmpq_mpoly_ctx_struct* qctx() const { return qctx_; }

 private:
  std::vector<GiNaC::symbol> vars_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> index_;
  fmpz_mpoly_ctx_t ctx_;
  fmpq_mpoly_ctx_t qctx_;
};

class FlintPoly {
 public:
  explicit FlintPoly(const FlintRing& ring);
  ~FlintPoly();
  FlintPoly(const FlintPoly& other);
  FlintPoly(FlintPoly&& other) noexcept;
  FlintPoly& operator=(FlintPoly other) noexcept;

  const FlintRing& ring() const { return *ring_; }
  fmpz_mpoly_struct* get() { return p_; }
  const fmpz_mpoly_struct* get() const { return p_; }
  long terms() const;
  bool is_zero() const;
  bool is_constant() const;  // zero included
  long degree(int var) const;

 private:
  const FlintRing* ring_;
  fmpz_mpoly_t p_;
};

// A polynomial over Q in the same ring (its own coefficients, no common denominator to track).
class FlintQPoly {
 public:
  explicit FlintQPoly(const FlintRing& ring);
  ~FlintQPoly();
  FlintQPoly(const FlintQPoly& other);
  FlintQPoly(FlintQPoly&& other) noexcept;
  FlintQPoly& operator=(FlintQPoly other) noexcept;

  const FlintRing& ring() const { return *ring_; }
  fmpq_mpoly_struct* get() { return p_; }
  const fmpq_mpoly_struct* get() const { return p_; }
  long terms() const { return fmpq_mpoly_length(p_, ring_->qctx()); }
  long degree(int var) const { return fmpq_mpoly_degree_si(p_, var, ring_->qctx()); }

 private:
  const FlintRing* ring_;
  fmpq_mpoly_t p_;
};

FlintQPoly to_flint_q(const FlintRing& ring, const GiNaC::ex& e);
GiNaC::ex from_flint(const FlintQPoly& p);

// The symbols of a polynomial, sorted by name (ties in the order GiNaC's ex_is_less gives).
std::vector<GiNaC::symbol> symbols_of(const GiNaC::ex& e);
// The variables p depends on, in the same order.
std::vector<GiNaC::symbol> symbols_of(const FlintPoly& p);

// e (expanded or not; expanded here) = result / denominator, denominator > 0 the least common
// denominator of e's coefficients; the integer content is kept. Throws std::invalid_argument if e
// is not a polynomial with rational coefficients in the ring's variables.
FlintPoly to_flint(const FlintRing& ring, const GiNaC::ex& e, GiNaC::numeric& denominator);
GiNaC::ex from_flint(const FlintPoly& p);
// p in another ring holding p's variables (by symbol); throws std::invalid_argument if one is
// missing.
FlintPoly in_ring(const FlintPoly& p, const FlintRing& target);
FlintQPoly in_ring(const FlintQPoly& p, const FlintRing& target);
GiNaC::numeric to_numeric(const fmpz_t z);

struct FlintFactor {
  FlintPoly poly;  // irreducible over Z, primitive, FLINT's sign (positive leading term)
  int power = 1;
};

struct FlintFactorization {
  GiNaC::numeric constant = 1;  // input = constant * product of poly^power
  std::vector<FlintFactor> factors;
};

// Complete factorisation over Z (FLINT's order of factors: sort them if the order matters).
FlintFactorization factor(const FlintPoly& p);
FlintPoly gcd(const FlintPoly& a, const FlintPoly& b);
// a / b if b divides a exactly, else nothing.
std::optional<FlintPoly> divides(const FlintPoly& a, const FlintPoly& b);

}  // namespace kinegen
