#include "timejerk/plan/free_motion.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/spline/bernstein.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace timejerk {
namespace {

struct Kin {
  double p, v, a;
};
struct Phase {
  double jerk, duration;  // [rad/s^3], [s]
};
struct Limits {
  double v, a, j;
};
// A profile: at most 10 phases (two velocity changes of three and a cruise, or two ramps, a
// hold and a velocity change), kept inline (the search builds ~10^4 of them per joint).
struct Phases {
  std::array<Phase, 10> items{};
  int count = 0;
  void push_back(const Phase& p) { items[count++] = p; }
  const Phase* begin() const { return items.data(); }
  const Phase* end() const { return items.data() + count; }
};

Kin step(const Kin& s, double j, double t) {
  return {s.p + t * (s.v + t * (0.5 * s.a + t * j / 6.0)), s.v + t * (s.a + 0.5 * t * j),
          s.a + t * j};
}

// What a profile does: its end, duration and largest |q'|.
struct Outcome {
  Kin end;
  double duration, peak_velocity;
};

Outcome run(const Kin& start, const Phases& phases) {
  Kin s = start;
  double T = 0.0, peak = std::abs(s.v);
  for (const Phase& ph : phases) {
    if (ph.jerk != 0.0) {  // |q'| peaks inside a phase where q'' crosses zero
      const double t = -s.a / ph.jerk;
      if (t > 0.0 && t < ph.duration) peak = std::max(peak, std::abs(step(s, ph.jerk, t).v));
    }
    s = step(s, ph.jerk, ph.duration);
    T += ph.duration;
    peak = std::max(peak, std::abs(s.v));
  }
  return {s, T, peak};
}

void ramp(Kin& s, double a_to, const Limits& L, Phases& out) {
  const double t = std::abs(a_to - s.a) / L.j;
  if (t <= 0.0) return;
  const double j = a_to > s.a ? L.j : -L.j;
  out.push_back({j, t});
  s = step(s, j, t);
  s.a = a_to;
}

void hold(Kin& s, double t, Phases& out) {
  if (t <= 0.0) return;
  out.push_back({0.0, t});
  s = step(s, 0.0, t);
}

// The time-optimal change from s to velocity v1 with q'' = 0 (three phases: a ramp, a hold at
// the acceleration limit, a ramp to zero).
void velocity_change(Kin& s, double v1, const Limits& L, Phases& out) {
  const double natural = s.v + s.a * std::abs(s.a) / (2.0 * L.j);
  const double sg = v1 >= natural ? 1.0 : -1.0;
  const double a0 = sg * s.a, dv = sg * (v1 - s.v);
  const double peak = std::sqrt(std::max(L.j * dv + 0.5 * a0 * a0, 0.0));
  if (peak <= L.a) {
    ramp(s, sg * peak, L, out);
  } else {
    ramp(s, sg * L.a, L, out);
    const double j1 = L.a >= a0 ? L.j : -L.j;
    const double rest = dv - (L.a * L.a - a0 * a0) / (2.0 * j1) - L.a * L.a / (2.0 * L.j);
    hold(s, std::max(rest / L.a, 0.0), out);
  }
  ramp(s, 0.0, L, out);
  s.v = v1;  // exact up to rounding; the next phases start from the velocity asked
}

// The search over the templates (see the header) for the shortest profile to d at rest.
class Search {
 public:
  Search(const Kin& start, double d, const Limits& L) : start_(start), d_(d), L_(L) {}

  Phases best() {
    cruise(L_.v);
    cruise(-L_.v);
    peak_velocity_family();
    ramps_family();
    if (!std::isfinite(best_T_))
      throw Error(concat("no motion to rest within the limits from q' = ", start_.v,
                         " rad/s, q'' = ", start_.a, " rad/s^2"));
    return best_;
  }

 private:
  static constexpr int kGrid = 24;     // samples per parameter
  static constexpr int kZooms = 4;     // refinements of the outer parameter around its best
  static constexpr int kBisect = 60;

  void consider(const Phases& phases) {
    const Outcome o = run(start_, phases);
    if (o.peak_velocity > L_.v * (1.0 + 1e-9)) return;
    if (std::abs(o.end.p - d_) > 1e-9 * std::max(1.0, std::abs(d_))) return;
    if (o.duration < best_T_) {
      best_T_ = o.duration;
      best_ = phases;
    }
  }

