#pragma once
/// Internal to the experiment layer: value checks that throw ExperimentError(path, problem),
/// shared by the validator. Messages say what is allowed and what was found.

#include <string>

#include <Eigen/Core>

namespace bps::internal {

/// "expected a 4x4 matrix, got 3x4"
void CheckSize(const Eigen::MatrixXd& matrix, Eigen::Index rows, Eigen::Index cols,
               const std::string& path);
/// "expected 4 numbers, got 3"
void CheckSize(const Eigen::VectorXd& vector, Eigen::Index size, const std::string& path);
/// Each element finite, else (path[i][j], "expected a finite number, got nan").
void CheckFinite(const Eigen::MatrixXd& matrix, const std::string& path);
void CheckFinite(const Eigen::VectorXd& vector, const std::string& path);
/// Square, finite, symmetric (relative tolerance) and without negative eigenvalues.
void CheckSymmetricPsd(const Eigen::MatrixXd& matrix, const std::string& path);
/// Square, finite, symmetric and positive definite (a Cholesky factor exists).
void CheckSymmetricPd(const Eigen::MatrixXd& matrix, const std::string& path);

/// "must be a finite number > 0, got -1"
void CheckPositive(double value, const std::string& path);
/// "must be a finite number >= 0, got -1"
void CheckNonNegative(double value, const std::string& path);
/// "expected a finite number, got inf"
void CheckFiniteNumber(double value, const std::string& path);
/// "must be in (0, 1], got 1.5"
void CheckUnitInterval(double value, const std::string& path);
/// "must be an integer >= 1, got 0"
void CheckAtLeast(int value, int minimum, const std::string& path);

}  // namespace bps::internal
