#include "timejerk/plan/trajectory.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

#include <cmath>

namespace timejerk {

Trajectory::Trajectory(const Task& task, const Eigen::Ref<const Eigen::VectorXd>& dt)
    : task_(std::make_shared<const Task>(task)),
      spline_(task.waypoints(), dt, task.settings().degree, task.rest(),
              task.boundary()) {}

TrajectorySamples Trajectory::sample(double rate) const {
  require_positive(rate, "rate");
  const double T = duration();
  const double count = std::floor(T * rate);
  if (count > 1e8) argument_error("rate", "", "gives more than 1e8 samples: ", rate, " Hz over ", T,
                                  " s");
  // k / rate for k = 0..K, then T itself, unless the last grid point is T up to rounding
  // (within 1e-6 of a period): then it becomes T, so no near-duplicate end sample appears.
  // With K = 0 the grid point is t = 0 itself, which stays (T is appended).
  const auto K = static_cast<Eigen::Index>(count);
  const bool end_on_grid = K > 0 && T - static_cast<double>(K) / rate < 1e-6 / rate;
  Eigen::VectorXd t(K + (end_on_grid ? 1 : 2));
  for (Eigen::Index k = 0; k <= K; ++k) t[k] = std::min(static_cast<double>(k) / rate, T);
  t[t.size() - 1] = T;
  return TrajectorySamples{t, spline_.evaluate(t, 0), spline_.evaluate(t, 1),
                           spline_.evaluate(t, 2), spline_.evaluate(t, 3)};
}

}  // namespace timejerk
