// A planning task: a robot, a Cartesian path, the time scale that samples it, the joint limits
// and the fitness weights; it solves and caches the joint waypoints. Or a joint-space task:
// given joint waypoints, without a Cartesian path (and optionally without a robot).
//
// Data flow: path + time scale s(t) -> poses at s(t_i), t_i = i T_uniform / N -> joint
// waypoints by IK with branch continuity (each waypoint is the IK solution closest to the
// previous one, the first the one closest to initial_configuration) -> TimeJerkObjective.
// A joint-space task starts at the waypoints.
#pragma once

#include "timejerk/objective/objective.hpp"
#include "timejerk/objective/tool_speed_constraint.hpp"
#include "timejerk/objective/torque_constraint.hpp"
#include "timejerk/path/path.hpp"
#include "timejerk/kinematics/robot.hpp"
#include "timejerk/path/moving_scurve.hpp"
#include "timejerk/path/scurve.hpp"
#include "timejerk/task/knot_layout.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace timejerk {

/// The largest TaskSettings::intervals (N).
inline constexpr int kMaxIntervals = 100000;
/// Default max_joint_step of a joint-space task [rad] (Task.from_joint_path, retime and
/// load_joint_path): a guard against a branch flip in the joint path, not an IK branch check.
inline constexpr double kJointPathMaxJointStep = 1.5707963267948966;  // pi / 2
/// Consecutive joint-space waypoints within this of each other (every joint) are one [rad].
inline constexpr double kDuplicateTolerance = 1e-12;
/// Up to this many corners, time alone at rest corners lays the knots out by rest_layout (each
/// stretch timed alone, ~200 knots per stretch); above, by stretch_layout (a dense path's corner
/// at every waypoint would need ~200 knots per waypoint), and the corner rounds at path
/// tolerance > 0 (plan/corner_rounding.hpp) plan the stop-at-every-corner layout only when
/// nothing flowing holds the tolerance.
inline constexpr int kRestLayoutCorners = 20;

/// The corners of a joint path with automatic knots that the trajectory passes without
/// stopping, plain data (optimize()'s corner rounds choose them; Task::with_corners takes them).
struct CornerChoice {
  /// Waypoint indices (into the merged input waypoints, strictly increasing) of the corners
  /// passed without stopping; every other corner rests.
  std::vector<int> flowing;
  /// (M,) [rad], or empty: knots at offset[i] (> 0) from flowing corner i on both neighbouring
  /// segments confine the curve near it (where less than a third of the gap to the next knot);
  /// 0: none.
  std::vector<double> offset;
};

/// The rows of `waypoints` (M, n) [rad] that remain when consecutive duplicates are merged: row
/// 0, then every row with some joint more than `tolerance` [rad] (>= 0) from the last row kept
/// (a stream holding still is one waypoint). The one rule for joint paths: Task::from_joint_path
/// and the Python readers (timejerk.io.joint_path.clean_joint_path) both apply it.
std::vector<Eigen::Index> distinct_waypoints(const Eigen::Ref<const Eigen::MatrixXd>& waypoints,
                                             double tolerance = kDuplicateTolerance);

