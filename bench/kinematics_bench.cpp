// Evaluation speed of the generated kinematics against Orocos KDL, the runtime's numeric
// reference, a plain fixed-size Eigen DH implementation and the sin/cos floor; plus the same
// generated functions on batch scalars. bench/run_eval.py runs this with repetitions and turns
// the medians into the tables of bench/RESULTS.md.
//
// Every benchmark cycles through kConfigs pre-generated random configurations (so nothing can be
// constant-folded), passes its outputs through benchmark::DoNotOptimize, and measures one call
// (one batch call for the batch benchmarks) per iteration.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <cstdint>
#include <kdl/chain.hpp>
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

#include "batch_bench.hpp"
#include "bench_robots.hpp"

namespace kinegen::bench {

// Defined in batch_mvec_avx2.cpp / batch_mvec_avx512.cpp when the compiler can build them.
void register_mvec_avx2();
void register_mvec_avx512();

namespace rt = kinegen::runtime;

namespace {

constexpr unsigned kMask = kConfigs - 1;

// A straightforward, allocation-free Eigen DH implementation: fixed-size 4x4 products per row and
// the textbook Jacobian from the frames. It is the "hand-written Eigen" point of comparison.
template <int N>
struct EigenDh {
  explicit EigenDh(const rt::DhTable& t) : table(t) {
    for (int i = 0; i < N; ++i)
      ca[i] = std::cos(t.rows[i].alpha), sa[i] = std::sin(t.rows[i].alpha);
  }
  const rt::DhTable& table;
  double ca[N], sa[N];  // the constant twists' cosines and sines, computed once

  Eigen::Matrix4d link(int i, double q) const {
    const rt::DhRow& r = table.rows[i];
    const double th = r.theta + (r.type == rt::JointType::Revolute ? q : 0.0);
    const double d = r.d + (r.type == rt::JointType::Prismatic ? q : 0.0);
    const double ct = std::cos(th), st = std::sin(th), ca = this->ca[i], sa = this->sa[i];
    Eigen::Matrix4d m;
    if (table.convention == rt::Convention::Standard) {
      m << ct, -st * ca, st * sa, r.a * ct,  //
          st, ct * ca, -ct * sa, r.a * st,   //
          0, sa, ca, d,                      //
          0, 0, 0, 1;
    } else {
      m << ct, -st, 0, r.a,                //
          st * ca, ct * ca, -sa, -sa * d,  //
          st * sa, ct * sa, ca, ca * d,    //
          0, 0, 0, 1;
    }
    return m;
  }

  void forward(const double* q, Eigen::Matrix4d& T) const {
    T.setIdentity();
    for (int i = 0; i < N; ++i) T = T * link(i, q[i]);
  }

