// Input checks shared by every entry point. Each throws std::invalid_argument (ValueError in
// Python) whose message names the argument and the offending value or index.
#pragma once

#include <Eigen/Core>

#include <string>

namespace timejerk {

/// Every entry of `x` is finite; otherwise "`name`[i] must be finite, got nan".
void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& x, const std::string& name);

/// Every entry of `x` is finite and > 0 ("`name`[i] must be > 0, got -1").
void require_positive(const Eigen::Ref<const Eigen::MatrixXd>& x, const std::string& name);

/// A finite scalar > 0.
void require_positive(double x, const std::string& name);

/// A finite scalar.
void require_finite(double x, const std::string& name);

/// A finite scalar >= 0 ("`name` must be finite, got nan", "`name` must be >= 0, got -1").
void require_nonnegative(double x, const std::string& name);

/// `x` has `size` entries ("`name` must have 6 entries, got 5").
void require_size(const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Index size,
                  const std::string& name);

/// A scalar or per-joint vector broadcast to `size` entries: a 1-entry `x` is repeated.
Eigen::VectorXd broadcast(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Index size,
                          const std::string& name);

}  // namespace timejerk
