#include "timejerk/objective/torque_bound.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/spline/bernstein.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <vector>

namespace timejerk {
namespace {

constexpr int kDerivatives = 4;      // q, q', q'', q'''
constexpr double kFloor = 0.01;      // tolerance reference for joints far below their limit
constexpr double kMinWidth = 1e-12;  // boxes narrower than this (segment units) are not split

// One segment's Bernstein coefficients: c[d][p] (n_coef(d) entries), q relative to its waypoint.
struct Segment {
  std::vector<double> c[kDerivatives];  // joint-major: p * stride + i
  int n_coef[kDerivatives] = {};
  std::vector<double> margin[kDerivatives];  // per joint: rounding allowance of the hull
};

// Coefficients of p restricted to [s0, s1] (de Casteljau twice); `out` has n_coef entries.
void restrict_to(const double* c, int n_coef, double s0, double s1, double* out) {
  double left[kBernsteinStride], right[kBernsteinStride], work[kBernsteinStride];
  // [0, s1]
  std::copy(c, c + n_coef, work);
  for (int level = n_coef - 1;; --level) {
    left[n_coef - 1 - level] = work[0];
    if (level == 0) break;
    for (int i = 0; i < level; ++i) work[i] = (1.0 - s1) * work[i] + s1 * work[i + 1];
  }
  if (s0 <= 0.0) {
    std::copy(left, left + n_coef, out);
    return;
  }
  // [s0 / s1, 1] of that
  const double u = s0 / s1;
  std::copy(left, left + n_coef, work);
  for (int level = n_coef - 1;; --level) {
    right[level] = work[level];
    if (level == 0) break;
    for (int i = 0; i < level; ++i) work[i] = (1.0 - u) * work[i] + u * work[i + 1];
  }
  std::copy(right, right + n_coef, out);
}

struct Box {
  double gap;  // priority: the largest unresolved (bound - attained) over the joints
  int segment;
  double s0, s1;
  int index;  // into the bound store
};
struct ByGap {
  bool operator()(const Box& a, const Box& b) const {
    if (a.gap != b.gap) return a.gap < b.gap;
    return a.index > b.index;  // deterministic ties
  }
};

class Certifier {
 public:
  Certifier(const TorqueConstraint& torque, const JointSpline& spline,
            const TorqueBoundOptions& options)
      : torque_(torque), spline_(spline), options_(options), n_(spline.dof()),
        N_(spline.intervals()), limit_(torque.torque_max()),
        coulomb_(torque.dynamics().settings().coulomb) {
    segments_.resize(static_cast<std::size_t>(N_));
    const int k = spline.degree();
    for (int j = 0; j < N_; ++j) {
      Segment& s = segments_[static_cast<std::size_t>(j)];
      for (int d = 0; d < kDerivatives; ++d) {
        s.n_coef[d] = k + 1 - d;
        s.c[d].resize(static_cast<std::size_t>(n_) * kBernsteinStride);
        s.margin[d].resize(static_cast<std::size_t>(n_));
        for (int p = 0; p < n_; ++p) {
          const Eigen::VectorXd b = spline.bernstein(p, j, d);
          double m = 0.0;
          for (int i = 0; i < s.n_coef[d]; ++i) {
            s.c[d][static_cast<std::size_t>(p) * kBernsteinStride + i] = b[i];
            m = std::max(m, std::abs(b[i]));
          }
          // de Casteljau's rounding stays far below 1e-12 of the largest coefficient
          s.margin[d][static_cast<std::size_t>(p)] = 1e-12 * m + 1e-300;
        }
      }
    }
    times_ = spline.times();
    ratio_.setZero(n_);
    time_.setZero(n_);
    peak_.setZero(n_);
    leaf_.setZero(n_);
  }