/// The settings of a Task, plain data. Limits take one entry (broadcast to every joint) or one
/// per joint.
struct TaskSettings {
  int intervals = 100;                    ///< N, the number of time intervals (N + 1 waypoints)
  double duration = 20.0;                 ///< T_uniform, duration of the S-curve time scale [s]
  double accel_fraction = 0.25;           ///< acceleration phase / duration of the S-curve [-]
  double jerk_fraction = 1.0 / 3.0;       ///< jerk phase / acceleration phase [-]
  Eigen::VectorXd vmax = Eigen::VectorXd::Constant(1, 1.0);  ///< joint velocity limit [rad/s]
  Eigen::VectorXd amax = Eigen::VectorXd::Constant(1, 2.0);  ///< joint acceleration limit [rad/s^2]
  std::optional<Eigen::VectorXd> jmax;    ///< optional joint jerk limit [rad/s^3]
  double a = 0.9;                         ///< weight of the total time T in the fitness [1/s]
  double b = 0.1;                         ///< weight of the jerk measure J in the fitness [s^3/rad]
  /// degree of the joint splines, 3, 5 or 7. Degree 3 starts and ends at rest in velocity
  /// only: its acceleration steps from 0 at both ends (unbounded jerk there; the controller
  /// certificate reports it against jmax).
  int degree = 7;
  double max_joint_step = 0.25;           ///< largest joint change between neighbouring waypoints [rad]
  /// optional (n, 2) lower and upper position limits [rad] beside the robot's (e.g. MoveIt's
  /// joint_limits.yaml): the tighter of both applies, to the waypoints and to the trajectory's
  /// check; +-inf entries: no limit from this source.
  std::optional<Eigen::MatrixX2d> position_limits;
  /// Optional joint torque limit [N m] (one entry or one per joint; an empty vector: the
  /// robot's published effort limits). Needs a robot. Planned at torque_samples points per
  /// interval (torque_constraint.hpp); check_trajectory certifies the result over continuous
  /// time (torque_bound.hpp).
  std::optional<Eigen::VectorXd> torque_max;
  DynamicsSettings dynamics;  ///< gravity, payload and friction of the torque limits
  int torque_samples = 16;    ///< samples per interval of the torque constraint, in [2, 1000]
  /// Optional Cartesian tolerance (beyond the paper, which fixes N): the largest certified
  /// distance [m] of the executed tool path FK(q(t)) from the path (cartesian_deviation.hpp).
  /// With one, optimize() picks the smallest N that meets it, unless intervals_fixed.
  std::optional<double> tolerance;
  /// Optional orientation tolerance [rad]: the same for the rotation angle from the path's
  /// orientation at the closest point.
  std::optional<double> orientation_tolerance;
  /// `intervals` is the user's (an override): a tolerance is then certified and reported, not
  /// used to choose N.
  bool intervals_fixed = false;
  /// Optional tool (flange) speed limit [m/s] (beyond the paper): constraint rows of the
  /// planners at tool_samples points per interval (tool_speed_constraint.hpp), certified over
  /// continuous time by check(). Needs a robot.
  std::optional<double> tool_speed_max;
  int tool_samples = 16;  ///< samples per interval of the tool-speed rows, in [2, 1000]
  /// Optional tool (flange) acceleration limit |p''| [m/s^2] (beyond the paper): rows of the
  /// planners beside the tool-speed rows (same samples), certified over continuous time by
  /// check() (tool_bounds.hpp). Needs a robot.
  std::optional<double> tool_acceleration_max;
  /// The joint state at the start and at the end (beyond the paper, which starts and ends at
  /// rest): (n,) each, or empty for zero. Velocities [rad/s] for every degree, accelerations
  /// [rad/s^2] for degrees 5 and 7, jerks [rad/s^3] for degree 7 only (a lower degree cannot fix
  /// them: ArgumentError when nonzero).
  Eigen::VectorXd start_velocity, start_acceleration, start_jerk;
  Eigen::VectorXd end_velocity, end_acceleration, end_jerk;
  /// The start's higher derivatives (beyond the paper; a splice's full running state): (m, n)
  /// row-major, d^(m+1) q .. d^(2m) q at t_0 [rad/s^r] for degree k = 2m+1 (k = 7: 4th to 6th,
  /// k = 5: 3rd and 4th, k = 3: the acceleration), or empty. With it the trajectory starts with
  /// all of q .. q^(k-1) and knots 1..m are free knots (SplineBoundary::start_higher): their
  /// waypoint rows are a first guess, not interpolated.
  RowMatrixXd start_higher;
  /// A joint-space task: the bound [rad] (finite, >= 0) on the certified distance of the
  /// trajectory from the polyline of the user's waypoints (check_trajectory reports it;
  /// kDefaultPathTolerance for knots automatic), or nullopt: none. Not a setting of a
  /// Cartesian task.
  std::optional<double> path_tolerance;
};

