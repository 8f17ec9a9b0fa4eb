#pragma once
/// Correlated pseudo-marginal MH (Deligiannidis, Doucet and Pitt 2018; issue 12) as a proposal
/// strategy: it wraps the proposal of theta (the random walk or adaptive MCMC) and moves the
/// estimator's auxiliary normals u with it by a Crank-Nicolson step
///   u' = rho u + sqrt(1 - rho^2) eps,  eps ~ N(0, I),
/// so that theta' and u' are accepted or rejected together. The step is reversible with respect
/// to N(0, I), the prior of u, so it adds no Hastings term: the ratio is the theta proposal's.
/// With rho near 1 the estimates at theta and theta' share most of their randomness, their
/// log-ratio has a small variance, and the chain accepts far more often than ordinary PMMH
/// (rho = 0 would redraw u afresh, which is ordinary PMMH; the experiment layer then does not
/// use this class at all).

#include <memory>
#include <string>

#include "samplers/auxiliary_noise.h"
#include "samplers/proposal.h"

namespace bps {

class CorrelatedNoiseProposal final : public Proposal {
 public:
  /// rho in [0, 1); `theta_proposal` and `noise` not null; throws std::invalid_argument.
  CorrelatedNoiseProposal(std::unique_ptr<Proposal> theta_proposal,
                          std::shared_ptr<AuxiliaryNoise> noise, double rho);

  /// Resets the theta proposal and forgets u: the target's first call draws it afresh.
  void Reset(const Eigen::VectorXd& initial_theta) override;
  /// theta' from the theta proposal, then u' into the shared noise (one normal per entry of u,
  /// after theta's draws). Throws std::logic_error before the target has drawn u.
  void Propose(const Eigen::VectorXd& current, Rng& rng, Eigen::VectorXd* proposed) override;
  bool is_symmetric() const override { return theta_proposal_->is_symmetric(); }
  double LogRatio(const Eigen::VectorXd& current, const Eigen::VectorXd& proposed) const override;
  /// An accepted proposal makes u' the current u; then the theta proposal observes.
  void Observe(const IterationInfo& info) override;
  /// rho, u and the theta proposal's state, exactly (hexadecimal doubles).
  std::string SaveState() const override;
  void RestoreState(const std::string& state) override;

  const Proposal& theta_proposal() const { return *theta_proposal_; }
  double rho() const { return rho_; }

 private:
  std::unique_ptr<Proposal> theta_proposal_;
  std::shared_ptr<AuxiliaryNoise> noise_;
  double rho_;
  double innovation_sd_;  // sqrt(1 - rho^2)
};

}  // namespace bps
