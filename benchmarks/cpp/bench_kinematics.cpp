// bench_kinematics: microseconds per kinematics call in C++, printed as tab-separated lines
// "name<TAB>median_us<TAB>best_us" (benchmarks/bench_kinematics.py runs it and makes the table).
//
// Each operation runs over 1024 precomputed random inputs per batch; a batch is repeated 21
// times and the median and best batch are reported per call. Results feed a volatile sink so
// the work cannot be optimised away.
#include "timejerk/kinematics/robot.hpp"
#include "timejerk/kinematics/ur_kinematics.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace {

volatile double sink = 0.0;

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

// Median and best microseconds per call of f(i) for i in [0, n).
void bench(const std::string& name, int n, const std::function<double(int)>& f) {
  constexpr int repeats = 21;
  std::vector<double> per_call;
  for (int r = 0; r < repeats; ++r) {
    double acc = 0.0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) acc += f(i);
    const auto stop = std::chrono::steady_clock::now();
    sink = sink + acc;
    per_call.push_back(std::chrono::duration<double, std::micro>(stop - start).count() / n);
  }
  std::sort(per_call.begin(), per_call.end());
  std::printf("%s\t%.4f\t%.4f\n", name.c_str(), per_call[repeats / 2], per_call.front());
}

}  // namespace

int main() {
  using namespace timejerk;
  const Robot ur10 = Robot::ur10();
  const Robot urdf =
      Robot::from_urdf(std::string(TIMEJERK_SOURCE_DIR) + "/third_party/ur10/ur10.urdf",
                       "base_link", "tool0");
  const UrParameters params = UrParameters::ur10();

  constexpr int n = 1024;
  std::mt19937_64 rng(2024);
  std::vector<Vector6d> qs(n), seeds(n);
  std::vector<Eigen::VectorXd> qx(n), seedx(n);
  std::vector<Eigen::Matrix4d> poses(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 6; ++j) {
      qs[i][j] = uniform(rng, -M_PI, M_PI);
      seeds[i][j] = qs[i][j] + uniform(rng, -0.05, 0.05);
    }
    qx[i] = qs[i];
    seedx[i] = seeds[i];
    poses[i] = ur_fk(params, qs[i]);
  }

  bench("ur_fk (closed form, no checks)", n, [&](int i) { return ur_fk(params, qs[i])(0, 3); });
  bench("Robot.fk (UR10 built-in)", n, [&](int i) { return ur10.fk(qx[i])(0, 3); });
  bench("Robot.jacobian (UR10 built-in)", n, [&](int i) { return ur10.jacobian(qx[i])(0, 0); });
  bench("ur_ik (all solutions, no checks)", n, [&](int i) {
    return static_cast<double>(ur_ik(params, poses[i]).count);
  });
  bench("Robot.ik(pose) (all solutions)", n,
        [&](int i) { return ur10.ik(poses[i])(0, 0); });
  bench("Robot.ik(pose, seed) (analytic)", n,
        [&](int i) { return ur10.ik(poses[i], seedx[i])[0]; });
  bench("Robot.fk (URDF, KDL)", n, [&](int i) { return urdf.fk(qx[i])(0, 3); });
  bench("Robot.jacobian (URDF, KDL)", n, [&](int i) { return urdf.jacobian(qx[i])(0, 0); });
  bench("Robot.ik(pose, seed) (URDF, KDL LMA)", 64,
        [&](int i) { return urdf.ik(poses[i], seedx[i])[0]; });
  return 0;
}