/// The motion along a Cartesian path that a joint end state implies (beyond the paper): the
/// tool's velocity J(q) q' split into its part along the path's tangent and the rest.
struct PathMotion {
  double speed = 0.0;         ///< s' [m/s]: the tool's velocity along the path's tangent
  double acceleration = 0.0;  ///< s'' [m/s^2]: its acceleration along the tangent
  double across = 0.0;        ///< |tool velocity - s' tangent| [m/s]
  double turn_across = 0.0;   ///< |angular velocity - s' (the path's turn per metre)| [rad/s]
  /// |tool acceleration - s'' tangent - s'^2 (the path's curvature vector)| [m/s^2]: the
  /// acceleration that leaves the path (J q'' + dJ/dt q' minus what following it needs)
  double acceleration_across = 0.0;
  double tool_acceleration = 0.0;  ///< |J q'' + dJ/dt q'| [m/s^2]
};

/// A start or end state of a Cartesian task whose tool motion leaves the path faster than
/// this [m/s] (beyond kAcrossPathRelative of its speed along it) is refused
/// (BoundaryStateError, "path deviation"): no trajectory can start or end on the path with it.
inline constexpr double kAcrossPathSpeed = 1e-3;
/// The same, relative to the tool's speed along the path [-].
inline constexpr double kAcrossPathRelative = 0.02;
/// The margin [-] on the tool's capacity to turn an acceleration across the path
/// (least_across_deviation): its Jacobian bounds are taken at the state, and over the turn's
/// few milliseconds the arm moves by a few per cent of them.
inline constexpr double kAcrossCapacityMargin = 1.05;

/// The least distance [m] from `path` that any motion within the joint limits (amax, and jmax
/// when given) incurs from the joint state (q, qd, qdd) at arc length s (`reversed`: an end
/// state, the motion leading into it). Along a unit direction e across the path (that of the
/// across acceleration, and that of the across velocity) the tool's offset x starts at zero
/// with x' = e.v_across and x'' = e.a_across (a_across: J q'' + dJ/dt q' less the path's own
/// s'' t + s'^2 kappa n), and |x'''| <= j_e = sum_j |e.J_j| jmax_j + |e.r| (r: the tool's jerk
/// with zero joint jerk). Every such motion stays above the one with x''' = -j_e throughout,
/// so it leaves the path by at least that one's peak (closed form). Without jmax the
/// acceleration may turn at once: (x')^2 / (2 a_e), a_e = sum_j |e.J_j| amax_j + |e.dJ/dt q'|.
/// The capacities carry kAcrossCapacityMargin.
double least_across_deviation(const Robot& robot, const Path& path, double s,
                              const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const Eigen::VectorXd& qdd, const Eigen::VectorXd& amax,
                              const std::optional<Eigen::VectorXd>& jmax, bool reversed);

/// The angular counterpart [rad/s] of kAcrossPathSpeed: the tool's angular velocity may differ
/// from the path's turn at speed s' by this, plus kAcrossPathRelative of its own magnitude.
inline constexpr double kAcrossPathTurn = 1e-2;

/// An immutable planning task. Construction validates everything and solves the waypoints;
/// a Task that exists is reachable along its whole path on one IK branch.
class Task {
 public:
  /// Throws std::invalid_argument for malformed settings (naming the field) and
  /// UnreachableError when a waypoint cannot be reached, lies outside the joint position
  /// limits, or jumps more than max_joint_step from its neighbour (a singularity or a branch
  /// change on the way); the message names the waypoint index, the joint and the jump.
  Task(Robot robot, Path path, Eigen::VectorXd initial_configuration, TaskSettings settings = {});