  void forward_and_jacobian(const double* q, Eigen::Matrix4d& T,
                            Eigen::Matrix<double, 6, N>& J) const {
    std::array<Eigen::Matrix4d, N + 1> f;
    f[0].setIdentity();
    for (int i = 0; i < N; ++i) f[i + 1] = f[i] * link(i, q[i]);
    T = f[N];
    const Eigen::Vector3d pe = T.template block<3, 1>(0, 3);
    for (int i = 0; i < N; ++i) {
      const Eigen::Matrix4d& a = table.convention == rt::Convention::Modified ? f[i + 1] : f[i];
      const Eigen::Vector3d z = a.template block<3, 1>(0, 2), o = a.template block<3, 1>(0, 3);
      if (table.rows[i].type == rt::JointType::Revolute) {
        J.template block<3, 1>(0, i) = z.cross(pe - o);
        J.template block<3, 1>(3, i) = z;
      } else {
        J.template block<3, 1>(0, i) = z;
        J.template block<3, 1>(3, i).setZero();
      }
    }
  }
};

template <class Robot>
struct RegisterScalar {
  static constexpr int n = Robot::dof;  // a member, not a local: Clang 14 would want it captured
  void operator()() const {
    const std::string base = std::string(Robot::name) + "/";

    // --- generated -------------------------------------------------------------------------
    benchmark::RegisterBenchmark((base + "generated/forward").c_str(), [](benchmark::State& state) {
      const std::vector<double>& qs = Robot::configs();
      const typename Robot::Params p{};
      double T[16];
      unsigned k = 0;
      for (auto _ : state) {
        Robot::forward(&qs[(k++ & kMask) * n], p, T);
        benchmark::DoNotOptimize(T);
        benchmark::ClobberMemory();
      }
    });
    benchmark::RegisterBenchmark((base + "generated/jacobian").c_str(),
                                 [](benchmark::State& state) {
                                   const std::vector<double>& qs = Robot::configs();
                                   const typename Robot::Params p{};
                                   double J[6 * n];
                                   unsigned k = 0;
                                   for (auto _ : state) {
                                     Robot::jacobian(&qs[(k++ & kMask) * n], p, J);
                                     benchmark::DoNotOptimize(J);
                                     benchmark::ClobberMemory();
                                   }
                                 });
    benchmark::RegisterBenchmark((base + "generated/forward+jacobian").c_str(),
                                 [](benchmark::State& state) {
                                   const std::vector<double>& qs = Robot::configs();
                                   const typename Robot::Params p{};
                                   double T[16], J[6 * n];
                                   unsigned k = 0;
                                   for (auto _ : state) {
                                     const double* q = &qs[(k++ & kMask) * n];
                                     Robot::forward(q, p, T);
                                     Robot::jacobian(q, p, J);
                                     benchmark::DoNotOptimize(T);
                                     benchmark::DoNotOptimize(J);
                                     benchmark::ClobberMemory();
                                   }
                                 });
    benchmark::RegisterBenchmark((base + "generated/forward_and_jacobian").c_str(),
                                 [](benchmark::State& state) {
                                   const std::vector<double>& qs = Robot::configs();
                                   const typename Robot::Params p{};
                                   double T[16], J[6 * n];
                                   unsigned k = 0;
                                   for (auto _ : state) {
                                     Robot::forward_and_jacobian(&qs[(k++ & kMask) * n], p, T, J);
                                     benchmark::DoNotOptimize(T);
                                     benchmark::DoNotOptimize(J);
                                     benchmark::ClobberMemory();
                                   }
                                 });
    if constexpr (Robot::square) {
      benchmark::RegisterBenchmark((base + "generated/det_jacobian").c_str(),
                                   [](benchmark::State& state) {
                                     const std::vector<double>& qs = Robot::configs();
                                     const typename Robot::Params p{};
                                     unsigned k = 0;
                                     for (auto _ : state) {
                                       double d = Robot::det_jacobian(&qs[(k++ & kMask) * n], p);
                                       benchmark::DoNotOptimize(d);
                                     }
                                   });
      benchmark::RegisterBenchmark((base + "generated/singular_factors").c_str(),
                                   [](benchmark::State& state) {
                                     const std::vector<double>& qs = Robot::configs();
                                     const typename Robot::Params p{};
                                     double f[Robot::num_factors > 0 ? Robot::num_factors : 1];
                                     unsigned k = 0;
                                     for (auto _ : state) {
                                       Robot::singular_factors(&qs[(k++ & kMask) * n], p, f);
                                       benchmark::DoNotOptimize(f);
                                       benchmark::ClobberMemory();
                                     }
                                   });
    }

    // --- the floor: dof sin/cos pairs on the same inputs --------------------------------------
    // floor/sincos keeps each pair in locals, as the generated code does, so that the compiler
    // fuses it into one sincos() call (GCC does; Clang 14 does not without -fno-math-errno);
    // floor/sin+cos stores sin before calling cos, which keeps them two calls under any compiler.
    benchmark::RegisterBenchmark((base + "floor/sincos").c_str(), [](benchmark::State& state) {
      const std::vector<double>& qs = Robot::configs();
      double out[2 * n];
      unsigned k = 0;
      for (auto _ : state) {
        const double* q = &qs[(k++ & kMask) * n];
        for (int i = 0; i < n; ++i) {
          const double s = std::sin(q[i]), c = std::cos(q[i]);
          out[2 * i] = s;
          out[2 * i + 1] = c;
        }
        benchmark::DoNotOptimize(out);
        benchmark::ClobberMemory();
      }
    });
    benchmark::RegisterBenchmark((base + "floor/sin+cos").c_str(), [](benchmark::State& state) {
      const std::vector<double>& qs = Robot::configs();
      double out[2 * n];
      unsigned k = 0;
      for (auto _ : state) {
        const double* q = &qs[(k++ & kMask) * n];
        for (int i = 0; i < n; ++i) {
          out[2 * i] = std::sin(q[i]);
          out[2 * i + 1] = std::cos(q[i]);
        }
        benchmark::DoNotOptimize(out);
        benchmark::ClobberMemory();
      }
    });

    // --- Orocos KDL ---------------------------------------------------------------------------
    struct Kdl {
      KDL::Chain chain = rt::kdl_chain(Robot::table());
      KDL::ChainFkSolverPos_recursive fk{chain};
      KDL::ChainJntToJacSolver jac{chain};
      std::vector<KDL::JntArray> qs;
      Kdl() {
        const std::vector<double>& q = Robot::configs();
        for (int c = 0; c < kConfigs; ++c) {
          KDL::JntArray a(n);
          for (int i = 0; i < n; ++i)
            a(static_cast<unsigned>(i)) = q[static_cast<size_t>(c * n + i)];
          qs.push_back(a);
        }
      }
    };
    benchmark::RegisterBenchmark((base + "kdl/forward").c_str(), [](benchmark::State& state) {
      Kdl kdl;
      KDL::Frame f;
      unsigned k = 0;
      for (auto _ : state) {
        kdl.fk.JntToCart(kdl.qs[k++ & kMask], f);
        benchmark::DoNotOptimize(f);
        benchmark::ClobberMemory();
      }
    });
    benchmark::RegisterBenchmark((base + "kdl/jacobian").c_str(), [](benchmark::State& state) {
      Kdl kdl;
      KDL::Jacobian J(n);
      unsigned k = 0;
      for (auto _ : state) {
        kdl.jac.JntToJac(kdl.qs[k++ & kMask], J);
        benchmark::DoNotOptimize(J.data.data());
        benchmark::ClobberMemory();
      }
    });
    benchmark::RegisterBenchmark((base + "kdl/forward+jacobian").c_str(),
                                 [](benchmark::State& state) {
                                   Kdl kdl;
                                   KDL::Frame f;
                                   KDL::Jacobian J(n);
                                   unsigned k = 0;
                                   for (auto _ : state) {
                                     const KDL::JntArray& q = kdl.qs[k++ & kMask];
                                     kdl.fk.JntToCart(q, f);
                                     kdl.jac.JntToJac(q, J);
                                     benchmark::DoNotOptimize(f);
                                     benchmark::DoNotOptimize(J.data.data());
                                     benchmark::ClobberMemory();
                                   }
                                 });
    if constexpr (Robot::square) {
      benchmark::RegisterBenchmark(
          (base + "kdl/det_jacobian").c_str(), [](benchmark::State& state) {
            Kdl kdl;
            KDL::Jacobian J(n);
            const std::vector<int> rows = Robot::task_rows();
            Eigen::Matrix<double, n, n> m;
            unsigned k = 0;
            for (auto _ : state) {
              kdl.jac.JntToJac(kdl.qs[k++ & kMask], J);
              for (int r = 0; r < n; ++r) m.row(r) = J.data.row(rows[static_cast<size_t>(r)]);
              double d = Eigen::PartialPivLU<Eigen::Matrix<double, n, n>>(m).determinant();
              benchmark::DoNotOptimize(d);
            }
          });
    }

    // --- the runtime's numeric reference (deliberately naive) ---------------------------------
    benchmark::RegisterBenchmark((base + "reference/forward").c_str(), [](benchmark::State& state) {
      const std::vector<double>& qs = Robot::configs();
      unsigned k = 0;
      for (auto _ : state) {
        Eigen::Matrix4d T = rt::forward(Robot::table(), &qs[(k++ & kMask) * n]);
        benchmark::DoNotOptimize(T.data());
        benchmark::ClobberMemory();
      }
    });
    benchmark::RegisterBenchmark(
        (base + "reference/jacobian").c_str(), [](benchmark::State& state) {
          const std::vector<double>& qs = Robot::configs();
          unsigned k = 0;
          for (auto _ : state) {
            Eigen::MatrixXd J = rt::jacobian(Robot::table(), &qs[(k++ & kMask) * n]);
            benchmark::DoNotOptimize(J.data());
            benchmark::ClobberMemory();
          }
        });
    benchmark::RegisterBenchmark((base + "reference/forward+jacobian").c_str(),
                                 [](benchmark::State& state) {
                                   const std::vector<double>& qs = Robot::configs();
                                   unsigned k = 0;
                                   for (auto _ : state) {
                                     const double* q = &qs[(k++ & kMask) * n];
                                     Eigen::Matrix4d T = rt::forward(Robot::table(), q);
                                     Eigen::MatrixXd J = rt::jacobian(Robot::table(), q);
                                     benchmark::DoNotOptimize(T.data());
                                     benchmark::DoNotOptimize(J.data());
                                     benchmark::ClobberMemory();
                                   }
                                 });
    if constexpr (Robot::square) {
      benchmark::RegisterBenchmark(
          (base + "reference/det_jacobian").c_str(), [](benchmark::State& state) {
            const std::vector<double>& qs = Robot::configs();
            const std::vector<int> rows = Robot::task_rows();
            unsigned k = 0;
            for (auto _ : state) {
              double d =
                  rt::determinant(rt::task_jacobian(Robot::table(), &qs[(k++ & kMask) * n], rows));
              benchmark::DoNotOptimize(d);
            }
          });
    }

    // --- plain fixed-size Eigen DH (hand-written comparison point) ----------------------------
    benchmark::RegisterBenchmark((base + "eigen_dh/forward").c_str(), [](benchmark::State& state) {
      const std::vector<double>& qs = Robot::configs();
      const EigenDh<n> dh(Robot::table());
      Eigen::Matrix4d T;
      unsigned k = 0;
      for (auto _ : state) {
        dh.forward(&qs[(k++ & kMask) * n], T);
        benchmark::DoNotOptimize(T.data());
        benchmark::ClobberMemory();
      }
    });
    benchmark::RegisterBenchmark((base + "eigen_dh/forward+jacobian").c_str(),
                                 [](benchmark::State& state) {
                                   const std::vector<double>& qs = Robot::configs();
                                   const EigenDh<n> dh(Robot::table());
                                   Eigen::Matrix4d T;
                                   Eigen::Matrix<double, 6, n> J;
                                   unsigned k = 0;
                                   for (auto _ : state) {
                                     dh.forward_and_jacobian(&qs[(k++ & kMask) * n], T, J);
                                     benchmark::DoNotOptimize(T.data());
                                     benchmark::DoNotOptimize(J.data());
                                     benchmark::ClobberMemory();
                                   }
                                 });
  }
};

template <class Robot>
struct RegisterEigenBatches {
  void operator()() const {
    // Eigen 3.4: double sin/cos run one scalar call per lane; float sin/cos are vectorised.
    register_batch<Robot, Eigen::Array<double, 4, 1>, 4>("eigen_array_double_x4");
    register_batch<Robot, Eigen::Array<float, 8, 1>, 8>("eigen_array_float_x8");
  }
};

}  // namespace
}  // namespace kinegen::bench

int main(int argc, char** argv) {
  using namespace kinegen::bench;
  for_each_robot<RegisterScalar>();
  for_each_robot<RegisterEigenBatches>();
#if defined(KINEGEN_BENCH_MVEC_AVX2)
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) register_mvec_avx2();
#endif
#if defined(KINEGEN_BENCH_MVEC_AVX512)
  if (__builtin_cpu_supports("avx512f")) register_mvec_avx512();
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("compiler", __VERSION__);
  benchmark::AddCustomContext("configurations", std::to_string(kConfigs));
#if defined(KINEGEN_BENCH_CXX_FLAGS)
  benchmark::AddCustomContext("cxx_flags", KINEGEN_BENCH_CXX_FLAGS);
#endif
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