  TorqueBound run() {
    std::priority_queue<Box, std::vector<Box>, ByGap> heap;
    for (int j = 0; j < N_; ++j) {
      sample(j, 0.0);
      sample(j, 1.0);
    }
    for (int j = 0; j < N_; ++j) push(heap, j, 0.0, 1.0);
    bool capped = false;
    while (!heap.empty()) {
      Box box = heap.top();
      heap.pop();
      const double gap = gap_of(box.index);
      if (gap <= 0.0) {  // resolved for every joint: a leaf
        fold(box.index);
        continue;
      }
      if (!heap.empty() && gap < heap.top().gap) {  // stale priority: requeue
        box.gap = gap;
        heap.push(box);
        continue;
      }
      if (boxes_ + 2 > options_.max_boxes || box.s1 - box.s0 < kMinWidth) {
        fold(box.index);
        capped = true;
        continue;
      }
      const double mid = 0.5 * (box.s0 + box.s1);
      push(heap, box.segment, box.s0, mid);
      push(heap, box.segment, mid, box.s1);
    }
    TorqueBound out;
    out.bound = leaf_.cwiseMax(ratio_);
    out.ratio = ratio_;
    out.time = time_;
    out.torque = peak_;
    out.boxes = boxes_;
    out.converged = !capped;
    for (int p = 0; p < n_; ++p)
      if (out.bound[p] > 1.0 && ratio_[p] <= 1.0) out.converged = false;
    return out;
  }

 private:
  // tau at segment j, coordinate s, in double: a value attained (a lower bound of the max).
  void sample(int j, double s) {
    const Segment& g = segments_[static_cast<std::size_t>(j)];
    for (int d = 0; d < 3; ++d)
      for (int p = 0; p < n_; ++p) {
        double v = bernstein_value(&g.c[d][static_cast<std::size_t>(p) * kBernsteinStride],
                                   g.n_coef[d], s);
        if (d == 0) v += spline_.waypoints()(j, p);
        x_[d][static_cast<std::size_t>(p)] = v;
      }
    torque_.dynamics().evaluate(x_[0].data(), x_[1].data(), x_[2].data(), tau_.data());
    const double t = times_[j] + s * (times_[j + 1] - times_[j]);
    for (int p = 0; p < n_; ++p) {
      const double r = std::abs(tau_[static_cast<std::size_t>(p)]) / limit_[p];
      if (r > ratio_[p]) ratio_[p] = r, time_[p] = t, peak_[p] = tau_[static_cast<std::size_t>(p)];
    }
  }

  // The enclosure of |tau_p| / limit_p over the box, stored per joint; returns its index.
  int enclose(int j, double s0, double s1) {
    ++boxes_;
    const Segment& g = segments_[static_cast<std::size_t>(j)];
    const double sc = 0.5 * (s0 + s1);
    double r[kBernsteinStride];
    for (int d = 0; d < kDerivatives; ++d)
      for (int p = 0; p < n_; ++p) {
        const double* c = &g.c[d][static_cast<std::size_t>(p) * kBernsteinStride];
        const int nc = g.n_coef[d];
        const double m = g.margin[d][static_cast<std::size_t>(p)];
        restrict_to(c, nc, s0, s1, r);
        const auto [lo, hi] = std::minmax_element(r, r + nc);
        Interval range(*lo - m, *hi + m);
        double centre = bernstein_value(c, nc, sc);
        Interval at(centre - m, centre + m);
        if (d == 0) {
          const double w = spline_.waypoints()(j, p);
          range = range + Interval(w);
          at = at + Interval(w);
        }
        box_[d][static_cast<std::size_t>(p)] = range;
        if (d == 1) {
          // The Coulomb step's sign from the coefficients of q' on the box, without the
          // rounding margin: a joint that rests at a knot (its coefficients there exactly 0)
          // keeps the sign it has beside it instead of a straddle of +-coulomb.
          const double m1 = m;
          sign_[static_cast<std::size_t>(p)] =
              Interval(*lo > m1 ? 1.0 : *lo >= 0.0 ? 0.0 : -1.0,
                       *hi < -m1 ? -1.0 : *hi <= 0.0 ? 0.0 : 1.0);
        }
        point_[d][static_cast<std::size_t>(p)] = at;
      }
    torque_.dynamics().enclose_rate(box_[0].data(), box_[1].data(), box_[2].data(),
                                    box_[3].data(), natural_.data(), rate_.data());
    torque_.dynamics().enclose(point_[0].data(), point_[1].data(), point_[2].data(),
                               centre_.data(), false);
    const double h = 0.5 * (s1 - s0) * (times_[j + 1] - times_[j]) * (1.0 + 1e-15);
    const int index = static_cast<int>(uppers_.size() / static_cast<std::size_t>(n_));
    for (int p = 0; p < n_; ++p) {
      const std::size_t q = static_cast<std::size_t>(p);
      Interval mean_value = centre_[q] + rate_[q] * Interval(-h, h);
      Interval natural = natural_[q];
      if (coulomb_.size()) {
        natural = natural + coulomb_[p] * sign_[q];
        mean_value = mean_value + coulomb_[p] * sign_[q];
      }
      const Interval tau = intersect(natural, mean_value);
      uppers_.push_back(tau.magnitude() / limit_[p] * (1.0 + 1e-15));
    }
    sample(j, sc);
    return index;
  }

