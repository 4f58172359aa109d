// IK benchmark: kinegen's IkSolver (runtime/ik.hpp over the generated code) against Orocos KDL's
// ChainIkSolverPos_LMA, on the same targets (FK of random configurations within the limits) and
// the same starts (random configurations), both judged by the same residual on the generated FK:
// solved = position error < 1e-10 m and rotation error < 1e-10 rad (and, looser, < 1e-6).
//
// First prints a table over --trials solves per robot (default 10,000; the figure), then
// runs the Google Benchmark timings, which cycle through the first 1024 of the same pairs.
//
//   kinegen_ik_bench [--trials=N] [benchmark flags]
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kinegen/robots/jaco6.hpp>
#include <kinegen/robots/jaco6_spec.hpp>
#include <kinegen/runtime/ik.hpp>
#include <kinegen/runtime/ik_free_joint.hpp>
#include <kinegen/runtime/ik_general_6r.hpp>
#include <kinegen/runtime/kdl_chain.hpp>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ik_robots.hpp"
#include "support/dh_arm.hpp"

namespace {

namespace rt = kinegen::runtime;
using namespace kinegen::test::ik;
using Jaco6 = kinegen::robots::jaco6::spec::Robot;

constexpr double kTolerance = 1e-10;
// KDL's LMA cannot meet 1e-10 rad (see the note in bench/RESULTS.md), so a looser figure too.
constexpr double kLooseTolerance = 1e-6;

struct Problem {
  Eigen::Matrix4d target;
  std::vector<double> start;
};

// A numeric arm's zero-configuration screw geometry, for the general 6R solver.
struct Geometry {
  double h[6][3], o[6][3], M[16];
  explicit Geometry(const kinegen::test::DhArm& a) { a.geometry(h, o, M); }
};

// A general 6R arm (tests/robots/ik_general at its default parameters: no axes meet, none are
// parallel, no closed form): forward() and jacobian() by the numeric DH code of the tests with the
// twists' cosines and sines computed once (the generated ones of that arm are not compiled into
// the benchmark), the same for every solver.
struct General6r {
  static constexpr std::string_view name = "general6r";
  static constexpr int dof = 6;
  static constexpr rt::DhRow rows[6] = {{rt::JointType::Revolute, 0.12, 1.1, 0.31, 0},
                                        {rt::JointType::Revolute, 0.45, 0.4, 0.13, 0},
                                        {rt::JointType::Revolute, 0.08, -1.3, -0.09, 0},
                                        {rt::JointType::Revolute, 0.11, 0.9, 0.38, 0},
                                        {rt::JointType::Revolute, 0.07, -0.7, 0.06, 0},
                                        {rt::JointType::Revolute, 0.05, 0.3, 0.09, 0}};
  static kinegen::test::DhArm arm() {
    kinegen::test::DhArm a{};
    for (int j = 0; j < 6; ++j) a.a[j] = rows[j].a, a.alpha[j] = rows[j].alpha, a.d[j] = rows[j].d;
    return a;
  }
  static const kinegen::test::DhArmCached& cached() {
    static const kinegen::test::DhArmCached c(arm());
    return c;
  }
  static rt::DhTable table() { return {rt::Convention::Standard, 6, rows}; }
  void forward(const double* q, double* T) const { cached().forward(q, T); }
  void jacobian(const double* q, double* J) const { cached().jacobian(q, J); }
  static std::vector<std::pair<double, double>> limits() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return std::vector<std::pair<double, double>>(6, {-inf, inf});
  }
  static std::vector<int> task_rows() { return {0, 1, 2, 3, 4, 5}; }
  // Every solution: the runtime's general 6R solver, as the generated inverse() calls it.
  // The arm's screw geometry once (a constant of the arm, as in generated code).
  static const Geometry& geometry() {
    static const Geometry g(arm());
    return g;
  }
  static int inverse(const double* T, double* q) {
    const Geometry& g = geometry();
    const kinegen::test::DhArmCached& a = cached();
    auto fk = [&a](const double* x, double* F) { a.forward(x, F); };
    auto jac = [&a](const double* x, double* J) { a.jacobian(x, J); };
    auto fk_trig = [&a](const double* x, const double*, const double*, double* F) {
      a.forward(x, F);
    };
    return rt::inverse_general_6r(g.h, g.o, g.M, T, fk, jac, fk_trig, 16, q);
  }
};

