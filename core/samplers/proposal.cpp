#include "samplers/proposal.h"

#include <stdexcept>

namespace bps {

void Proposal::Reset(const Eigen::VectorXd& /*initial_theta*/) {}

double Proposal::LogRatio(const Eigen::VectorXd& /*current*/,
                          const Eigen::VectorXd& /*proposed*/) const {
  return 0.0;
}

void Proposal::Observe(const IterationInfo& /*info*/) {}

std::string Proposal::SaveState() const { return ""; }

void Proposal::RestoreState(const std::string& state) {
  if (!state.empty()) {
    throw std::invalid_argument("proposal state: this proposal keeps no state, got '" +
                                state.substr(0, 40) + "'");
  }
}

}  // namespace bps
