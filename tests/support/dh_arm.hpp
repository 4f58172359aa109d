// A standard-DH arm with numeric rows: forward(), the geometric jacobian() (base frame, tool
// origin, rows vx vy vz wx wy wz) and the zero-configuration screw geometry the IK solvers take,
// without the generator (the general 6R tests and benchmark draw random arms of it).
#pragma once

#include <cmath>

namespace kinegen::test {

struct DhArm {
  double a[6], alpha[6], d[6];
  // T_0^6 at q; frames[i] = T_0^i (i = 0..6), column-major 4x4 each.
  void frames(const double* q, double (*F)[16]) const {
    double ca[6], sa[6];
    twist_trig(ca, sa);
    frames(q, ca, sa, F);
  }
  void twist_trig(double* ca, double* sa) const {
    for (int i = 0; i < 6; ++i) ca[i] = std::cos(alpha[i]), sa[i] = std::sin(alpha[i]);
  }
  // The same with the twists' cosines ca and sines sa given.
  void frames(const double* q, const double* ca, const double* sa, double (*F)[16]) const {
    double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, p[3] = {0, 0, 0};
    auto store = [&](double* f) {
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) f[4 * c + r] = R[r][c];
      for (int r = 0; r < 3; ++r) f[12 + r] = p[r], f[4 * r + 3] = 0;
      f[15] = 1;
    };
    store(F[0]);
    for (int i = 0; i < 6; ++i) {
      const double ct = std::cos(q[i]), st = std::sin(q[i]);
      // A = Rz(t) Tz(d) Tx(a) Rx(alpha)
      const double A[3][3] = {
          {ct, -st * ca[i], st * sa[i]}, {st, ct * ca[i], -ct * sa[i]}, {0, sa[i], ca[i]}};
      const double t[3] = {a[i] * ct, a[i] * st, d[i]};
      double R2[3][3], p2[3];
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
          R2[r][c] = R[r][0] * A[0][c] + R[r][1] * A[1][c] + R[r][2] * A[2][c];
        p2[r] = p[r] + R[r][0] * t[0] + R[r][1] * t[1] + R[r][2] * t[2];
      }
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) R[r][c] = R2[r][c];
        p[r] = p2[r];
      }
      store(F[i + 1]);
    }
  }
  void forward(const double* q, double* T) const {
    double F[7][16];
    frames(q, F);
    for (int k = 0; k < 16; ++k) T[k] = F[6][k];
  }
  void jacobian(const double* q, double* J) const {
    double F[7][16];
    frames(q, F);
    jacobian_of(F, J);
  }
  // The geometric Jacobian from the frames at q.
  static void jacobian_of(const double (*F)[16], double* J) {
    for (int j = 0; j < 6; ++j) {
      const double* z = F[j] + 8;
      const double dp[3] = {F[6][12] - F[j][12], F[6][13] - F[j][13], F[6][14] - F[j][14]};
      J[6 * j + 0] = z[1] * dp[2] - z[2] * dp[1];
      J[6 * j + 1] = z[2] * dp[0] - z[0] * dp[2];
      J[6 * j + 2] = z[0] * dp[1] - z[1] * dp[0];
      for (int r = 0; r < 3; ++r) J[6 * j + 3 + r] = z[r];
    }
  }
  // Axes z_{j} through o_{j} of frames 0..5 at q = 0, and the tool pose at q = 0.
  void geometry(double (*h)[3], double (*o)[3], double* M) const {
    const double q0[6] = {0, 0, 0, 0, 0, 0};
    double F[7][16];
    frames(q0, F);
    for (int j = 0; j < 6; ++j)
      for (int r = 0; r < 3; ++r) h[j][r] = F[j][8 + r], o[j][r] = F[j][12 + r];
    for (int k = 0; k < 16; ++k) M[k] = F[6][k];
  }
};

// A DhArm with its constant twists' cosines and sines computed once (the benchmark's arm: computed
// on every call they are half of forward()'s sin and cos calls).
struct DhArmCached {
  DhArm arm;
  double ca[6], sa[6];
  explicit DhArmCached(const DhArm& a) : arm(a) { a.twist_trig(ca, sa); }
  void forward(const double* q, double* T) const {
    double F[7][16];
    arm.frames(q, ca, sa, F);
    for (int k = 0; k < 16; ++k) T[k] = F[6][k];
  }
  void jacobian(const double* q, double* J) const {
    double F[7][16];
    arm.frames(q, ca, sa, F);
    DhArm::jacobian_of(F, J);
  }
};

}  // namespace kinegen::test
