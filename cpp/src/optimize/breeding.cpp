#include "breeding.hpp"

#include "timejerk/common/errors.hpp"

#include <cmath>
#include <utility>

namespace timejerk {

std::vector<BreedingPair> draw_breeding_pairs(const std::vector<int>& subgroup,
                                              double breeding_probability,
                                              double cross_probability, Random& random) {
  std::vector<std::size_t> pool;
  for (std::size_t i = 0; i < subgroup.size(); ++i)
    if (random.uniform() < breeding_probability) pool.push_back(i);
  for (std::size_t k = pool.size(); k > 1; --k) std::swap(pool[k - 1], pool[random.index(k)]);

  std::vector<BreedingPair> pairs;
  std::vector<bool> paired(pool.size(), false);
  std::vector<std::size_t> same, other;  // candidate positions in `pool`
  for (std::size_t k = 0; k < pool.size(); ++k) {
    if (paired[k]) continue;
    const bool cross = random.uniform() < cross_probability;
    same.clear();
    other.clear();
    for (std::size_t l = k + 1; l < pool.size(); ++l) {
      if (paired[l]) continue;
      (subgroup[pool[l]] == subgroup[pool[k]] ? same : other).push_back(l);
    }
    const std::vector<std::size_t>& wanted = cross ? other : same;
    const std::vector<std::size_t>& candidates = wanted.empty() ? (cross ? same : other) : wanted;
    if (candidates.empty()) break;  // k is the last unpaired member of an odd pool
    const std::size_t l = candidates[random.index(candidates.size())];
    paired[k] = paired[l] = true;
    pairs.push_back({pool[k], pool[l]});
  }
  return pairs;
}

void breed(const Eigen::Ref<const Eigen::VectorXd>& p, Eigen::Ref<Eigen::VectorXd> x1,
           Eigen::Ref<Eigen::VectorXd> v1, Eigen::Ref<Eigen::VectorXd> x2,
           Eigen::Ref<Eigen::VectorXd> v2) {
  const Eigen::Index n = x1.size();
  if (p.size() != n || v1.size() != n || x2.size() != n || v2.size() != n)
    argument_error_in("breed", "p, x1, v1, x2, v2 must have the same size, got ", p.size(), ", ", n,
                      ", ", v1.size(), ", ", x2.size(), ", ", v2.size());
  for (Eigen::Index j = 0; j < n; ++j) {  // eq. (10)
    const double a = x1[j], b = x2[j];
    x1[j] = p[j] * a + (1.0 - p[j]) * b;
    x2[j] = p[j] * b + (1.0 - p[j]) * a;
  }
  // Eq. (9). Norms by plain loops, not Eigen's reductions, whose summation order depends on
  // the SIMD width of the build: results stay bit-identical across builds and platforms.
  double s2 = 0.0, n1 = 0.0, n2 = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double s = v1[j] + v2[j];
    s2 += s * s;
    n1 += v1[j] * v1[j];
    n2 += v2[j] * v2[j];
  }
  const double norm = std::sqrt(s2);
  if (!(norm > 0.0) || !std::isfinite(norm)) return;
  const double f1 = std::sqrt(n1) / norm, f2 = std::sqrt(n2) / norm;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double s = v1[j] + v2[j];
    v1[j] = s * f1;
    v2[j] = s * f2;
  }
}

}  // namespace timejerk