  // The velocity change to vp, a cruise, the velocity change to rest.
  Phases through(double vp, double cruise_time) const {
    Phases ph;
    Kin s = start_;
    velocity_change(s, vp, L_, ph);
    hold(s, cruise_time, ph);
    velocity_change(s, 0.0, L_, ph);
    return ph;
  }

  void cruise(double vp) {
    const Outcome o = run(start_, through(vp, 0.0));
    const double c = (d_ - o.end.p) / vp;
    if (c >= 0.0) consider(through(vp, c));
  }

  void peak_velocity_family() {
    auto f = [&](double vp) { return run(start_, through(vp, 0.0)).end.p - d_; };
    roots(f, -L_.v, L_.v, [&](double vp) { consider(through(vp, 0.0)); });
  }

  // Ramp to a1 (u in [-A, A]; beyond: a hold at +-A of |u| - A [rad/s] of velocity), ramp to
  // a2, the velocity change to rest.
  Phases ramps(double u, double a2) const {
    Phases ph;
    Kin s = start_;
    const double a1 = std::clamp(u, -L_.a, L_.a);
    ramp(s, a1, L_, ph);
    hold(s, (std::abs(u) - L_.a) / L_.a, ph);
    ramp(s, a2, L_, ph);
    velocity_change(s, 0.0, L_, ph);
    return ph;
  }

  // The shortest profile of the family at this u (infinity: none).
  std::pair<double, Phases> ramps_at(double u) const {
    auto f = [&](double a2) { return run(start_, ramps(u, a2)).end.p - d_; };
    double T = std::numeric_limits<double>::infinity();
    Phases out;
    roots(f, -L_.a, L_.a, [&](double a2) {
      Phases ph = ramps(u, a2);
      const Outcome o = run(start_, ph);
      if (o.peak_velocity <= L_.v * (1.0 + 1e-9) && o.duration < T) {
        T = o.duration;
        out = std::move(ph);
      }
    });
    return {T, out};
  }

  void ramps_family() {
    const double span = L_.a + 2.0 * L_.v;
    double lo = -span, hi = span;
    for (int zoom = 0; zoom <= kZooms; ++zoom) {
      double best_T = std::numeric_limits<double>::infinity(), best_u = 0.0;
      const double h = (hi - lo) / kGrid;
      for (int i = 0; i <= kGrid; ++i) {
        const double u = lo + h * i;
        auto [T, ph] = ramps_at(u);
        if (T < best_T) {
          best_T = T;
          best_u = u;
        }
        if (std::isfinite(T)) consider(ph);
      }
      if (!std::isfinite(best_T)) return;
      lo = std::max(best_u - h, -span);
      hi = std::min(best_u + h, span);
    }
  }

  // Every root of f on [lo, hi] found from sign changes on the grid, refined by bisection.
  template <typename F, typename G>
  static void roots(const F& f, double lo, double hi, const G& found) {
    double x0 = lo, f0 = f(lo);
    if (f0 == 0.0) found(lo);
    for (int i = 1; i <= kGrid; ++i) {
      const double x1 = lo + (hi - lo) * i / kGrid, f1 = f(x1);
      if (f1 == 0.0) {
        found(x1);
      } else if (f0 != 0.0 && (f0 < 0.0) != (f1 < 0.0)) {
        // Illinois regula falsi (bisection's bracket, superlinear)
        double a = x0, b = x1, fa = f0, fb = f1;
        int side = 0;
        for (int k = 0; k < kBisect && b - a > 1e-15 * (1.0 + std::abs(a)); ++k) {
          double m = (a * fb - b * fa) / (fb - fa);
          if (!(m > a && m < b)) m = 0.5 * (a + b);
          const double fm = f(m);
          if (fm == 0.0) {
            a = b = m;
            break;
          }
          if ((fm < 0.0) == (fa < 0.0)) {
            a = m;
            fa = fm;
            if (side == -1) fb *= 0.5;
            side = -1;
          } else {
            b = m;
            fb = fm;
            if (side == 1) fa *= 0.5;
            side = 1;
          }
          if (std::abs(fm) < 1e-14 * (1.0 + std::abs(m))) break;
        }
        found(std::abs(fa) < std::abs(fb) ? a : b);
      }
      x0 = x1;
      f0 = f1;
    }
  }

