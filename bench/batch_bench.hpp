// Batch benchmarks: the generated functions instantiated on a batch scalar S holding `Lanes`
// configurations, one call evaluating all of them. Each benchmark reports its time per call and
// a `lanes` counter; per-configuration figures are time / lanes (bench/run_eval.py divides).
#pragma once

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "bench_robots.hpp"

namespace kinegen::bench {

// The configurations of Robot regrouped into kConfigs / Lanes batches of dof S values.
template <class Robot, class S, int Lanes>
std::vector<S> batch_configurations() {
  const std::vector<double>& q = Robot::configs();
  const int n = Robot::dof, batches = kConfigs / Lanes;
  std::vector<S> out(static_cast<size_t>(batches * n));
  for (int b = 0; b < batches; ++b)
    for (int i = 0; i < n; ++i) {
      S v;
      for (int l = 0; l < Lanes; ++l) v[l] = q[static_cast<size_t>((b * Lanes + l) * n + i)];
      out[static_cast<size_t>(b * n + i)] = v;
    }
  return out;
}

template <class Robot, int Lanes>
struct BatchDims {
  static constexpr int n = Robot::dof, batches = kConfigs / Lanes;
  static_assert((batches & (batches - 1)) == 0, "batch count must be a power of two");
};

template <class Robot, class S, int Lanes>
void register_batch(const std::string& type) {
  // A type, not constexpr locals: Clang 14 wants constexpr locals captured by the lambdas below.
  using D = BatchDims<Robot, Lanes>;
  const std::string base = std::string(Robot::name) + "/batch/" + type + "/";
  auto finish = [](benchmark::State& state) {
    state.counters["lanes"] = Lanes;
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * Lanes);
  };
  benchmark::RegisterBenchmark((base + "forward_and_jacobian").c_str(),
                               [finish](benchmark::State& state) {
                                 const std::vector<S> qs = batch_configurations<Robot, S, Lanes>();
                                 const typename Robot::Params p{};
                                 S T[16], J[6 * D::n];
                                 unsigned k = 0;
                                 for (auto _ : state) {
                                   const S* q = &qs[(k++ & (D::batches - 1)) * D::n];
                                   Robot::forward_and_jacobian(q, p, T, J);
                                   benchmark::DoNotOptimize(T);
                                   benchmark::DoNotOptimize(J);
                                   benchmark::ClobberMemory();
                                 }
                                 finish(state);
                               });
  benchmark::RegisterBenchmark((base + "forward").c_str(), [finish](benchmark::State& state) {
    const std::vector<S> qs = batch_configurations<Robot, S, Lanes>();
    const typename Robot::Params p{};
    S T[16];
    unsigned k = 0;
    for (auto _ : state) {
      const S* q = &qs[(k++ & (D::batches - 1)) * D::n];
      Robot::forward(q, p, T);
      benchmark::DoNotOptimize(T);
      benchmark::ClobberMemory();
    }
    finish(state);
  });
  if constexpr (Robot::square) {
    benchmark::RegisterBenchmark(
        (base + "det_jacobian").c_str(), [finish](benchmark::State& state) {
          const std::vector<S> qs = batch_configurations<Robot, S, Lanes>();
          const typename Robot::Params p{};
          unsigned k = 0;
          for (auto _ : state) {
            const S* q = &qs[(k++ & (D::batches - 1)) * D::n];
            S d = Robot::det_jacobian(q, p);
            benchmark::DoNotOptimize(d);
          }
          finish(state);
        });
  }
  benchmark::RegisterBenchmark((base + "sincos_floor").c_str(), [finish](benchmark::State& state) {
    const std::vector<S> qs = batch_configurations<Robot, S, Lanes>();
    S out[2 * D::n];
    unsigned k = 0;
    for (auto _ : state) {
      const S* q = &qs[(k++ & (D::batches - 1)) * D::n];
      using std::cos;
      using std::sin;
      for (int i = 0; i < D::n; ++i) {
        out[2 * i] = sin(q[i]);
        out[2 * i + 1] = cos(q[i]);
      }
      benchmark::DoNotOptimize(out);
      benchmark::ClobberMemory();
    }
    finish(state);
  });
}

}  // namespace kinegen::bench
