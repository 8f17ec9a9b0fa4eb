#include "support/linear_gaussian_recursion.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace bps::testing {

namespace {

using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>;

// E_v[exp(-(m + H v)' N (m + H v))] = exp(log_factor - m' quadratic m) for v ~ N(0, I), with
// quadratic = N - 2 N H X^-1 H' N and log_factor = -1/2 log det X, X = I + 2 H' N H. False when
// X is not numerically positive definite (overflow).
template <class Matrix>
bool Integrate(const Matrix& N, const Matrix& H, Matrix* quadratic, double* log_factor) {
  const Matrix NH = N * H;
  Matrix X = Matrix::Identity(H.cols(), H.cols()) + 2.0 * H.transpose() * NH;
  X = (0.5 * (X + X.transpose())).eval();
  if constexpr (Matrix::RowsAtCompileTime == 3) {
    // 3 x 3: the closed-form inverse and determinant (Eigen's cofactors), several times faster
    // than a Cholesky solve at this size. X is positive definite with eigenvalues >= 1 unless
    // the numbers overflowed, which a non-finite or non-positive determinant shows.
    const double det = X.determinant();
    if (!(det > 0.0) || !std::isfinite(det)) return false;
    *quadratic = N - 2.0 * NH * X.inverse() * NH.transpose();
    *log_factor = -0.5 * std::log(det);
  } else {
    const Eigen::LLT<Matrix> llt(X);
    if (llt.info() != Eigen::Success) return false;
    *quadratic = N - 2.0 * NH * llt.solve(NH.transpose());
    *log_factor = -llt.matrixLLT().diagonal().array().log().sum();
  }
  *quadratic = (0.5 * (*quadratic + quadratic->transpose())).eval();
  return true;
}

// The recursion in the matrix type `Matrix`: square, at least (da + ds) x (da + ds), fixed
// 3 x 3 for the samplers' two-gain problem (unrolled by Eigen) or Small for any other.
// Blocks: y = (a, s_next), so H_v, N and H_s are (da + ds) rows; P is ds x ds in the top-left
// of a Matrix of its own size.
template <class Matrix>
double Recurse(int ds, int da, int horizon, double kappa, double gamma, const Small& A,
               const Small& B, const Small& Q, const Small& C, const Small& m0,
               const Small& noise_step, const Small& initial_root, const Eigen::MatrixXd& K) {
  constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
  const int m = da + ds;
  Matrix Hs = Matrix::Zero(m, m);  // [K; A + B K] in the first ds columns
  Hs.topLeftCorner(da, ds) = K;
  Hs.block(da, 0, ds, ds) = A + B * K;
  Matrix Hv = Matrix::Zero(m, m);
  Hv.topLeftCorner(m, m) = noise_step;
  Matrix N = Matrix::Zero(m, m);
  Matrix P = Matrix::Zero(m, m);  // ds x ds used
  Matrix step = Matrix::Zero(m, m);
  double log_k = 0.0, log_factor = 0.0;
  for (int t = horizon; t >= 1; --t) {
    const double q = kappa * std::pow(gamma, t - 1);
    N.topLeftCorner(da, da) = q * C;
    N.block(da, da, ds, ds) = P.topLeftCorner(ds, ds);
    if (!Integrate<Matrix>(N, Hv, &step, &log_factor)) return kMinusInfinity;
    const Matrix next = Hs.transpose() * step * Hs;
    P.topLeftCorner(ds, ds) = q * Q + next.topLeftCorner(ds, ds);
    log_k += log_factor;
  }
  // The start: s_1 = m0 + L_0 xi; the same identity with N = P and H = L_0.
  Matrix L0 = Matrix::Zero(m, m);
  L0.topLeftCorner(ds, ds) = initial_root;
  Matrix P_start = Matrix::Zero(m, m);
  P_start.topLeftCorner(ds, ds) = P.topLeftCorner(ds, ds);
  // The unused rows and columns are zero, so X is the identity there: no effect.
  if (!Integrate<Matrix>(P_start, L0, &step, &log_factor)) return kMinusInfinity;
  const Small quadratic = step.topLeftCorner(ds, ds);
  const double log_j = log_k + log_factor - (m0.transpose() * quadratic * m0)(0, 0);
  return std::isfinite(log_j) ? log_j : kMinusInfinity;
}

}  // namespace

LogJRecursion::LogJRecursion(const LinearGaussianProblem& problem)
    : ds_(problem.state_dim()),
      da_(problem.action_dim()),
      horizon_(problem.horizon),
      kappa_(problem.kappa),
      gamma_(problem.gamma) {
  if (horizon_ < 1) throw std::invalid_argument("horizon must be >= 1");
  if (ds_ + da_ > 8) throw std::invalid_argument("LogJRecursion: ds + da must be <= 8");
  A_ = problem.A;
  B_ = problem.B;
  Q_ = problem.Q;
  C_ = problem.C;
  m0_ = problem.m0;
  noise_step_ = Small::Zero(da_ + ds_, da_ + ds_);
  noise_step_.topLeftCorner(da_, da_) = problem.sigma * Small::Identity(da_, da_);
  noise_step_.bottomLeftCorner(ds_, da_) = problem.sigma * B_;
  noise_step_.bottomRightCorner(ds_, ds_) = SymmetricSquareRoot(problem.W);
  initial_root_ = SymmetricSquareRoot(problem.S0);
}

double LogJRecursion::LogJ(const Eigen::MatrixXd& K) const {
  if (K.rows() != da_ || K.cols() != ds_) throw std::invalid_argument("K has the wrong size");
  if (ds_ == 2 && da_ == 1) {
    return Recurse<Eigen::Matrix3d>(ds_, da_, horizon_, kappa_, gamma_, A_, B_, Q_, C_, m0_,
                                    noise_step_, initial_root_, K);
  }
  return Recurse<Small>(ds_, da_, horizon_, kappa_, gamma_, A_, B_, Q_, C_, m0_, noise_step_,
                        initial_root_, K);
}

double ExactLogJByRecursion(const LinearGaussianProblem& problem) {
  return LogJRecursion(problem).LogJ(problem.K);
}

}  // namespace bps::testing