  Kin start_;
  double d_;
  Limits L_;
  double best_T_ = std::numeric_limits<double>::infinity();
  Phases best_;
};

Phases profile(const Kin& start, double target, const Limits& L) {
  if (start.v == 0.0 && start.a == 0.0 && start.p == target) return {};
  return Search(start, target, L).best();
}

double total(const Phases& ph) {
  double T = 0.0;
  for (const Phase& p : ph) T += p.duration;
  return T;
}

constexpr double kGrading = 2.0;  // largest length ratio of neighbouring intervals
constexpr double kSameKnot = 1.001e-12;  // [rad]: the task's duplicate tolerance (1e-12)
constexpr double kShortest = 1.001e-3;   // of the mean interval: the task's floor (1e-3)

// P's Taylor data at 0, P^(0..6)(0) (the orders beyond the state given are 0).
using Taylor = std::array<double, 7>;

// One joint's motion before smoothing: the polynomial P on t < 0, the profile from 0, rest after.
class Raw {
 public:
  Raw(const Taylor& P, const Phases& phases)
      : P_(P), phases_(phases.begin(), phases.end()) {
    Kin s{P[0], P[1], P[2]};
    double t = 0.0;
    for (const Phase& ph : phases_) {
      starts_.push_back(s);
      times_.push_back(t);
      s = step(s, ph.jerk, ph.duration);
      t += ph.duration;
    }
    end_ = s;
    end_.v = end_.a = 0.0;
    times_.push_back(t);
  }
  double operator()(double t) const {
    if (t < 0.0) {
      double v = P_[6] / 720.0;
      for (int r = 5; r >= 0; --r) v = v * t + P_[r] / kFactorial[r];
      return v;
    }
    if (t >= times_.back()) return end_.p;
    const auto k = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin() - 1;
    return step(starts_[k], phases_[k].jerk, t - times_[k]).p;
  }
  const std::vector<double>& switches() const { return times_; }  // 0, ..., the end [s]
  void set_end(double p) { end_.p = p; }

 private:
  static constexpr std::array<double, 7> kFactorial = {1.0, 1.0, 2.0, 6.0, 24.0, 120.0, 720.0};
  Taylor P_;
  std::vector<Phase> phases_;
  std::vector<Kin> starts_;
  std::vector<double> times_;
  Kin end_{};
};

// The cardinal B-spline kernel of m boxes of width h on [0, m h] (unit mass).
double kernel(double tau, int m, double h) {
  const double x = tau / h;
  if (x <= 0.0 || x >= m) return 0.0;
  double sum = 0.0, binom = 1.0, factorial = 1.0;
  for (int k = 1; k < m; ++k) factorial *= k;
  for (int k = 0; k <= m; ++k) {
    if (x > k) sum += (k % 2 ? -1.0 : 1.0) * binom * std::pow(x - k, m - 1);
    binom = binom * (m - k) / (k + 1);
  }
  return sum / (factorial * h);
}

// (raw * K)(t): Gauss-Legendre on the pieces where both are polynomials (degree <= 9: exact; P of degree 6 times the cubic kernel).
double smoothed(const Raw& raw, double t, int m, double h) {
  if (m == 0) return raw(t);
  std::vector<double> cuts;
  for (int k = 0; k <= m; ++k) cuts.push_back(k * h);
  for (double s : raw.switches())
    if (t - s > 0.0 && t - s < m * h) cuts.push_back(t - s);
  std::sort(cuts.begin(), cuts.end());
  static constexpr std::array<double, 5> x = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                              0.5384693101056831, 0.9061798459386640};
  static constexpr std::array<double, 5> w = {0.2369268850561891, 0.4786286704993665,
                                              0.5688888888888889, 0.4786286704993665,
                                              0.2369268850561891};
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (b <= a) continue;
    const double c = 0.5 * (a + b), r = 0.5 * (b - a);
    for (int g = 0; g < 5; ++g) {
      const double tau = c + r * x[g];
      sum += r * w[g] * raw(t - tau) * kernel(tau, m, h);
    }
  }
  return sum;
}