  void push(std::priority_queue<Box, std::vector<Box>, ByGap>& heap, int j, double s0, double s1) {
    const int index = enclose(j, s0, s1);
    const double gap = gap_of(index);
    if (gap <= 0.0) {
      fold(index);
      return;
    }
    heap.push(Box{gap, j, s0, s1, index});
  }

  // The largest (bound - attained) over the joints not yet resolved on the box; <= 0: resolved.
  double gap_of(int index) const {
    double gap = 0.0;
    for (int p = 0; p < n_; ++p) {
      const double u = uppers_[static_cast<std::size_t>(index) * n_ + p], a = ratio_[p];
      const bool close = u <= a + options_.relative_tolerance * std::max(a, kFloor);
      const bool decided = u <= 1.0 || a > 1.0;
      if (!(close && decided)) gap = std::max(gap, u - a);
    }
    return gap;
  }

  void fold(int index) {
    for (int p = 0; p < n_; ++p)
      leaf_[p] = std::max(leaf_[p], uppers_[static_cast<std::size_t>(index) * n_ + p]);
  }

  const TorqueConstraint& torque_;
  const JointSpline& spline_;
  TorqueBoundOptions options_;
  int n_, N_;
  Eigen::VectorXd limit_, coulomb_, times_;
  std::vector<Segment> segments_;
  Eigen::VectorXd ratio_, time_, peak_, leaf_;
  std::vector<double> uppers_;
  int boxes_ = 0;
  std::vector<double> x_[3] = {std::vector<double>(n_), std::vector<double>(n_),
                               std::vector<double>(n_)};
  std::vector<double> tau_ = std::vector<double>(n_);
  std::vector<Interval> box_[kDerivatives] = {std::vector<Interval>(n_), std::vector<Interval>(n_),
                                              std::vector<Interval>(n_), std::vector<Interval>(n_)};
  std::vector<Interval> point_[kDerivatives] = {
      std::vector<Interval>(n_), std::vector<Interval>(n_), std::vector<Interval>(n_),
      std::vector<Interval>(n_)};
  std::vector<Interval> sign_ = std::vector<Interval>(n_);
  std::vector<Interval> natural_ = std::vector<Interval>(n_), rate_ = std::vector<Interval>(n_),
                        centre_ = std::vector<Interval>(n_);
};

}  // namespace

TorqueBound certify_torque(const TorqueConstraint& torque, const JointSpline& spline,
                           const TorqueBoundOptions& options) {
  if (spline.dof() != torque.dynamics().dof())
    argument_error("spline", "", "has ", spline.dof(), " joints, the torque limits ",
                   torque.dynamics().dof());
  if (!(options.relative_tolerance > 0.0))
    argument_error("relative_tolerance", "", "must be > 0, got ", options.relative_tolerance);
  if (options.max_boxes < 1)
    argument_error("max_boxes", "", "must be >= 1, got ", options.max_boxes);
  return Certifier(torque, spline, options).run();
}

}  // namespace timejerk
