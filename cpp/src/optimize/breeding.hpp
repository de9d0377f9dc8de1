// The breeding step of the hybrid PSO (section III.B of the paper; Lovbjerg, Rasmussen and Krink,
// "Hybrid particle swarm optimiser with breeding and subpopulations", GECCO 2001): the choice
// of breeding pairs, and the crossover of eq. (9) (velocities) and eq. (10) (positions).
#pragma once

#include "random.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace timejerk {

/// Two particles (indices into the swarm) that breed; their children replace them in place.
struct BreedingPair {
  std::size_t first;
  std::size_t second;
};

/// Draws this iteration's breeding pairs; `subgroup[i]` is the subgroup of particle i. Draws, in
/// this order and nothing else:
/// 1. the pool: particle i (in index order) enters with one uniform() < breeding_probability;
/// 2. a Fisher-Yates shuffle of the pool (index(k + 1) for k = n-1 ... 1);
/// 3. for each still unpaired member, in shuffled order: one uniform() < cross_probability
///    decides whether its mate is sought among the unpaired members of other subgroups
///    (cross) or of its own subgroup; if that kind has none, the other kind is used; the mate is
///    index(count) among the candidates in pool order.
/// So every member is paired except, for an odd pool, the last one (which is left unchanged).
/// Each particle appears in at most one pair; first is the member drawn first.
std::vector<BreedingPair> draw_breeding_pairs(const std::vector<int>& subgroup,
                                              double breeding_probability,
                                              double cross_probability, Random& random);

/// Eq. (9) and (10) in place: the parents (x1, v1), (x2, v2) become their children
///   x1' = p .* x1 + (1 - p) .* x2,   x2' = p .* x2 + (1 - p) .* x1      (eq. 10, per entry)
///   v1' = (v1 + v2) / |v1 + v2| * |v1|,   v2' = (v1 + v2) / |v1 + v2| * |v2|   (eq. 9)
/// with Euclidean norms. p holds the crossover weights in [0, 1] (all equal for one weight per
/// pair). When v1 + v2 has no direction (norm 0, or not finite) each child keeps its parent's
/// velocity, which still preserves the norms. Children's positions are convex combinations, so
/// they stay in any box that holds both parents.
void breed(const Eigen::Ref<const Eigen::VectorXd>& p, Eigen::Ref<Eigen::VectorXd> x1,
           Eigen::Ref<Eigen::VectorXd> v1, Eigen::Ref<Eigen::VectorXd> x2,
           Eigen::Ref<Eigen::VectorXd> v2);

}  // namespace timejerk