// jaco6 with the general 6R solver's equations built in double by the runtime from the screw
// geometry (what an arm without generated ones gets) instead of the emitted ones; forward() and
// jacobian() the generated ones, as in jaco6's inverse().
struct Jaco6RuntimeEquations : Jaco6 {
  static constexpr std::string_view name = "jaco6_runtime_equations";
  static const Geometry& geometry() {
    static const Geometry g([] {
      kinegen::test::DhArm x{};
      for (int j = 0; j < 6; ++j) {
        const rt::DhRow& r = kinegen::robots::jaco6::spec::rows[j];
        x.a[j] = r.a, x.alpha[j] = r.alpha, x.d[j] = r.d;
      }
      return x;
    }());
    return g;
  }
  static int inverse(const double* T, double* q) {
    const Geometry& g = geometry();
    const kinegen::robots::jaco6::Params p{};
    auto fk = [&](const double* x, double* F) { kinegen::robots::jaco6::forward(x, p, F); };
    auto jac = [&](const double* x, double* J) { kinegen::robots::jaco6::jacobian(x, p, J); };
    auto fk_trig = [&](const double* x, const double*, const double*, double* F) { fk(x, F); };
    return rt::inverse_general_6r(g.h, g.o, g.M, T, fk, jac, fk_trig, 16, q);
  }
};

template <class R>
std::vector<Problem> problems(int n) {
  const rt::JointLimits ranges = rt::sampling_ranges(R::table(), R::limits());
  std::mt19937_64 rng(20260101);  // the seed of tests/ik_solver_test.cpp
  std::vector<Problem> out;
  for (int k = 0; k < n; ++k) {
    const std::vector<double> q = rt::random_configuration(R::table(), rng, ranges);
    Problem p{Eigen::Matrix4d::Identity(), rt::random_configuration(R::table(), rng, ranges)};
    R{}.forward(q.data(), p.target.data());
    out.push_back(std::move(p));
  }
  return out;
}

struct Outcome {
  bool solved = false;        // residual < kTolerance
  bool solved_loose = false;  // residual < kLooseTolerance
  bool within_limits = true;
  int iterations = 0;
  int restarts = 0;
};

// The one judge for both solvers: the generated FK at the returned configuration.
template <class R>
Outcome judge(const Eigen::Matrix4d& target, const double* q) {
  Eigen::Matrix4d t;
  R{}.forward(q, t.data());
  const rt::Twist e = rt::pose_error(target, t);
  Outcome o;
  const double position = e.head<3>().norm(), rotation = e.tail<3>().norm();
  o.solved = position < kTolerance && rotation < kTolerance;
  o.solved_loose = position < kLooseTolerance && rotation < kLooseTolerance;
  const rt::JointLimits lim = R::limits();
  for (int i = 0; i < R::dof; ++i) {
    if (q[i] < lim[static_cast<std::size_t>(i)].first ||
        q[i] > lim[static_cast<std::size_t>(i)].second) {
      o.within_limits = false;
    }
  }
  return o;
}

template <class R>
class Kinegen {
 public:
  explicit Kinegen(int max_restarts) : ik_(R{}, options(max_restarts)) {}
  Outcome solve(const Problem& p) const {
    const rt::IkResult r = ik_.solve(p.target, p.start.data());
    Outcome o = judge<R>(p.target, r.q.data());
    o.iterations = r.iterations;
    o.restarts = r.restarts;
    return o;
  }

 private:
  static rt::IkOptions options(int max_restarts) {
    rt::IkOptions o;
    o.max_restarts = max_restarts;
    return o;
  }
  rt::IkSolver<R> ik_;
};

// KDL's Levenberg-Marquardt, with unit task weights (its default weighs rotation by 0.01) and
// eps = 1e-10 on the weighted error norm, so that it stops where the judge would accept; its
// default 500 iterations. It has no joint limits and no restarts.
template <class R>
class KdlLma {
 public:
  KdlLma()
      : chain_(rt::kdl_chain(R::table())),
        solver_(std::make_unique<KDL::ChainIkSolverPos_LMA>(
            chain_, Eigen::Matrix<double, 6, 1>::Ones(), kTolerance, 500)),
        start_(R::dof),
        out_(R::dof) {}
  Outcome solve(const Problem& p) {
    for (int i = 0; i < R::dof; ++i) start_(i) = p.start[static_cast<std::size_t>(i)];
    KDL::Frame goal;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) goal.M(r, c) = p.target(r, c);
      goal.p(r) = p.target(r, 3);
    }
    solver_->CartToJnt(start_, goal, out_);
    Outcome o = judge<R>(p.target, out_.data.data());
    o.iterations = solver_->lastNrOfIter;
    return o;
  }

 private:
  KDL::Chain chain_;  // before the solver, which keeps a reference to it
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> solver_;
  KDL::JntArray start_, out_;
};