void check_vector(const Eigen::VectorXd& v, const char* name, Eigen::Index n, bool positive) {
  if (v.size() != n) argument_error(name, "", "must have ", n, " entries, got ", v.size());
  for (Eigen::Index j = 0; j < n; ++j)
    if (!std::isfinite(v[j]) || (positive && !(v[j] > 0.0)))
      argument_error(name, concat("[", j, "]"), positive ? "must be finite and > 0, got "
                                                          : "must be finite, got ", v[j]);
}

}  // namespace

double time_optimal_duration(double p0, double v0, double a0, double p1, double vmax,
                             double amax, double jmax) {
  if (!(vmax > 0.0) || !(amax > 0.0) || !(jmax > 0.0))
    argument_message("vmax", "vmax, amax and jmax must be > 0, got ", vmax, ", ", amax, ", ",
                     jmax);
  return total(profile({p0, v0, a0}, p1, {vmax, amax, jmax}));
}

FreeMotion free_motion(const Eigen::MatrixXd& state, const Eigen::VectorXd& target,
                       const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
                       const Eigen::VectorXd& jmax, int degree,
                       const FreeMotionOptions& options) {
  const Eigen::Index n = target.size();
  if (state.rows() < 4 || state.rows() > 7 || state.cols() != n)
    argument_error("state", "", "must be (4..7, ", n, ") [q, q', q'', q''', q^(4..6)], got (",
                   state.rows(), ", ", state.cols(), ")");
  if (!state.allFinite()) argument_error("state", "", "must be finite");
  check_vector(target, "target", n, false);
  check_vector(vmax, "vmax", n, true);
  check_vector(amax, "amax", n, true);
  if (jmax.size() != 0) check_vector(jmax, "jmax", n, true);
  if (degree != 3 && degree != 5 && degree != 7)
    argument_error("degree", "", "must be 3, 5 or 7, got ", degree);
  if (!(options.margin > 0.0 && options.margin <= 1.0))
    argument_error("margin", "", "must be in (0, 1], got ", options.margin);
  if (!(options.smoothing > 0.0 && options.smoothing < 0.5))
    argument_error("smoothing", "", "must be in (0, 0.5), got ", options.smoothing);

  const int m = degree - 3;  // boxes: the profile's jerk steps become C^(m-1), q C^(degree-1)
  std::vector<Limits> limits(n);
  FreeMotion out;
  out.joint_durations.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double a = options.margin * amax[j], v = options.margin * vmax[j];
    double J = jmax.size() ? options.margin * jmax[j] : 0.0;
    if (J == 0.0) {  // no jerk limit: steep enough to cost ~1e-4 of the duration per switch
      const double rough = std::abs(target[j] - state(0, j)) / v + (v + std::abs(state(1, j))) / a;
      J = 1e4 * a / std::max(rough, 1e-3);
    }
    limits[j] = {v, a, J};
    out.joint_durations[j] =
        total(profile({state(0, j), state(1, j), state(2, j)}, target[j], limits[j]));
  }
  const double slowest = out.joint_durations.size() ? out.joint_durations.maxCoeff() : 0.0;
  const double w = m > 0 ? options.smoothing * std::max(slowest, 1e-3) : 0.0;
  const double h = m > 0 ? w / m : 0.0;
  // the moments mu_r = E[X^r] of X, the sum of m uniform [0, h] (the kernel's), r <= 6
  std::array<double, 7> mu{1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int box = 0; box < m; ++box) {
    std::array<double, 7> next{};
    for (int r = 0; r <= 6; ++r)
      for (int i = 0; i <= r; ++i)  // E[(Y + U)^r], U uniform [0, h]: E[U^i] = h^i / (i + 1)
        next[r] += binomial(r, i) * mu[r - i] * std::pow(h, i) / (i + 1);
    mu = next;
  }
  static constexpr std::array<double, 7> factorial = {1.0, 1.0, 2.0, 6.0, 24.0, 120.0, 720.0};

  std::vector<Raw> raws;
  std::vector<double> times;
  for (Eigen::Index j = 0; j < n; ++j) {
    // P (derivatives at 0) with (P * K)^(i)(0) = the running state's i-th derivative, every
    // order given (P * K = sum_r (-1)^r mu_r / r! P^(r)): the smoothed motion, C^(degree-1),
    // starts with that state in all of them
    Taylor P{};
    for (int i = static_cast<int>(state.rows()) - 1; i >= 0; --i) {
      P[i] = state(i, j);
      for (int r = 1; i + r <= 6; ++r)
        P[i] -= ((r % 2 ? -1.0 : 1.0) * mu[r] / factorial[r]) * P[i + r];
    }
    raws.emplace_back(P, profile({P[0], P[1], P[2]}, target[j], limits[j]));
    raws.back().set_end(target[j]);
    for (double s : raws.back().switches())
      for (int k = 0; k <= m; ++k) times.push_back(s + k * h);
  }
  if (times.empty()) times.push_back(0.0);
  std::sort(times.begin(), times.end());
  // knots closer than this are one (the spline's intervals stay well conditioned)
  const double merge = 1e-6 * std::max(times.back(), 1e-3);
  std::vector<double> knots_t{times.front()};
  for (double t : times)
    if (t - knots_t.back() > merge) knots_t.push_back(t);
  if (knots_t.size() < 2) knots_t.push_back(std::max(w, 1e-3));  // no motion: one interval
  // The core's spline system loses digits where neighbouring intervals differ much in length:
  // halve every interval more than kGrading times a neighbour (extra knots are exact: the
  // smoothed motion is a polynomial between its breakpoints).
  for (bool split = true; split;) {
    split = false;
    std::vector<double> graded{knots_t.front()};
    for (std::size_t i = 0; i + 1 < knots_t.size(); ++i) {
      const double d = knots_t[i + 1] - knots_t[i];
      const double left = i > 0 ? knots_t[i] - knots_t[i - 1] : d;
      const double right = i + 2 < knots_t.size() ? knots_t[i + 2] - knots_t[i + 1] : d;
      if (d > kGrading * std::min(left, right)) {
        graded.push_back(knots_t[i] + 0.5 * d);
        split = true;
      }
      graded.push_back(knots_t[i + 1]);
    }
    knots_t.swap(graded);
  }
  const Eigen::Index N = static_cast<Eigen::Index>(knots_t.size());
  out.times = Eigen::Map<Eigen::VectorXd>(knots_t.data(), N);
  out.knots.resize(N, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < N; ++i) out.knots(i, j) = smoothed(raws[j], knots_t[i], m, h);
  out.knots.row(0) = state.row(0);
  out.knots.row(N - 1) = target.transpose();
  // A task merges knots whose positions agree within kSameKnot [rad] and widens intervals
  // below kShortest of the mean: drop such knots here (where the motion all but stands), so
  // that the task's knots and intervals are these.
  std::vector<Eigen::Index> keep{0};
  const double shortest = N > 1 ? kShortest * knots_t.back() / static_cast<double>(N - 1) : 0.0;
  for (Eigen::Index i = 1; i < N; ++i) {
    const Eigen::Index last = keep.back();
    const bool same = (out.knots.row(i) - out.knots.row(last)).cwiseAbs().maxCoeff() <= kSameKnot;
    const bool short_ = knots_t[i] - knots_t[last] < shortest;
    if (i == N - 1) {
      if ((same || short_) && keep.size() > 1) keep.back() = i;
      else keep.push_back(i);
    } else if (!same && !short_) {
      keep.push_back(i);
    }
  }
  if (static_cast<Eigen::Index>(keep.size()) != N) {
    Eigen::MatrixXd kept(static_cast<Eigen::Index>(keep.size()), n);
    std::vector<double> kept_t;
    for (std::size_t k = 0; k < keep.size(); ++k) {
      kept.row(static_cast<Eigen::Index>(k)) = out.knots.row(keep[k]);
      kept_t.push_back(knots_t[static_cast<std::size_t>(keep[k])]);
    }
    out.knots = std::move(kept);
    knots_t = std::move(kept_t);
    out.times = Eigen::Map<Eigen::VectorXd>(knots_t.data(), static_cast<Eigen::Index>(knots_t.size()));
  }
  out.kernel_width = w;
  out.duration = knots_t.back();
  return out;
}

}  // namespace timejerk
