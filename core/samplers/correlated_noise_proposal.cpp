#include "samplers/correlated_noise_proposal.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace bps {

CorrelatedNoiseProposal::CorrelatedNoiseProposal(std::unique_ptr<Proposal> theta_proposal,
                                                 std::shared_ptr<AuxiliaryNoise> noise, double rho)
    : theta_proposal_(std::move(theta_proposal)), noise_(std::move(noise)), rho_(rho) {
  if (!theta_proposal_ || !noise_) {
    throw std::invalid_argument("CorrelatedNoiseProposal: no theta proposal or no noise");
  }
  if (!(rho >= 0.0 && rho < 1.0)) {
    throw std::invalid_argument("rho: must be in [0, 1), got " + std::to_string(rho));
  }
  innovation_sd_ = std::sqrt(1.0 - rho * rho);
}

void CorrelatedNoiseProposal::Reset(const Eigen::VectorXd& initial_theta) {
  theta_proposal_->Reset(initial_theta);
  noise_->current.clear();
  noise_->proposed.clear();
}

void CorrelatedNoiseProposal::Propose(const Eigen::VectorXd& current, Rng& rng,
                                      Eigen::VectorXd* proposed) {
  if (noise_->current.empty()) {
    throw std::logic_error("CorrelatedNoiseProposal: u is drawn by the target's first call");
  }
  theta_proposal_->Propose(current, rng, proposed);
  const std::vector<double>& u = noise_->current;
  std::vector<double>& u_proposed = noise_->proposed;
  u_proposed.resize(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    u_proposed[i] = rho_ * u[i] + innovation_sd_ * StandardNormal(rng);
  }
}

double CorrelatedNoiseProposal::LogRatio(const Eigen::VectorXd& current,
                                         const Eigen::VectorXd& proposed) const {
  return theta_proposal_->LogRatio(current, proposed);
}

void CorrelatedNoiseProposal::Observe(const IterationInfo& info) {
  if (info.accepted) noise_->current.swap(noise_->proposed);
  theta_proposal_->Observe(info);
}

std::string CorrelatedNoiseProposal::SaveState() const {
  // Line 1: "correlated-noise <rho> <count>"; line 2: u; the rest: the theta proposal's state.
  std::ostringstream out;
  out << std::hexfloat << "correlated-noise " << rho_ << ' ' << noise_->current.size() << '\n';
  for (double value : noise_->current) out << value << ' ';
  out << '\n' << theta_proposal_->SaveState();
  return out.str();
}

void CorrelatedNoiseProposal::RestoreState(const std::string& state) {
  std::istringstream in(state);
  std::string tag, rho_text;
  std::size_t count = 0;
  in >> tag >> rho_text >> count;
  if (!in || tag != "correlated-noise") {
    throw std::invalid_argument("correlated-noise proposal state: unreadable header");
  }
  // hexfloat extraction is unreliable in libstdc++; strtod reads the hexadecimal form exactly.
  auto read_double = [&in](double* value) {
    std::string word;
    if (!(in >> word)) return false;
    char* end = nullptr;
    *value = std::strtod(word.c_str(), &end);
    return end != word.c_str() && *end == '\0';
  };
  char* end = nullptr;
  const double rho = std::strtod(rho_text.c_str(), &end);
  if (*end != '\0' || rho != rho_) {
    throw std::invalid_argument("correlated-noise proposal state: saved with rho " + rho_text +
                                ", this chain has another rho");
  }
  std::vector<double> u(count);
  for (double& value : u) {
    if (!read_double(&value)) {
      throw std::invalid_argument("correlated-noise proposal state: u is cut short");
    }
  }
  std::string rest_of_line;  // the end of line 2 (or, for an empty u, line 1's end and line 2)
  in.ignore(1);
  std::getline(in, rest_of_line);
  std::ostringstream rest;
  rest << in.rdbuf();
  theta_proposal_->RestoreState(rest.str());
  noise_->current = std::move(u);
  noise_->proposed.clear();
}

}  // namespace bps
