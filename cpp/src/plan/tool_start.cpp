#include "tool_start.hpp"

#include "timejerk/common/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace timejerk::detail {
namespace {

// Each interval's own ratio and the uniform scale onto every limit at `dt`.
struct Ratios {
  Eigen::VectorXd rho;  // (N,) largest (peak / limit)^(1/d) of each interval
  double scale = 0.0;   // the uniform factor that puts the largest on its limit
  bool ok = false;
};

Ratios ratios(const TimeJerkObjective& objective, const ToolSpeedConstraint& tool,
              const Eigen::VectorXd& dt) {
  Ratios out;
  const int N = objective.dimension(), n = objective.dof();
  LimitConstraintOptions options;
  options.fraction = 1.0;  // values only (rows at their limit get a gradient: unused)
  options.per_joint = false;
  Evaluation e;
  LimitConstraints joint_rows, tool_rows;
  try {
    objective.limit_constraints(dt, options, e, joint_rows);
    tool.evaluate(objective, dt, 1.0, tool_rows);
  } catch (const Error&) {  // a spline the double precision cannot hold
    return out;
  }
  out.rho.setZero(N);
  const int Q = objective.limited_quantities();
  for (int q = 0; q < Q; ++q)
    for (int j = 0; j < N; ++j) {
      const double r = std::max(1.0 + joint_rows.value[static_cast<Eigen::Index>(q) * N + j], 0.0);
      out.rho[j] = std::max(out.rho[j], q == 0 ? r : q == 1 ? std::sqrt(r) : std::cbrt(r));
    }
  // The tool rows: N speed rows, the bands' lower rows, then N acceleration rows.
  int band_rows = 0;
  for (const ProcessBand& b : tool.bands()) band_rows += b.last - b.first + 1;
  for (int j = 0; j < N; ++j) out.rho[j] = std::max(out.rho[j], 1.0 + tool_rows.value[j]);
  if (std::isfinite(tool.tool_acceleration_max()))
    for (int j = 0; j < N; ++j)
      out.rho[j] = std::max(out.rho[j], std::sqrt(std::max(1.0 + tool_rows.value[N + band_rows + j], 0.0)));
  // the certified maxima set the uniform scale (the rows are sampled, the certificate leaves
  // them their margins)
  double s = out.rho.maxCoeff();
  for (int p = 0; p < n; ++p) {
    s = std::max(s, e.max_velocity[p] / objective.vmax()[p]);
    s = std::max(s, std::sqrt(e.max_acceleration[p] / objective.amax()[p]));
    if (objective.jmax()) s = std::max(s, std::cbrt(e.max_jerk[p] / (*objective.jmax())[p]));
  }
  out.scale = s * (1.0 + 1e-5);
  out.ok = std::isfinite(out.scale) && out.scale > 0.0;
  return out;
}

}  // namespace

Eigen::VectorXd tool_start(const TimeJerkObjective& objective, const ToolSpeedConstraint& tool,
                           Eigen::VectorXd dt, int iterations) {
  const int N = objective.dimension();
  std::vector<char> banded(N, 0);
  for (const ProcessBand& b : tool.bands())
    for (int j = b.first; j <= b.last; ++j) banded[j] = 1;
  Ratios r = ratios(objective, tool, dt);
  if (!r.ok) return dt;
  Eigen::VectorXd best = dt * r.scale;
  double best_time = best.sum();
  constexpr double kClampLo = 0.8, smoothing = 0.5;
  Eigen::VectorXd step(N), smooth(N);
  for (int it = 0; it < iterations; ++it) {
    for (int j = 0; j < N; ++j)
      step[j] = banded[j] ? 0.0 : std::log(std::clamp(r.rho[j] / r.scale, kClampLo, 1.0 / kClampLo));
    for (int j = 0; j < N; ++j) {
      const double l = step[std::max(j - 1, 0)], h = step[std::min(j + 1, N - 1)];
      smooth[j] = std::exp(smoothing * 0.5 * (l + h) + (1.0 - smoothing) * step[j]);
    }
    dt = (dt * r.scale).cwiseProduct(smooth);
    r = ratios(objective, tool, dt);
    if (!r.ok) break;
    const double T = r.scale * dt.sum();
    if (T < best_time) best_time = T, best = dt * r.scale;
  }
  return best;
}

}  // namespace timejerk::detail
