// Any chain algebra with a first derivative carried along (forward-mode differentiation): each
// value is (v, d), d = dv/dt along joint rates qd (or d/dq_k with qd = e_k). Run over it, the one
// chain algorithm gives the poses and J together with their derivatives, so J-dot and dJ/dq need
// no second kinematics: the derivative of a joint op's cos and sin is -sin and cos times its
// angle's rate, that of a prismatic joint's length its rate, and products follow the product
// rule. Constant ops have derivative zero, which the emitter's algebra folds away.
#pragma once

#include <vector>

#include "symbolic/chain_algorithm.hpp"

namespace kinegen {

template <class Base>
struct DualAlgebra {
  using B = typename Base::Value;
  struct Value {
    B v, d;
  };
  Base& base;
  std::vector<B> qd;  // per joint: its rate

  Value zero() const { return {base.zero(), base.zero()}; }
  Value one() const { return {base.one(), base.zero()}; }
  Value add(const Value& x, const Value& y) const {
    const B d = base.add(x.d, y.d);  // right to left, as every pair (see add_products)
    const B v = base.add(x.v, y.v);
    return {v, d};
  }
  Value sub(const Value& x, const Value& y) const {
    const B d = base.sub(x.d, y.d);
    const B v = base.sub(x.v, y.v);
    return {v, d};
  }
  Value neg(const Value& x) const {
    const B d = base.neg(x.d);
    const B v = base.neg(x.v);
    return {v, d};
  }
  Value mul(const Value& x, const Value& y) const {
    const B d = add_products(base, x.d, y.v, x.v, y.d);
    const B v = base.mul(x.v, y.v);
    return {v, d};
  }
  Value finish(const Value& x) const {
    const B d = base.finish(x.d);
    const B v = base.finish(x.v);
    return {v, d};
  }
  template <class Op>
  Value cos_of(const Op& e) const {
    const B c = base.cos_of(e);
    if (e.joint < 0) return {c, base.zero()};
    const B s = base.sin_of(e);
    return {c, base.neg(base.mul(s, angle_rate(e)))};
  }
  template <class Op>
  Value sin_of(const Op& e) const {
    const B s = base.sin_of(e);
    if (e.joint < 0) return {s, base.zero()};
    const B c = base.cos_of(e);
    return {s, base.mul(c, angle_rate(e))};
  }
  template <class Op>
  Value length_of(const Op& e) const {
    const B l = base.length_of(e);
    return {l, e.joint < 0 ? base.zero() : angle_rate(e)};
  }
  template <class Op>
  Value scale_of(const Op& e) const {
    return {base.scale_of(e), base.zero()};
  }
  Value rate(int joint) const { return {qd[joint], base.zero()}; }

 private:
  // d(angle or length)/dt of a joint op: its scale times its joint's rate.
  template <class Op>
  B angle_rate(const Op& e) const {
    const B& r = qd[e.joint];
    return is_unit_scale(e) ? r : base.mul(base.scale_of(e), r);
  }
};

}  // namespace kinegen
