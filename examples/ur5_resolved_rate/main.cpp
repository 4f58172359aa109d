// A UR5 tool moving along a straight line that passes within 0.01 rad of the wrist singularity
// (q5 = 0, joints 4 and 6 aligned), with kinegen's resolved-rate controller: it slows down as
// sigma_min drops, keeps every joint under 1 rad/s, and stays on the line. The same line under a
// plain pseudo-inverse controller is run for comparison.
//
// Exits non-zero unless the run did what it claims (it is also a ctest).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <kinegen/robots/ur5.hpp>
#include <kinegen/robots/ur5_spec.hpp>
#include <kinegen/runtime/ik.hpp>
#include <kinegen/runtime/resolved_rate.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace {

namespace r = kinegen::robots::ur5;
namespace rt = kinegen::runtime;

// The generated adapter binds the robot (at the spec's parameters) for the runtime's solvers.
using Ur5 = r::spec::Robot;
constexpr int kWrist = 3;  // index of s5 in singular_factors()

struct Summary {
  bool done = false;
  double duration = 0.0;       // s
  double peak_rate = 0.0;      // rad/s, over all joints and cycles
  double max_deviation = 0.0;  // m, tool from the line
  double min_speed_fraction = 1.0;
  double closest_wrist = 1.0;  // smallest |s5| / scale seen
  std::string_view nearest_at_closest;
  double sigma_at_closest = 0.0;
  double final_position_error = 0.0, final_orientation_error = 0.0;
};

Summary run(const std::vector<double>& q0, const Eigen::Matrix4d& target,
            const rt::ResolvedRateOptions& options, bool print) {
  rt::ResolvedRateController<Ur5> controller(Ur5{}, options);
  std::vector<double> q = q0, qdot(q0.size());
  controller.start(q.data(), target);
  Summary s;
  const int every = static_cast<int>(0.2 / options.dt);
  double closest = 1e300;
  if (print) {
    std::printf("%6s %6s %7s %9s %-26s %9s %10s %9s\n", "t [s]", "s", "speed", "sigma_min",
                "nearest factor", "|f|/scale", "max|qd|", "off line");
  }
  int cycle = 0;
  for (; cycle < 200000 && !controller.done(); ++cycle) {
    const rt::ResolvedRateStep st = controller.step(q.data(), qdot.data());
    double peak = 0.0;
    for (double v : qdot) peak = std::max(peak, std::abs(v));
    s.peak_rate = std::max(s.peak_rate, peak);
    s.max_deviation = std::max(s.max_deviation, st.line_deviation);
    // While on the way: not the last, partial cycle onto the end, nor the settling after it.
    if (st.s < 1.0) s.min_speed_fraction = std::min(s.min_speed_fraction, st.speed_fraction);
    double f[Ur5::num_singular_factors];
    controller.monitor().normalised_factors(q.data(), f);
    s.closest_wrist = std::min(s.closest_wrist, std::abs(f[kWrist]));
    if (st.nearest.nearest_distance < closest) {
      closest = st.nearest.nearest_distance;
      s.nearest_at_closest = st.nearest.nearest_name;
      s.sigma_at_closest = st.sigma_min;
    }
    if (print && cycle % every == 0) {
      std::printf("%6.2f %6.3f %6.1f%% %9.5f %-26s %9.2e %6.3f r/s %6.3f mm\n", cycle * options.dt,
                  st.s, 100.0 * st.speed_fraction, st.sigma_min,
                  std::string(st.nearest.nearest_name).c_str(), st.nearest.nearest_distance, peak,
                  1e3 * st.line_deviation);
    }
  }
  s.done = controller.done();
  s.duration = cycle * options.dt;
  Eigen::Matrix4d t;
  Ur5{}.forward(q.data(), t.data());
  const rt::Twist e = rt::pose_error(target, t);
  s.final_position_error = e.head<3>().norm();
  s.final_orientation_error = e.tail<3>().norm();
  return s;
}

bool check(bool ok, const char* what) {
  std::printf("  [%s] %s\n", ok ? "ok" : "FAILED", what);
  return ok;
}

}  // namespace

