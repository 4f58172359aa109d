// Batch benchmarks on a 8-lane AVX-512 double batch with libmvec sin/cos. This translation unit is
// compiled with -mavx512f; main() calls register_mvec_avx512() only on a CPU that has AVX-512F.
#include "batch_bench.hpp"
#include "simd_batch.hpp"

namespace kinegen::bench {

namespace {
template <class Robot>
struct Register {
  void operator()() const { register_batch<Robot, simd::Batch<8>, 8>("mvec_avx512_double_x8"); }
};
}  // namespace

void register_mvec_avx512() { for_each_robot<Register>(); }

}  // namespace kinegen::bench
