// Exact geometry of the arm at q = 0 for the IK family detection: parallel, meeting and
// coinciding axes decided in the ring's normal form (shared by every family's detection).
#pragma once

#include <array>
#include <vector>

#include "ik/ik_method.hpp"

namespace kinegen {

using Vec = std::array<GiNaC::ex, 3>;

class Geo {
 public:
  explicit Geo(const Ring& ring) : ring_(ring) {}
  ex r(const ex& e) const { return ring_.reduce(e); }
  Vec sub(const Vec& a, const Vec& b) const {
    return {r(a[0] - b[0]), r(a[1] - b[1]), r(a[2] - b[2])};
  }
  Vec scale(const Vec& a, const ex& k) const { return {r(a[0] * k), r(a[1] * k), r(a[2] * k)}; }
  ex dot(const Vec& a, const Vec& b) const { return r(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]); }
  Vec cross(const Vec& a, const Vec& b) const {
    return {r(a[1] * b[2] - a[2] * b[1]), r(a[2] * b[0] - a[0] * b[2]),
            r(a[0] * b[1] - a[1] * b[0])};
  }
  bool zero(const ex& e) const { return r(e).is_zero(); }
  bool zero(const Vec& a) const { return zero(a[0]) && zero(a[1]) && zero(a[2]); }
  bool parallel(const Vec& a, const Vec& b) const { return zero(cross(a, b)); }
  // Lines (o1, h1) and (o2, h2), not parallel, meet: their common normal has length zero.
  bool meet(const Vec& o1, const Vec& h1, const Vec& o2, const Vec& h2) const {
    return !parallel(h1, h2) && zero(dot(sub(o2, o1), cross(h1, h2)));
  }
  // Line (o3, h3) passes through the meeting point of the first two (which meet): with
  // n = h1 x h2, the point is o1 + t h1, t = ((o2 - o1) x h2) . n / |n|^2; scaled by |n|^2.
  bool through_meeting_point(const Vec& o1, const Vec& h1, const Vec& o2, const Vec& h2,
                             const Vec& o3, const Vec& h3) const {
    const Vec n = cross(h1, h2);
    const ex nn = dot(n, n), t = dot(cross(sub(o2, o1), h2), n);
    Vec x;
    for (int k = 0; k < 3; ++k) x[k] = r((o1[k] - o3[k]) * nn + t * h1[k]);
    return parallel(x, h3);
  }

 private:
  const Ring& ring_;
};

// The joints' axes and points and the tool pose at q = 0, exactly.
IkGeometry zero_configuration(const Ring& ring, const Chain& chain);

}  // namespace kinegen
