#include "experiment/types/descriptors.h"

#include "experiment/types/registry.h"

namespace bps {

std::optional<Eigen::MatrixXd> PlantType::DefaultProposalCov(const PolicyType&) const {
  return std::nullopt;
}

bool AlgorithmType::SetCount(AlgorithmSpec&, const std::string&, int) const { return false; }

int AlgorithmSpec::iterations() const { return internal::FindAlgorithmType(type()).iterations(*this); }

void AlgorithmSpec::set_iterations(int count) {
  internal::FindAlgorithmType(type()).set_iterations(*this, count);
}

}  // namespace bps
