#include "samplers/proposal.h"

namespace bps {

void Proposal::Reset(const Eigen::VectorXd& /*initial_theta*/) {}

double Proposal::LogRatio(const Eigen::VectorXd& /*current*/,
                          const Eigen::VectorXd& /*proposed*/) const {
  return 0.0;
}

void Proposal::Observe(const IterationInfo& /*info*/) {}

}  // namespace bps
