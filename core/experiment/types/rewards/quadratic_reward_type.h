#pragma once
/// The quadratic rewards in an experiment file (SPEC.md 5): "reward": {"type": "quadratic",
/// "Q", "C", "failure"}, r = -(s^T Q s + a^T C a) (eq. 5.13), and {"type": "bounded_quadratic",
/// "Q", "C", "box", "failure"}, the same inside the box and `failure` with the end of the
/// episode outside (eqs. 5.18, 5.19, 6.1). failure defaults to -1e8 (a plant failure ends
/// either); Q, C and the box default to the plant's task values and are required where the
/// plant has none.

#include <vector>

#include <Eigen/Core>

#include "experiment/types/rewards/box_spec.h"

namespace bps {

class RewardType;
const RewardType& QuadraticRewardType();
const RewardType& BoundedQuadraticRewardType();

struct QuadraticRewardSpec {
  Eigen::MatrixXd Q;  ///< ds x ds, symmetric positive semi-definite
  Eigen::MatrixXd C;  ///< da x da, symmetric positive semi-definite
  double failure = -1e8;
};

struct BoundedQuadraticRewardSpec {
  Eigen::MatrixXd Q;
  Eigen::MatrixXd C;
  std::vector<BoxBoundSpec> box;  ///< at least one bound
  double failure = -1e8;
};

}  // namespace bps