template <class Solver>
void table_row(const char* robot, const char* solver_name, Solver& solver,
               const std::vector<Problem>& ps) {
  int solved = 0, loose = 0, outside = 0;
  long iterations = 0, restarts = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const Problem& p : ps) {
    const Outcome o = solver.solve(p);
    solved += o.solved;
    loose += o.solved_loose;
    outside += o.solved_loose && !o.within_limits;
    iterations += o.iterations;
    restarts += o.restarts;
  }
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
      static_cast<double>(ps.size());
  const double n = static_cast<double>(ps.size());
  std::printf("| %-9s | %-26s | %7.2f%% | %7.2f%% | %7d | %10.1f | %8.3f | %8.1f |\n", robot,
              solver_name, 100.0 * solved / n, 100.0 * loose / n, outside, iterations / n,
              restarts / n, us);
}

template <class R>
void table(int trials) {
  const std::vector<Problem> ps = problems<R>(trials);
  const char* name = R::name.data();
  Kinegen<R> with(20), without(0);
  KdlLma<R> kdl;
  table_row(name, "kinegen (20 restarts)", with, ps);
  table_row(name, "kinegen (no restarts)", without, ps);
  table_row(name, "KDL ChainIkSolverPos_LMA", kdl, ps);
}

template <class Solver, class R>
void bm_solve(benchmark::State& state, Solver& solver) {
  const std::vector<Problem> ps = problems<R>(1024);
  std::size_t k = 0;
  double solved = 0, loose = 0, iterations = 0, n = 0;
  for (auto _ : state) {
    const Outcome o = solver.solve(ps[k]);
    benchmark::DoNotOptimize(o);
    solved += o.solved;
    loose += o.solved_loose;
    iterations += o.iterations;
    ++n;
    k = (k + 1) % ps.size();
  }
  state.counters["solved_1e-10"] = n > 0 ? solved / n : 0.0;
  state.counters["solved_1e-6"] = n > 0 ? loose / n : 0.0;
  state.counters["iterations"] = n > 0 ? iterations / n : 0.0;
}

