#include "timejerk/optimize/swarm.hpp"

#include "breeding.hpp"
#include "timejerk/common/errors.hpp"
#include "random.hpp"
#include "common/thread_pool.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

namespace timejerk {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

void validate_box(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  if (lo.size() < 1) argument_error("lo", "", "must have at least 1 entry, got 0");
  if (hi.size() != lo.size())
    argument_error("hi", "", "must have as many entries as lo (", lo.size(), "), got ", hi.size());
  for (Eigen::Index j = 0; j < lo.size(); ++j) {
    if (!std::isfinite(lo[j])) argument_error("lo", concat("[", j, "]"), "must be finite, got ",
                                              lo[j]);
    if (!std::isfinite(hi[j])) argument_error("hi", concat("[", j, "]"), "must be finite, got ",
                                              hi[j]);
    if (!(lo[j] < hi[j]))
      argument_error("lo", concat("[", j, "]"), "must be < hi[", j, "], got lo[", j, "] = ", lo[j],
                     ", hi[", j, "] = ", hi[j]);
    // The box width sets positions and velocities: an infinite one gave x = [inf].
    if (!std::isfinite(hi[j] - lo[j]))
      argument_error("hi", concat("[", j, "]"), "- lo[", j, "] must be finite, got ", hi[j], " - ",
                     lo[j], " (overflows)");
  }
}

void validate_baseline(const std::optional<Eigen::VectorXd>& baseline, Initialization init,
                       const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  if (init == Initialization::box) return;
  if (!baseline)
    argument_error("baseline", "", "is required with initialization=", to_string(init),
                   " (use Initialization::box without one)");
  const Eigen::VectorXd& b = *baseline;
  if (b.size() != lo.size())
    argument_error("baseline", "", "must have as many entries as lo (", lo.size(), "), got ",
                   b.size());
  for (Eigen::Index j = 0; j < b.size(); ++j)
    if (!(b[j] >= lo[j] && b[j] <= hi[j]))
      argument_error("baseline", concat("[", j, "]"), "must be in [lo[", j, "], hi[", j, "]] = [",
                     lo[j], ", ", hi[j], "], got ", b[j]);
}

// A NaN fitness ranks last and counts as infeasible (an all-NaN objective gave fitness inf,
// feasible); a negative or NaN violation is a bug of the objective.
PointValue checked(PointValue v, std::size_t particle) {
  if (std::isnan(v.fitness)) v = PointValue{inf, inf};
  if (!(v.violation >= 0.0))
    argument_message("objective", "the objective returned violation ", v.violation,
                     " (must be >= 0) for particle ", particle);
  return v;
}

// The swarm's state: one column per particle.
struct Swarm {
  Eigen::MatrixXd x, v, pbest;  // (D, M)
  std::vector<PointValue> value, pbest_value;
  std::vector<bool> pbest_set;  // false: the next evaluation becomes the pbest (after breeding)
  std::vector<int> subgroup;    // particle -> subgroup
  Eigen::MatrixXd sbest;        // (D, S)
  std::vector<PointValue> sbest_value;
  std::vector<bool> sbest_set;
  int global = 0;  // the subgroup holding the global best
  Eigen::VectorXd feasible_best;
  PointValue feasible_value{inf, 0.0};
  bool any_feasible = false;
};

}  // namespace

std::string to_string(SwarmStatus value) {
  switch (value) {
    case SwarmStatus::max_iterations: return "max_iterations";
    case SwarmStatus::target_reached: return "target_reached";
    case SwarmStatus::cancelled: return "cancelled";
  }
  return "invalid";
}

bool is_better(const PointValue& a, const PointValue& b, ConstraintHandling handling,
               double penalty) {
  if (handling == ConstraintHandling::penalty) {
    // 0 * inf would be NaN: an unpenalised comparison ignores the violation.
    const double fa = penalty > 0.0 ? a.fitness + penalty * a.violation : a.fitness;
    const double fb = penalty > 0.0 ? b.fitness + penalty * b.violation : b.fitness;
    return fa < fb;
  }
  const bool a_ok = a.feasible(), b_ok = b.feasible();
  if (a_ok != b_ok) return a_ok;
  if (a_ok) return a.fitness < b.fitness;
  if (a.violation != b.violation) return a.violation < b.violation;
  return a.fitness < b.fitness;
}

