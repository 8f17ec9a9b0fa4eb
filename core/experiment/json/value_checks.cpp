#include "experiment/json/value_checks.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "experiment/experiment.h"
#include "experiment/json/json_document.h"
#include "experiment/json/json_fields.h"

namespace bps::internal {

namespace {

// Asymmetry allowed relative to the largest entry: files repeat the same literal (exactly
// symmetric), and a matrix computed in code as X X^T is symmetric to about 1e-16 relative;
// 1e-10 accepts both and still catches a mistyped entry.
constexpr double kSymmetryTolerance = 1e-10;
// Negative eigenvalues allowed relative to the largest one: rounding in the eigen-solver of a
// singular PSD matrix (e.g. diag(1, 0)). Stricter than CovarianceFactor's guard (1e-12 with an
// absolute floor of 1e-12), so the plant accepts whatever passes here.
constexpr double kEigenvalueTolerance = 1e-12;

std::string ElementName(Eigen::Index i, Eigen::Index j) {
  return "[" + std::to_string(i) + "][" + std::to_string(j) + "]";
}

double SmallestEigenvalue(const Eigen::MatrixXd& symmetric) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(symmetric, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().minCoeff();
}

void CheckSymmetric(const Eigen::MatrixXd& matrix, const std::string& path,
                    const std::string& requirement) {
  if (matrix.rows() != matrix.cols()) {
    throw ExperimentError(path, "expected a square matrix, got " +
                                    std::to_string(matrix.rows()) + "x" +
                                    std::to_string(matrix.cols()));
  }
  CheckFinite(matrix, path);
  const double scale = matrix.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    for (Eigen::Index j = i + 1; j < matrix.cols(); ++j) {
      if (std::abs(matrix(i, j) - matrix(j, i)) > kSymmetryTolerance * scale) {
        throw ExperimentError(path, "must be " + requirement + ", but " + ElementName(i, j) +
                                        " = " + FormatNumber(matrix(i, j)) + " differs from " +
                                        ElementName(j, i) + " = " +
                                        FormatNumber(matrix(j, i)));
      }
    }
  }
}

}  // namespace

void CheckSize(const Eigen::MatrixXd& matrix, Eigen::Index rows, Eigen::Index cols,
               const std::string& path) {
  if (matrix.rows() == rows && matrix.cols() == cols) return;
  throw ExperimentError(path, "expected a " + std::to_string(rows) + "x" + std::to_string(cols) +
                                  " matrix, got " + std::to_string(matrix.rows()) + "x" +
                                  std::to_string(matrix.cols()));
}

void CheckSize(const Eigen::VectorXd& vector, Eigen::Index size, const std::string& path) {
  if (vector.size() == size) return;
  throw ExperimentError(path, "expected " + std::to_string(size) + " numbers, got " +
                                  std::to_string(vector.size()));
}

void CheckFinite(const Eigen::MatrixXd& matrix, const std::string& path) {
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) {
      CheckFiniteNumber(matrix(i, j), IndexPath(IndexPath(path, i), j));
    }
  }
}

void CheckFinite(const Eigen::VectorXd& vector, const std::string& path) {
  for (Eigen::Index i = 0; i < vector.size(); ++i) {
    CheckFiniteNumber(vector[i], IndexPath(path, i));
  }
}

void CheckSymmetricPsd(const Eigen::MatrixXd& matrix, const std::string& path) {
  const std::string requirement = "symmetric positive semi-definite";
  CheckSymmetric(matrix, path, requirement);
  if (matrix.size() == 0) return;
  const Eigen::MatrixXd symmetric = 0.5 * (matrix + matrix.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(symmetric, Eigen::EigenvaluesOnly);
  const double smallest = solver.eigenvalues().minCoeff();
  const double largest = solver.eigenvalues().cwiseAbs().maxCoeff();
  if (smallest < -kEigenvalueTolerance * largest) {
    throw ExperimentError(path, "must be " + requirement + ", but its smallest eigenvalue is " +
                                    FormatNumber(smallest));
  }
}

void CheckSymmetricPd(const Eigen::MatrixXd& matrix, const std::string& path) {
  const std::string requirement = "symmetric positive definite";
  CheckSymmetric(matrix, path, requirement);
  if (matrix.size() == 0) return;
  const Eigen::MatrixXd symmetric = 0.5 * (matrix + matrix.transpose());
  Eigen::LLT<Eigen::MatrixXd> cholesky(symmetric);
  if (cholesky.info() != Eigen::Success) {
    throw ExperimentError(path, "must be " + requirement + ", but its smallest eigenvalue is " +
                                    FormatNumber(SmallestEigenvalue(symmetric)));
  }
}

void CheckPositive(double value, const std::string& path) {
  if (std::isfinite(value) && value > 0.0) return;
  throw ExperimentError(path, "must be a finite number > 0, got " + FormatNumber(value));
}

void CheckNonNegative(double value, const std::string& path) {
  if (std::isfinite(value) && value >= 0.0) return;
  throw ExperimentError(path, "must be a finite number >= 0, got " + FormatNumber(value));
}

void CheckFiniteNumber(double value, const std::string& path) {
  if (std::isfinite(value)) return;
  throw ExperimentError(path, "expected a finite number, got " + FormatNumber(value));
}

void CheckUnitInterval(double value, const std::string& path) {
  if (value > 0.0 && value <= 1.0) return;  // false for NaN
  throw ExperimentError(path, "must be in (0, 1], got " + FormatNumber(value));
}

void CheckAtLeast(int value, int minimum, const std::string& path) {
  if (value >= minimum) return;
  throw ExperimentError(path, "must be an integer >= " + std::to_string(minimum) + ", got " +
                                  std::to_string(value));
}

}  // namespace bps::internal