template <class R>
void register_robot() {
  const std::string name(R::name);
  benchmark::RegisterBenchmark(("ik/kinegen_restarts/" + name).c_str(), [](benchmark::State& s) {
    Kinegen<R> solver(20);
    bm_solve<Kinegen<R>, R>(s, solver);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("ik/kinegen_single/" + name).c_str(), [](benchmark::State& s) {
    Kinegen<R> solver(0);
    bm_solve<Kinegen<R>, R>(s, solver);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("ik/kdl_lma/" + name).c_str(), [](benchmark::State& s) {
    KdlLma<R> solver;
    bm_solve<KdlLma<R>, R>(s, solver);
  })->Unit(benchmark::kMicrosecond);
}

// The generated closed-form inverse() (every solution) on the same targets.
template <class R, class Inverse>
void register_analytic(Inverse inverse) {
  const std::string name(R::name);
  benchmark::RegisterBenchmark(("ik/kinegen_analytic/" + name).c_str(), [inverse](
                                                                            benchmark::State& s) {
    const std::vector<Problem> ps = problems<R>(1024);
    double q[16 * 6];
    std::size_t i = 0;
    double solutions = 0, calls = 0, reached = 0;
    for (auto _ : s) {
      const int k = inverse(ps[i].target.data(), q);
      benchmark::DoNotOptimize(q);
      solutions += k;
      reached += k > 0 ? 1 : 0;
      calls += 1;
      i = (i + 1) % ps.size();
    }
    // The CSV reporter needs every run to carry the same counters: "solved" is the share of
    // targets with a solution (each one checked by forward() inside inverse()); the mean number
    // of solutions goes into the label.
    s.counters["iterations"] = 1.0;
    s.counters["solved_1e-10"] = calls > 0 ? reached / calls : 0.0;
    s.counters["solved_1e-6"] = calls > 0 ? reached / calls : 0.0;
    char label[40];
    std::snprintf(label, sizeof label, "solutions=%.2f", calls > 0 ? solutions / calls : 0.0);
    s.SetLabel(label);
  })->Unit(benchmark::kMicrosecond);
}

// The generated free-joint inverse() of a seven-joint arm (every solution at the free joint's
// value, IKFast's convention) on targets of the same kind: FK of random q within the limits, the
// free value that q's. Beside register_analytic's six-joint arms, same counters.
template <class R, class Inverse>
void register_analytic_free(int free, Inverse inverse) {
  const std::string name(R::name);
  benchmark::RegisterBenchmark(
      ("ik/kinegen_analytic_free/" + name).c_str(),
      [free, inverse](benchmark::State& s) {
        const rt::JointLimits ranges = rt::sampling_ranges(R::table(), R::limits());
        std::mt19937_64 rng(20260101);
        std::vector<Eigen::Matrix4d> targets(1024, Eigen::Matrix4d::Identity());
        std::vector<double> values;
        for (auto& t : targets) {
          const std::vector<double> q = rt::random_configuration(R::table(), rng, ranges);
          R{}.forward(q.data(), t.data());
          values.push_back(q[static_cast<std::size_t>(free)]);
        }
        double q[8 * 7];
        std::size_t i = 0;
        double solutions = 0, calls = 0, reached = 0;
        for (auto _ : s) {
          const int k = inverse(targets[i].data(), &values[i], q);
          benchmark::DoNotOptimize(q);
          solutions += k;
          reached += k > 0 ? 1 : 0;
          calls += 1;
          i = (i + 1) % targets.size();
        }
        s.counters["iterations"] = 1.0;
        s.counters["solved_1e-10"] = calls > 0 ? reached / calls : 0.0;
        s.counters["solved_1e-6"] = calls > 0 ? reached / calls : 0.0;
        char label[40];
        std::snprintf(label, sizeof label, "solutions=%.2f", calls > 0 ? solutions / calls : 0.0);
        s.SetLabel(label);
      })
      ->Unit(benchmark::kMicrosecond);
}

// The runtime's sweep over the free joint (sweep_free_joint: inverse() at `count` values spanning
// the free joint's limits, every solution within the limits, nearest to the seed first) for a
// planner's query: targets as above, the seed the q each came from.
template <class R, class Inverse>
void register_sweep_free(int free, int count, int max_solutions, Inverse inverse) {
  const std::string name(R::name);
  benchmark::RegisterBenchmark(
      ("ik/kinegen_sweep_free/" + name + "/" + std::to_string(count)).c_str(),
      [free, count, max_solutions, inverse](benchmark::State& s) {
        const rt::JointLimits limits = R::limits();
        const rt::JointLimits ranges = rt::sampling_ranges(R::table(), limits);
        std::mt19937_64 rng(20260101);
        std::vector<Eigen::Matrix4d> targets(256, Eigen::Matrix4d::Identity());
        std::vector<std::vector<double>> seeds;
        for (auto& t : targets) {
          seeds.push_back(rt::random_configuration(R::table(), rng, ranges));
          R{}.forward(seeds.back().data(), t.data());
        }
        std::size_t i = 0;
        double solutions = 0, calls = 0;
        for (auto _ : s) {
          const double* T = targets[i].data();
          auto at = [&](const double* f, double* q) { return inverse(T, f, q); };
          const auto swept =
              rt::sweep_free_joint(at, R::dof, max_solutions, seeds[i].data(), free, count, limits);
          benchmark::DoNotOptimize(swept.data());
          solutions += static_cast<double>(swept.size());
          calls += 1;
          i = (i + 1) % targets.size();
        }
        char label[40];
        std::snprintf(label, sizeof label, "solutions=%.1f", calls > 0 ? solutions / calls : 0.0);
        s.SetLabel(label);
      })
      ->Unit(benchmark::kMicrosecond);
}

// The general 6R solve's eigenvalue stage alone, on the 16 x 16 matrices that its first start
// builds for the 1024 targets (captured before the timing loop, as inverse() builds them): the
// solver's own Hessenberg and Francis QR (eigenvalues only), the same with the real eigenvalues'
// vectors (what a solve runs), and, as the peer, Eigen's EigenSolver without vectors. How much of
// a whole solve this stage is, and how fast it can be, is what bounds the solve's time.
template <class R>
void register_eigen_stage() {
  using Matrix16 = Eigen::Matrix<double, 16, 16>;
  auto matrices = [] {
    std::vector<Matrix16> out;
    const Geometry& g = R::geometry();
    for (const Problem& p : problems<R>(1024)) {
      const auto P = rt::ik_problem<double>(g.h, g.o, g.M, p.target.data());
      rt::ik6r::Rigid C[6];
      rt::ik6r::Solver::loop_links(P, C);
      int order[6];
      rt::ik6r::start_order(C, order);
      rt::ik6r::Solver sv;
      for (const int k : order) {
        sv.build(C, k);
        if (sv.q_ratio() > 1e-9) break;
      }
      rt::ik6r::Reduced best;
      double cd, sd;
      if (rt::ik6r::deflated_problem(sv, best, cd, sd)) out.push_back(best.M);
    }
    return out;
  };
  auto run = [matrices](const char* what, auto stage) {
    benchmark::RegisterBenchmark(("ik/eigen_stage/" + std::string(R::name) + "/" + what).c_str(),
                                 [matrices, stage](benchmark::State& s) {
                                   const std::vector<Matrix16> ms = matrices();
                                   std::size_t i = 0;
                                   double reals = 0, calls = 0;
                                   for (auto _ : s) {
                                     reals += stage(ms[i]);
                                     calls += 1;
                                     i = (i + 1) % ms.size();
                                   }
                                   char label[40];
                                   std::snprintf(label, sizeof label, "real=%.2f",
                                                 calls > 0 ? reals / calls : 0.0);
                                   s.SetLabel(label);
                                 })
        ->Unit(benchmark::kMicrosecond);
  };
  using rt::ik6r::is_real;  // what the solver counts as real
  run("kinegen_eigenvalues", [](const Matrix16& A) {
    const rt::ik6r::RealEigen<16> es(A);
    int n = 0;
    for (int k = 0; k < 16; ++k) n += is_real(es.wr[k], es.wi[k]);
    return n;
  });
  run("kinegen_eigenpairs", [](const Matrix16& A) {
    int n = 0;
    rt::ik6r::real_eigenpairs<16>(A, [&](double, const double* x) {
      benchmark::DoNotOptimize(x[0]);
      ++n;
    });
    return n;
  });
  run("eigen_eigenvalues", [](const Matrix16& A) {
    const Eigen::EigenSolver<Matrix16> es(A, false);
    int n = 0;
    for (int k = 0; k < 16; ++k)
      n += is_real(es.eigenvalues()(k).real(), es.eigenvalues()(k).imag());
    return n;
  });
}

}  // namespace

int main(int argc, char** argv) {
  int trials = 10000;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--trials=", 9) == 0) {
      trials = std::atoi(argv[i] + 9);
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (trials > 0) {
    std::printf(
        "%d trials per robot. Residuals by the generated FK at the returned q; 'outside' = "
        "within 1e-6 but outside the joint limits.\n\n",
        trials);
    std::printf(
        "| robot     | solver                     | < 1e-10  | < 1e-6   | outside | iterations "
        "| restarts | us/solve |\n");
    std::printf(
        "|-----------|----------------------------|---------:|---------:|--------:|-----------:"
        "|---------:|---------:|\n");
    table<Ur5>(trials);
    table<Puma560>(trials);
    table<Rx90>(trials);
    table<Stanford>(trials);
    table<Iiwa7>(trials);
    table<General6r>(trials);
    std::printf("\n");
    std::fflush(stdout);
  }
  register_robot<Ur5>();
  register_robot<Puma560>();
  register_robot<Rx90>();
  register_robot<Stanford>();
  register_robot<Iiwa7>();
  register_robot<Jaco6>();
  register_robot<General6r>();
  namespace puma = kinegen::robots::puma560;
  namespace ur5 = kinegen::robots::ur5;
  namespace rx90 = kinegen::robots::rx90;
  register_analytic<Puma560>(
      [](const double* T, double* q) { return puma::inverse(T, puma::Params{}, q); });
  register_analytic<Ur5>(
      [](const double* T, double* q) { return ur5::inverse(T, ur5::Params{}, q); });
  register_analytic<Rx90>(
      [](const double* T, double* q) { return rx90::inverse(T, rx90::Params{}, q); });
  namespace iiwa = kinegen::robots::iiwa7;
  register_analytic_free<Iiwa7>(iiwa::ik_free_joints[0],
                                [](const double* T, const double* f, double* q) {
                                  return iiwa::inverse(T, f, iiwa::Params{}, q);
                                });
  register_sweep_free<Iiwa7>(iiwa::ik_free_joints[0], 32, iiwa::max_ik_solutions,
                             [](const double* T, const double* f, double* q) {
                               return iiwa::inverse(T, f, iiwa::Params{}, q);
                             });
  // Kinova's JACO (robots/jaco6.yaml, no closed form): the generated inverse() on the equations
  // the generator emitted, and the same solver, arm and targets with the equations built in double.
  namespace jaco = kinegen::robots::jaco6;
  register_analytic<Jaco6>(
      [](const double* T, double* q) { return jaco::inverse(T, jaco::Params{}, q); });
  register_analytic<Jaco6RuntimeEquations>(&Jaco6RuntimeEquations::inverse);
  register_analytic<General6r>(&General6r::inverse);
  register_eigen_stage<General6r>();
  register_eigen_stage<Jaco6RuntimeEquations>();
  int bargc = static_cast<int>(rest.size());
  benchmark::Initialize(&bargc, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
