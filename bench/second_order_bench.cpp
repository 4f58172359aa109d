// Second-order kinematics, side by side in one run: the generated jacobian_dot() and
// jacobian_dot_qd() against Orocos KDL's ChainJntToJacDotSolver (hybrid form: the same frame and
// point), and the generated forward_and_jacobian() as the cost of first order.
//   kinegen_second_order_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <kdl/chainjnttojacdotsolver.hpp>
#include <kinegen/robots/iiwa7.hpp>
#include <kinegen/robots/iiwa7_spec.hpp>
#include <kinegen/robots/puma560.hpp>
#include <kinegen/robots/puma560_spec.hpp>
#include <kinegen/robots/ur5.hpp>
#include <kinegen/robots/ur5_spec.hpp>
#include <kinegen/runtime/kdl_chain.hpp>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr unsigned kConfigs = 1024, kMask = kConfigs - 1;

std::vector<double> random_values(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<double> v(static_cast<size_t>(n) * kConfigs);
  for (auto& x : v) x = u(rng);
  return v;
}

// The same configurations and rates as KDL's input type.
std::vector<KDL::JntArrayVel> kdl_inputs(int n, const std::vector<double>& qs,
                                         const std::vector<double>& qds) {
  std::vector<KDL::JntArrayVel> in;
  for (unsigned c = 0; c < kConfigs; ++c) {
    KDL::JntArrayVel v(n);
    for (int j = 0; j < n; ++j) v.q(j) = qs[c * n + j], v.qdot(j) = qds[c * n + j];
    in.push_back(v);
  }
  return in;
}

// One robot's benchmarks; a macro because a robot is a namespace.
#define KINEGEN_SECOND_ORDER_BENCHMARKS(NS)                                                        \
  void register_##NS() {                                                                           \
    namespace r = kinegen::robots::NS;                                                             \
    constexpr int n = r::dof;                                                                      \
    static const std::vector<double> qs = random_values(n, 1), qds = random_values(n, 2);          \
    const std::string base = #NS "/";                                                              \
    benchmark::RegisterBenchmark((base + "generated/forward_and_jacobian").c_str(),                \
                                 [](benchmark::State& state) {                                     \
                                   double T[16], J[6 * n];                                         \
                                   unsigned k = 0;                                                 \
                                   for (auto _ : state) {                                          \
                                     const unsigned i = (k++ & kMask) * n;                         \
                                     r::forward_and_jacobian(&qs[i], r::Params{}, T, J);           \
                                     benchmark::DoNotOptimize(T);                                  \
                                     benchmark::DoNotOptimize(J);                                  \
                                     benchmark::ClobberMemory();                                   \
                                   }                                                               \
                                 });                                                               \
    benchmark::RegisterBenchmark((base + "generated/jacobian_dot").c_str(),                        \
                                 [](benchmark::State& state) {                                     \
                                   double Jd[6 * n];                                               \
                                   unsigned k = 0;                                                 \
                                   for (auto _ : state) {                                          \
                                     const unsigned i = (k++ & kMask) * n;                         \
                                     r::jacobian_dot(&qs[i], &qds[i], r::Params{}, Jd);            \
                                     benchmark::DoNotOptimize(Jd);                                 \
                                     benchmark::ClobberMemory();                                   \
                                   }                                                               \
                                 });                                                               \
    benchmark::RegisterBenchmark((base + "generated/jacobian_dot_qd").c_str(),                     \
                                 [](benchmark::State& state) {                                     \
                                   double a[6];                                                    \
                                   unsigned k = 0;                                                 \
                                   for (auto _ : state) {                                          \
                                     const unsigned i = (k++ & kMask) * n;                         \
                                     r::jacobian_dot_qd(&qs[i], &qds[i], r::Params{}, a);          \
                                     benchmark::DoNotOptimize(a);                                  \
                                     benchmark::ClobberMemory();                                   \
                                   }                                                               \
                                 });                                                               \
    benchmark::RegisterBenchmark((base + "kdl/JntToJacDot").c_str(), [](benchmark::State& state) { \
      const KDL::Chain chain = kinegen::runtime::kdl_chain(r::spec::table);                        \
      KDL::ChainJntToJacDotSolver solver(chain);                                                   \
      solver.setRepresentation(KDL::ChainJntToJacDotSolver::HYBRID);                               \
      const std::vector<KDL::JntArrayVel> in = kdl_inputs(n, qs, qds);                             \
      KDL::Jacobian Jd(n);                                                                         \
      unsigned k = 0;                                                                              \
      for (auto _ : state) {                                                                       \
        solver.JntToJacDot(in[k++ & kMask], Jd);                                                   \
        benchmark::DoNotOptimize(Jd.data.data());                                                  \
        benchmark::ClobberMemory();                                                                \
      }                                                                                            \
    });                                                                                            \
    benchmark::RegisterBenchmark(                                                                  \
        (base + "kdl/JntToJacDot_qd").c_str(), [](benchmark::State& state) {                       \
          const KDL::Chain chain = kinegen::runtime::kdl_chain(r::spec::table);                    \
          KDL::ChainJntToJacDotSolver solver(chain);                                               \
          solver.setRepresentation(KDL::ChainJntToJacDotSolver::HYBRID);                           \
          const std::vector<KDL::JntArrayVel> in = kdl_inputs(n, qs, qds);                         \
          KDL::Twist a;                                                                            \
          unsigned k = 0;                                                                          \
          for (auto _ : state) {                                                                   \
            solver.JntToJacDot(in[k++ & kMask], a);                                                \
            benchmark::DoNotOptimize(a);                                                           \
            benchmark::ClobberMemory();                                                            \
          }                                                                                        \
        });                                                                                        \
  }

KINEGEN_SECOND_ORDER_BENCHMARKS(ur5)
KINEGEN_SECOND_ORDER_BENCHMARKS(puma560)
KINEGEN_SECOND_ORDER_BENCHMARKS(iiwa7)

}  // namespace

int main(int argc, char** argv) {
  register_ur5();
  register_puma560();
  register_iiwa7();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
