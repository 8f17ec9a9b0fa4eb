#include "math/spd_check.h"

#include <algorithm>
#include <sstream>

#include <Eigen/Cholesky>

namespace bps {

std::string SpdProblem(const Eigen::MatrixXd& matrix, int d) {
  std::ostringstream problem;
  if (matrix.rows() != d || matrix.cols() != d) {
    problem << "expected a " << d << "x" << d << " matrix, got " << matrix.rows() << "x"
            << matrix.cols();
  } else if (!matrix.allFinite()) {
    problem << "has a non-finite entry";
  } else if ((matrix - matrix.transpose()).cwiseAbs().maxCoeff() >
             1e-12 * std::max(1.0, matrix.cwiseAbs().maxCoeff())) {
    problem << "is not symmetric";
  } else if (Eigen::LLT<Eigen::MatrixXd>(matrix).info() != Eigen::Success) {
    problem << "is not positive definite";
  }
  return problem.str();
}

}  // namespace bps
