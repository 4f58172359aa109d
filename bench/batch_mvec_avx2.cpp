// Batch benchmarks on a 4-lane AVX2 double batch with libmvec sin/cos. This translation unit is
// compiled with -mavx2 -mfma; main() calls register_mvec_avx2() only on a CPU that has both.
#include "batch_bench.hpp"
#include "simd_batch.hpp"

namespace kinegen::bench {

namespace {
template <class Robot>
struct Register {
  void operator()() const { register_batch<Robot, simd::Batch<4>, 4>("mvec_avx2_double_x4"); }
};
}  // namespace

void register_mvec_avx2() { for_each_robot<Register>(); }

}  // namespace kinegen::bench