  /// The paper's experiment on our own path (UR10; see paper_task.cpp for the geometry).
  static Task paper();

  /// A joint-space task: the waypoints (M, n) [rad] are given (no path, no IK). Consecutive
  /// duplicates (within kDuplicateTolerance; a stream holding still) are merged, keeping the
  /// first of each run (and its time), and at least 2 distinct waypoints must remain, so
  /// intervals = distinct - 1 (settings.intervals is ignored, like the S-curve fractions).
  /// The robot is optional: it gives the joint names and position limits every waypoint must
  /// lie within. joint_names: empty for the robot's (or joint_1 .. joint_n without a robot). The baseline
  /// timing (uniform_dt) is the S-curve time scale (settings' accel_fraction, jerk_fraction)
  /// over the waypoints' cumulative distance sum_i max_j |dq_ij| / vmax_j, so that the motion
  /// starts and ends smoothly however dense the waypoints; duration is its total T [s],
  /// nullopt for the shortest one within the limits (kept up to date by with_settings).
  /// Throws std::invalid_argument for a malformed waypoint, a waypoint outside the position
  /// limits or a step above max_joint_step (naming the waypoint and the joint).
  /// times (M,) [s]: the waypoints' given times, strictly increasing, which then shape the
  /// baseline instead of the S-curve (scaled like it; only a start for the optimiser).
  ///
  /// Knot layout (beyond the paper: knots apart from the user's waypoints). `rest` (M,):
  /// nonzero flags the knots where the trajectory stops (derivatives 1..m zero; empty for none
  /// but the ends); `waypoint_indices`: the rows of `waypoints` that are the user's waypoints,
  /// strictly increasing from 0 to M-1 (empty: every row). Either needs rows without
  /// duplicates (invalid_argument otherwise), so that the indices keep their meaning.
  /// `knots` KnotPlacement::automatic lays the knots out itself over the merged waypoints and
  /// the limits, a rest at every corner: for time alone (b = 0, no torque or tool-speed
  /// limits) rest_layout, each straight stretch timed alone near its time optimum, else
  /// stretch_layout, the knots the optimiser times (times, rest and waypoint_indices must then
  /// be empty; above kRestLayoutCorners corners stretch_layout for time alone too, and at path
  /// tolerance > 0 with every corner flowing, the corner rounds' first layout); it sets
  /// settings.path_tolerance to kDefaultPathTolerance when unset; with_settings lays the knots
  /// out again for new limits, degree or weights (keeping the corner choice). Its corners are
  /// not chosen yet: optimize() chooses them (plan/corner_rounding.hpp; at path tolerance > 0
  /// corners are passed without stopping within it), or with_corners.
  static Task from_joint_path(Eigen::MatrixXd waypoints, std::optional<Robot> robot,
                              TaskSettings settings, std::vector<std::string> joint_names = {},
                              std::optional<double> duration = std::nullopt,
                              std::optional<Eigen::VectorXd> times = std::nullopt,
                              std::vector<unsigned char> rest = {},
                              std::vector<int> waypoint_indices = {},
                              KnotPlacement knots = KnotPlacement::waypoints);

  /// A copy with other settings; the waypoints are re-solved only when the sampling changed
  /// (intervals, duration, S-curve fractions or max_joint_step).
  Task with_settings(const TaskSettings& settings) const;

