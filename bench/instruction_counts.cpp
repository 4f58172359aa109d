// Deterministic companion of kinematics_bench: every measured operation wrapped in one noinline
// function and called exactly once per configuration (kConfigs times), so that under
//   valgrind --tool=callgrind kinegen_instruction_counts
// the inclusive instruction count of a wrapper divided by kConfigs is its instructions per call,
// a figure that does not depend on how busy the machine is. bench/instruction_counts.py runs it.
#include <Eigen/Dense>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kinegen/runtime/kdl_chain.hpp>
#include <kinegen/runtime/reference.hpp>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bench_robots.hpp"

namespace {

using namespace kinegen::bench;
namespace rt = kinegen::runtime;

volatile double sink;

// noipa (GCC): no inlining, and no identical-code folding or constant propagation across the
// wrappers either, so that each robot's wrapper is its own function with its own count.
#if defined(__clang__)
#define KG_MEASURED __attribute__((noinline))
#else
#define KG_MEASURED __attribute__((noipa))
#endif

template <class Robot>
struct Counted {
  using P = typename Robot::Params;
  static constexpr int n = Robot::dof;

  KG_MEASURED static void gen_forward(const double* q, const P& p, double* T) {
    Robot::forward(q, p, T);
  }
  KG_MEASURED static void gen_jacobian(const double* q, const P& p, double* J) {
    Robot::jacobian(q, p, J);
  }
  KG_MEASURED static void gen_forward_and_jacobian(const double* q, const P& p, double* T,
                                                   double* J) {
    Robot::forward_and_jacobian(q, p, T, J);
  }
  KG_MEASURED static double gen_det(const double* q, const P& p) {
    return Robot::det_jacobian(q, p);
  }
  KG_MEASURED static void floor_sincos(const double* q, double* out) {
    for (int i = 0; i < n; ++i) {
      const double s = std::sin(q[i]), c = std::cos(q[i]);
      out[2 * i] = s;
      out[2 * i + 1] = c;
    }
  }
  KG_MEASURED static void kdl_forward_and_jacobian(KDL::ChainFkSolverPos_recursive& fk,
                                                   KDL::ChainJntToJacSolver& jac,
                                                   const KDL::JntArray& q, KDL::Frame& f,
                                                   KDL::Jacobian& J) {
    fk.JntToCart(q, f);
    jac.JntToJac(q, J);
  }
  KG_MEASURED static void reference_forward_and_jacobian(const double* q, double* out) {
    const Eigen::Matrix4d T = rt::forward(Robot::table(), q);
    const Eigen::MatrixXd J = rt::jacobian(Robot::table(), q);
    out[0] = T(0, 3) + J(0, 0);
  }

  void operator()() const {
    const std::vector<double>& qs = Robot::configs();
    const P p{};
    double T[16], J[6 * n], F[2 * n];
    KDL::Chain chain = rt::kdl_chain(Robot::table());
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainJntToJacSolver jac(chain);
    KDL::JntArray kq(n);
    KDL::Frame kf;
    KDL::Jacobian kj(n);
    double acc = 0;
    for (int c = 0; c < kConfigs; ++c) {
      const double* q = &qs[static_cast<size_t>(c * n)];
      gen_forward(q, p, T);
      acc += T[12];
      gen_jacobian(q, p, J);
      acc += J[0];
      gen_forward_and_jacobian(q, p, T, J);
      acc += T[12] + J[0];
      if constexpr (Robot::square) acc += gen_det(q, p);
      floor_sincos(q, F);
      acc += F[0];
      for (int i = 0; i < n; ++i) kq(static_cast<unsigned>(i)) = q[i];
      kdl_forward_and_jacobian(fk, jac, kq, kf, kj);
      acc += kf.p(0) + kj(0, 0);
      reference_forward_and_jacobian(q, F);
      acc += F[0];
    }
    sink = acc;
  }
};

}  // namespace

int main() {
  for_each_robot<Counted>();
  std::printf("calls per function: %d\n", kConfigs);
  return 0;
}
