// Generated UR5 kinematics checked against kinegen's numeric reference at a few configurations.
#include <cmath>
#include <cstdio>
#include <kinegen/robots/ur5.hpp>
#include <kinegen/robots/ur5_spec.hpp>
#include <kinegen/runtime/eigen.hpp>
#include <kinegen/runtime/measures.hpp>
#include <kinegen/runtime/reference.hpp>

namespace k = kinegen::robots::ur5;
namespace rt = kinegen::runtime;

int main() {
  const double qs[3][6] = {{0.1, -1.2, 0.7, 0.3, -0.5, 2.0},
                           {1.0, 0.2, -2.1, 1.4, 0.9, -0.3},
                           {-2.5, 1.1, 0.4, -0.8, 2.2, 0.6}};
  double worst = 0;
  for (const auto& q : qs) {
    double T[16], J[36];
    k::forward(q, k::Params{}, T);
    k::jacobian(q, k::Params{}, J);
    const double det = k::det_jacobian(q, k::Params{});
    worst = std::fmax(worst,
                      (rt::as_matrix4(T) - rt::forward(k::spec::table, q)).cwiseAbs().maxCoeff());
    worst = std::fmax(
        worst,
        (rt::as_jacobian(J, k::dof) - rt::jacobian(k::spec::table, q)).cwiseAbs().maxCoeff());
    worst = std::fmax(worst, std::fabs(det - rt::determinant(rt::jacobian(k::spec::table, q))));
  }
  std::printf("consumer: ur5 generated vs reference, worst error %.3g\n", worst);
  return worst < 1e-12 ? 0 : 1;
}