  /// False for a joint-space task without a robot; robot() then throws std::logic_error.
  bool has_robot() const { return robot_.has_value(); }
  /// False for a joint-space task; path() then throws std::logic_error (likewise
  /// initial_configuration(), time_scale() and arc_lengths() describe the Cartesian sampling).
  bool has_path() const { return path_.has_value(); }
  const Robot& robot() const;
  const Path& path() const;
  /// n, the number of joints.
  int dof() const { return static_cast<int>(waypoints_.cols()); }
  /// The joint names (the robot's, or given to from_joint_path).
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const Eigen::VectorXd& initial_configuration() const { return initial_configuration_; }
  const TaskSettings& settings() const { return settings_; }
  /// vmax broadcast to (n,) [rad/s]; likewise amax [rad/s^2] and jmax [rad/s^3].
  const Eigen::VectorXd& vmax() const { return vmax_; }
  const Eigen::VectorXd& amax() const { return amax_; }
  const std::optional<Eigen::VectorXd>& jmax() const { return jmax_; }
  /// (n, 2) the position limits that apply [rad]: the tighter of the robot's and
  /// settings().position_limits, +-inf where neither has one.
  Eigen::MatrixX2d position_limits() const;

  /// The S-curve s(t) over the path length and settings().duration (the paper's, at rest).
  const SCurve& time_scale() const;
  /// A Cartesian task with a moving start or end: the time scale its waypoints sample, from the
  /// path speeds its end states imply (start_motion(), end_motion()); nullptr at rest (the
  /// waypoints then sample time_scale()).
  const MovingSCurve* moving_time_scale() const {
    return moving_scale_ ? &*moving_scale_ : nullptr;
  }
  /// A Cartesian task: the path motion of the start and end states (zero at rest).
  const PathMotion& start_motion() const { return start_motion_; }
  const PathMotion& end_motion() const { return end_motion_; }
  /// (N,) the baseline interval lengths [s], summing to duration: all equal to duration / N
  /// (the waypoints sample the S-curve at uniform times); for a joint-space task the S-curve
  /// over its waypoints (see from_joint_path).
  Eigen::VectorXd uniform_dt() const;
  /// (N+1,) the baseline times: cumulative uniform_dt from 0 [s].
  Eigen::VectorXd times() const;
  /// (N+1,) the arc lengths s(t_i) of the waypoints [m].
  const Eigen::VectorXd& arc_lengths() const { return arc_lengths_; }
  /// (N+1, n) the joint waypoints [rad].
  const Eigen::MatrixXd& waypoints() const { return waypoints_; }
  /// (N+1,) rest-knot flags (nonzero: the trajectory stops at that knot), or empty: only the
  /// ends rest.
  const std::vector<unsigned char>& rest() const { return rest_; }
  /// The knot indices of the user's waypoints (strictly increasing, first 0, last N).
  std::vector<int> waypoint_indices() const;
  /// The end states of settings() as the spline takes them (empty matrices: rest).
  const SplineBoundary& boundary() const { return boundary_; }
  /// How the knots were placed (joint-space; waypoints for a Cartesian task).
  KnotPlacement knots() const { return knots_; }
  /// The merged input waypoints (M, n) [rad] of a joint-space task: with automatic knots the
  /// user's polyline, else waypoints().
  const Eigen::MatrixXd& joint_path() const {
    return knots_ == KnotPlacement::automatic ? user_waypoints_ : waypoints_;
  }
  /// The interior indices of joint_path() where the direction changes (the corners and
  /// reversals; a collinear waypoint is none), increasing.
  std::vector<int> corners() const;
  /// With automatic knots: the corner choice of the layout (with_corners, or optimize()'s
  /// corner rounds), or nullopt: not chosen yet (optimize() then chooses, see
  /// plan/corner_rounding.hpp). The layout before a choice rests at every corner, except at
  /// path tolerance > 0 with more than kRestLayoutCorners corners: every corner flows (the
  /// rounds' first layout; a dense path at rest would need kKnotsPerStretch knots per waypoint).
  const std::optional<CornerChoice>& corner_choice() const { return corner_choice_; }
  /// A copy of a task with automatic knots laid out with `choice` (see CornerChoice): the
  /// flowing corners on stretch_layout's knots, or, with none flowing, the rest-at-every-corner
  /// layout of from_joint_path. ArgumentError for another task, an index that is no corner or
  /// an offset that is not finite and >= 0 (or not M entries).
  Task with_corners(CornerChoice choice) const;
  /// A joint-space task with knots 'waypoints': a copy with knots inserted into its first
  /// interval at `fractions` (increasing in (0, 1)) of it, on the straight line between its
  /// first two rows (and their given times), flagged as none of the user's waypoints: the free
  /// knots of a full start state (SplineBoundary::start_higher), whose positions the spline
  /// solves. ArgumentError for another task or fractions out of order or range.
  Task with_start_knots(const std::vector<double>& fractions) const;
  /// The time-jerk objective over dt for these waypoints, limits, weights and degree.
  TimeJerkObjective objective() const;
  /// The torque limits as planner constraints, or nullptr without settings().torque_max.
  const TorqueConstraint* torque() const { return torque_.get(); }
  /// The tool-speed limit and the process segments' speed bands (Segment::speed) as planner
  /// constraints, or nullptr with neither.
  const ToolSpeedConstraint* tool_speed() const { return tool_speed_.get(); }
  /// The torque limits used (n,) [N m] (empty without them).
  Eigen::VectorXd torque_max() const {
    return torque_ ? torque_->torque_max() : Eigen::VectorXd();
  }

