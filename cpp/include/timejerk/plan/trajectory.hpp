// Trajectory: the joint trajectory of a planned Task, the JointSpline through its waypoints at
// the interval lengths dt, and its dense sampling (check.hpp checks it before export).
#pragma once

#include "timejerk/objective/objective.hpp"
#include "timejerk/spline/spline.hpp"
#include "timejerk/task/task.hpp"

#include <Eigen/Core>

#include <memory>

namespace timejerk {

/// Samples at a fixed rate: t (m,) [s] and q, q', q'', q''' (m, n) [rad, rad/s, rad/s^2, rad/s^3].
struct TrajectorySamples {
  Eigen::VectorXd t;
  Eigen::MatrixXd q, qd, qdd, qddd;
};

class Trajectory {
 public:
  /// The spline of `task`'s waypoints at `dt` (N,) [s] (finite, > 0) with the task's degree.
  Trajectory(const Task& task, const Eigen::Ref<const Eigen::VectorXd>& dt);

  const Task& task() const { return *task_; }
  const JointSpline& spline() const { return spline_; }
  const Eigen::VectorXd& dt() const { return spline_.dt(); }
  /// (N+1,) the waypoint times [s].
  Eigen::VectorXd times() const { return spline_.times(); }
  double duration() const { return spline_.duration(); }
  int degree() const { return spline_.degree(); }

  /// Samples at t = 0, 1/rate, 2/rate, ... and at the duration itself (the last sample is the
  /// end at rest, even when the duration is not a multiple of the period). rate > 0 [Hz].
  TrajectorySamples sample(double rate) const;

 private:
  std::shared_ptr<const Task> task_;
  JointSpline spline_;
};

}  // namespace timejerk