ParticleSwarm::ParticleSwarm(SwarmOptions options) : options_(options) { validate(options_); }

SwarmResult ParticleSwarm::minimize(const SwarmObjective& f, const Eigen::VectorXd& lo,
                                    const Eigen::VectorXd& hi,
                                    const std::optional<Eigen::VectorXd>& baseline,
                                    const IterationCallback& callback) const {
  if (!f) argument_error("f", "", "must be a callable objective, got an empty function");
  // Pointers, not copies: copying f could copy state that is not safe to copy here (e.g. a
  // Python object without the GIL).
  const std::vector<const SwarmObjective*> objectives(static_cast<std::size_t>(options_.threads),
                                                      &f);
  return run(objectives, lo, hi, baseline, callback);
}

SwarmResult ParticleSwarm::minimize(const SwarmObjectiveFactory& make_objective,
                                    const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                    const std::optional<Eigen::VectorXd>& baseline,
                                    const IterationCallback& callback) const {
  if (!make_objective) argument_error("make_objective", "",
                                      "must be callable, got an empty function");
  validate_box(lo, hi);  // before making objectives, which may be expensive
  std::vector<SwarmObjective> made;
  made.reserve(static_cast<std::size_t>(options_.threads));
  for (int w = 0; w < options_.threads; ++w) {
    made.push_back(make_objective());
    if (!made.back()) argument_error("make_objective", "", "returned an empty objective");
  }
  std::vector<const SwarmObjective*> objectives;
  for (const auto& f : made) objectives.push_back(&f);
  return run(objectives, lo, hi, baseline, callback);
}