 private:
  Task() = default;
  void broadcast_limits();       // broadcasts and checks the limits of settings_
  void solve_waypoints();   // arc_lengths_ and waypoints_ from time_scale_ or moving_scale_
  void moving_time_scale_from_states();  // moving_scale_ and the motions (moving_task.cpp)
  void plan_processes();    // the process segments' bands into tool_speed_ (process_task.cpp)
  void check_joint_path() const;  // waypoints finite, within the position limits, steps
  void check_position_settings() const;  // settings_.position_limits: (n, 2), lower < upper
  void merge_duplicates();          // joint-space: one waypoint per run of held ones
  void shortest_uniform_duration();  // joint-space: settings_.duration within the limits
  void moving_uniform_duration(const Evaluation& rest_unit);  // the same with moving ends
  void baseline_shape();             // joint-space: shape_ from the S-curve over the waypoints
  void lay_out_knots();              // joint-space, automatic: the knots of user_waypoints_
  std::vector<int> laid_out_flowing() const;  // automatic: the corners the layout lets flow

  std::optional<Robot> robot_;
  std::optional<Path> path_;
  std::vector<std::string> joint_names_;
  bool auto_duration_ = false;  // joint-space: duration follows the limits
  Eigen::VectorXd shape_;       // joint-space: uniform_dt / duration (N,), sums to 1
  std::optional<Eigen::VectorXd> given_times_;  // joint-space: the shape, when given
  Eigen::VectorXd initial_configuration_;
  TaskSettings settings_;
  Eigen::VectorXd vmax_, amax_;
  std::optional<Eigen::VectorXd> jmax_;
  std::shared_ptr<const TorqueConstraint> torque_;
  std::shared_ptr<const ToolSpeedConstraint> tool_speed_;
  std::optional<SCurve> time_scale_;  // none for a joint-space task
  std::optional<MovingSCurve> moving_scale_;  // Cartesian with moving ends only
  PathMotion start_motion_, end_motion_;
  Eigen::VectorXd arc_lengths_;
  Eigen::MatrixXd waypoints_;
  SplineBoundary boundary_;           // settings_' end states, (3, n) each or empty
  std::vector<unsigned char> rest_;   // joint-space knot layout: rest flags (N+1,) or empty
  std::vector<int> waypoint_indices_;  // the user's waypoints among the knots, or empty: all
  KnotPlacement knots_ = KnotPlacement::waypoints;
  Eigen::MatrixXd user_waypoints_;  // joint-space, automatic: the merged input waypoints
  std::optional<CornerChoice> corner_choice_;  // joint-space, automatic: see corner_choice()
};

}  // namespace timejerk
