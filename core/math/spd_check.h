#pragma once
/// The check a sampler's options make of a covariance (a prior's, a proposal's).

#include <string>

#include <Eigen/Core>

namespace bps {

/// Empty if `matrix` is a d x d symmetric (to a relative 1e-12) positive definite matrix with
/// finite entries; else what is wrong with it ("expected a 2x2 matrix, got 3x3", "has a
/// non-finite entry", "is not symmetric", "is not positive definite").
std::string SpdProblem(const Eigen::MatrixXd& matrix, int d);

}  // namespace bps