namespace {

// Step 0: positions (uniform in the box, or around the baseline), velocities, empty bests.
Swarm initial_swarm(const SwarmOptions& o, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                    const std::optional<Eigen::VectorXd>& baseline, int S, Random& random) {
  const Eigen::Index D = lo.size();
  const std::size_t M = static_cast<std::size_t>(o.particles);
  const Eigen::Index Mi = static_cast<Eigen::Index>(M);
  const Eigen::VectorXd width = hi - lo;
  const Eigen::VectorXd vmax = o.velocity_fraction * width;
  Swarm s;
  s.x.resize(D, Mi);
  s.v.resize(D, Mi);
  for (Eigen::Index i = 0; i < Mi; ++i)
    for (Eigen::Index j = 0; j < D; ++j) {
      const double u = random.uniform();
      if (o.initialization == Initialization::around)
        s.x(j, i) = std::clamp((*baseline)[j] + o.around_noise * width[j] * (2.0 * u - 1.0),
                               lo[j], hi[j]);
      else
        s.x(j, i) = lo[j] + width[j] * u;
    }
  if (o.initialization != Initialization::box) s.x.col(0) = *baseline;
  for (Eigen::Index i = 0; i < Mi; ++i)
    for (Eigen::Index j = 0; j < D; ++j) s.v(j, i) = vmax[j] * (2.0 * random.uniform() - 1.0);

  s.pbest = s.x;
  s.value.assign(M, PointValue{});
  s.pbest_value.assign(M, PointValue{});
  s.pbest_set.assign(M, false);
  s.subgroup.resize(M);
  for (std::size_t i = 0; i < M; ++i)
    s.subgroup[i] = static_cast<int>(i * static_cast<std::size_t>(S) / M);
  s.sbest.resize(D, S);
  s.sbest_value.assign(static_cast<std::size_t>(S), PointValue{});
  s.sbest_set.assign(static_cast<std::size_t>(S), false);
  return s;
}

// Step 2: each pbest, then each subgroup best in particle order (the only reduction, so it is
// thread-count independent), then the global best. Returns the swarm's mean fitness.
double update_bests(Swarm& s, const SwarmOptions& o) {
  const auto better = [&](const PointValue& a, const PointValue& b) {
    return is_better(a, b, o.constraint_handling, o.penalty);
  };
  const std::size_t M = s.value.size();
  double sum = 0.0;
  for (std::size_t i = 0; i < M; ++i) {
    const Eigen::Index ii = static_cast<Eigen::Index>(i);
    const PointValue& val = s.value[i];
    sum += val.fitness;
    if (val.feasible() && (!s.any_feasible || val.fitness < s.feasible_value.fitness)) {
      s.any_feasible = true;
      s.feasible_value = val;
      s.feasible_best = s.x.col(ii);
    }
    if (!s.pbest_set[i] || better(val, s.pbest_value[i])) {
      s.pbest.col(ii) = s.x.col(ii);
      s.pbest_value[i] = val;
      s.pbest_set[i] = true;
    }
    const auto g = static_cast<std::size_t>(s.subgroup[i]);
    if (!s.sbest_set[g] || better(s.pbest_value[i], s.sbest_value[g])) {
      s.sbest.col(s.subgroup[i]) = s.pbest.col(ii);
      s.sbest_value[g] = s.pbest_value[i];
      s.sbest_set[g] = true;
    }
  }
  s.global = 0;  // from scratch: any subgroup may have overtaken the previous holder
  const int S = static_cast<int>(s.sbest_value.size());
  for (int g = 1; g < S; ++g)
    if (better(s.sbest_value[static_cast<std::size_t>(g)],
               s.sbest_value[static_cast<std::size_t>(s.global)]))
      s.global = g;
  return sum / static_cast<double>(M);
}

// The best fitness so far as reported: the global best's, or the best feasible point's when
// the global best is infeasible (possible with the penalty rule).
double reported_best(const Swarm& s) {
  const PointValue& gv = s.sbest_value[static_cast<std::size_t>(s.global)];
  return s.any_feasible && !gv.feasible() ? s.feasible_value.fitness : gv.fitness;
}

// The inertia w of move k (of `updates` moves).
double inertia_at(const SwarmOptions& o, int k, int updates) {
  return (o.inertia_schedule == InertiaSchedule::linear && updates > 1)
             ? o.inertia + (o.inertia_end - o.inertia) * k / (updates - 1)
             : o.inertia;
}

// Step 4: v <- w v + c1 r1 (pbest - x) + c2 r2 (attractor - x), clamped; x <- x + v, kept in
// the box. `r` holds r1, r2 interleaved per (particle, dimension).
void move(Swarm& s, const SwarmOptions& o, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
          double w, const std::vector<double>& r) {
  const Eigen::VectorXd vmax = o.velocity_fraction * (hi - lo);
  const Eigen::Index D = lo.size();
  const double* next_r = r.data();
  for (Eigen::Index i = 0; i < s.x.cols(); ++i) {
    const auto attractor = s.sbest.col(s.subgroup[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < D; ++j) {
      const double r1 = *next_r++;
      const double r2 = *next_r++;
      double vj = w * s.v(j, i) + o.c1 * r1 * (s.pbest(j, i) - s.x(j, i)) +
                  o.c2 * r2 * (attractor[j] - s.x(j, i));
      vj = std::clamp(vj, -vmax[j], vmax[j]);
      double xj = s.x(j, i) + vj;
      if (xj < lo[j] || xj > hi[j]) {
        if (o.boundary == BoundaryHandling::clamp) {
          xj = std::clamp(xj, lo[j], hi[j]);
          vj = 0.0;
        } else {
          xj = xj < lo[j] ? 2.0 * lo[j] - xj : 2.0 * hi[j] - xj;
          xj = std::clamp(xj, lo[j], hi[j]);
          vj = -vj;
        }
      }
      s.x(j, i) = xj;
      s.v(j, i) = vj;
    }
  }
}

// Step 5 (HPSO): breeding pairs, their crossover weights in pair order, children in place with
// their personal bests reset.
void breed_swarm(Swarm& s, const SwarmOptions& o, Random& random, Eigen::VectorXd& weights) {
  const auto pairs = draw_breeding_pairs(s.subgroup, o.breeding_probability,
                                         o.cross_subgroup_probability, random);
  for (const BreedingPair& pair : pairs) {
    if (o.crossover_weights == CrossoverWeights::per_pair)
      weights.setConstant(random.uniform());
    else
      for (Eigen::Index j = 0; j < weights.size(); ++j) weights[j] = random.uniform();
    const auto a = static_cast<Eigen::Index>(pair.first);
    const auto b = static_cast<Eigen::Index>(pair.second);
    breed(weights, s.x.col(a), s.v.col(a), s.x.col(b), s.v.col(b));
    s.pbest_set[pair.first] = s.pbest_set[pair.second] = false;
  }
}

// The result's best point: the global best, or the best feasible point when that is infeasible.
void set_best(const Swarm& s, SwarmResult& result) {
  const PointValue& gv = s.sbest_value[static_cast<std::size_t>(s.global)];
  if (s.any_feasible && !gv.feasible()) {
    result.x = s.feasible_best;
    result.fitness = s.feasible_value.fitness;
    result.violation = 0.0;
  } else {
    result.x = s.sbest.col(s.global);
    result.fitness = gv.fitness;
    result.violation = gv.violation;
  }
  result.feasible = result.violation == 0.0;
}

}  // namespace

// One iteration per pass of the loop, in the order of the header's steps 1-5.
SwarmResult ParticleSwarm::run(const std::vector<const SwarmObjective*>& objectives,
                               const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                               const std::optional<Eigen::VectorXd>& baseline,
                               const IterationCallback& callback) const {
  const auto start = std::chrono::steady_clock::now();
  const SwarmOptions& o = options_;
  validate_box(lo, hi);
  validate_baseline(baseline, o.initialization, lo, hi);

  const std::size_t M = static_cast<std::size_t>(o.particles);
  const bool hybrid = o.method == Method::hpso;
  Random random(o.seed);
  Swarm s = initial_swarm(o, lo, hi, baseline, hybrid ? o.subgroups : 1, random);

  ThreadPool pool(o.threads);
  const ThreadPool::Task evaluate = [&](std::size_t i, int worker) {
    s.value[i] = checked((*objectives[static_cast<std::size_t>(worker)])(
                             s.x.col(static_cast<Eigen::Index>(i))),
                         i);
  };

  SwarmResult result;
  result.seed = o.seed;
  result.history.reserve(static_cast<std::size_t>(o.iterations));
  result.mean_history.reserve(static_cast<std::size_t>(o.iterations));
  const int updates = o.iterations - 1;  // no move after the last evaluation
  Eigen::VectorXd weights(lo.size());
  // r1, r2 of the next move, interleaved per (particle, dimension). They do not depend on the
  // evaluation, so the caller draws them while the workers evaluate: the stream order is the
  // same, and the serial part of an iteration shrinks.
  std::vector<double> r(2 * M * static_cast<std::size_t>(lo.size()));
  const std::function<void()> draw_r = [&] {
    for (double& u : r) u = random.uniform();
  };

  for (int k = 0; k < o.iterations; ++k) {
    pool.run(M, evaluate, k < updates ? draw_r : std::function<void()>());  // step 1
    result.evaluations += static_cast<long>(M);
    const double mean = update_bests(s, o);  // step 2
    const double best = reported_best(s);
    result.history.push_back(best);
    result.mean_history.push_back(mean);
    result.iterations = k + 1;

    if (s.any_feasible && s.feasible_value.fitness <= o.target_fitness) {  // step 3
      result.status = SwarmStatus::target_reached;
      if (callback) callback(k, best, mean);  // progress reporting sees the last iteration
      break;
    }
    if (callback && !callback(k, best, mean)) {
      result.status = SwarmStatus::cancelled;
      break;
    }
    if (k == o.iterations - 1) break;

    move(s, o, lo, hi, inertia_at(o, k, updates), r);  // step 4 (eq. 7, 8; Algorithm 1 10-11)
    if (hybrid && M >= 2) breed_swarm(s, o, random, weights);  // step 5
  }

  set_best(s, result);
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace timejerk