int main() {
  // The UR5's zero configuration is wrist-singular with the tool axis along -y. Tilting that
  // orientation by eps about x keeps the tool axis eps away from every direction the shoulder
  // axis takes, so |s5| >= sin(eps) along any path with it: held fixed while the tool crosses
  // from one side of the base to the other (q1 through 0), the wrist passes within eps.
  const double eps = 0.01;
  const std::vector<double> zero(6, 0.0);
  Eigen::Matrix4d home;
  Ur5{}.forward(zero.data(), home.data());
  const Eigen::Matrix3d orientation =
      Eigen::AngleAxisd(eps, Eigen::Vector3d::UnitX()).toRotationMatrix() * home.block<3, 3>(0, 0);
  const std::vector<double> guess_a{-0.4, -1.3, 1.6, -1.9, 0.4, 0.0};
  const std::vector<double> guess_b{0.4, -1.3, 1.6, -1.9, -0.4, 0.0};
  Eigen::Matrix4d a, b;
  Ur5{}.forward(guess_a.data(), a.data());
  Ur5{}.forward(guess_b.data(), b.data());
  a.block<3, 3>(0, 0) = orientation;
  b.block<3, 3>(0, 0) = orientation;

  const rt::IkSolver<Ur5> ik;
  const rt::IkResult start = ik.solve(a, guess_a.data());
  if (!start.reached()) {
    std::printf("no IK solution for the start pose\n");
    return 1;
  }
  const Eigen::Vector3d pa = a.block<3, 1>(0, 3), pb = b.block<3, 1>(0, 3);
  std::printf(
      "UR5 line from (%.3f, %.3f, %.3f) to (%.3f, %.3f, %.3f) m, %.3f m long, tool\n"
      "orientation held %.2f rad from the wrist singularity; start q5 = %.3f rad.\n\n",
      pa.x(), pa.y(), pa.z(), pb.x(), pb.y(), pb.z(), (pb - pa).norm(), eps, start.q[4]);

  rt::ResolvedRateOptions options;
  options.linear_speed = 0.5;        // m/s
  options.max_joint_speed = 1.0;     // rad/s
  options.orientation_weight = 0.3;  // m/rad: hold the line, let orientation give near q5 = 0
  std::printf(
      "kinegen resolved rate (DLS from sigma_min, slows below sigma_min %.2f, joints <= "
      "%.1f rad/s):\n",
      options.slow_sigma, options.max_joint_speed);
  const Summary k = run(start.q, b, options, /*print=*/true);

  rt::ResolvedRateOptions plain = options;  // undamped pseudo-inverse, constant speed, no cap
  plain.damping.max_damping = 0.0;
  plain.min_speed_fraction = 1.0;
  plain.max_joint_speed = 1e9;
  const Summary p = run(start.q, b, plain, /*print=*/false);

  std::printf("\n%-34s %10s %12s %12s %12s\n", "", "time [s]", "peak |qd|", "off line",
              "closest |s5|");
  std::printf("%-34s %10.2f %8.3f r/s %9.3f mm %12.2e\n", "kinegen (damped, slowed, capped)",
              k.duration, k.peak_rate, 1e3 * k.max_deviation, k.closest_wrist);
  std::printf("%-34s %10.2f %8.3f r/s %9.3f mm %12.2e\n", "plain pseudo-inverse", p.duration,
              p.peak_rate, 1e3 * p.max_deviation, p.closest_wrist);
  std::printf(
      "slowest: %.1f%% of the nominal speed; nearest singularity at the closest point: "
      "%s (sigma_min %.1e)\n\n",
      100.0 * k.min_speed_fraction, std::string(k.nearest_at_closest).c_str(), k.sigma_at_closest);

  bool ok = true;
  ok &= check(k.done && k.final_position_error < 1e-5 && k.final_orientation_error < 1e-4,
              "reached the end of the line");
  ok &= check(k.peak_rate <= options.max_joint_speed * (1 + 1e-12),
              "every joint stayed within 1 rad/s");
  ok &= check(k.closest_wrist < 0.01 && k.nearest_at_closest == "s5",
              "passed within 0.01 of the wrist singularity (s5), and the monitor named it");
  ok &= check(k.min_speed_fraction < 0.2, "slowed down near the singularity");
  ok &= check(k.max_deviation < 1e-3, "stayed within 1 mm of the straight line");
  ok &= check(p.peak_rate > 10.0 * options.max_joint_speed,
              "the plain pseudo-inverse needed over 10 rad/s on the same line");
  std::printf("%s\n", ok ? "ur5_resolved_rate: all checks passed" : "ur5_resolved_rate: FAILED");
  return ok ? 0 : 1;
}
