// The correlated pseudo-marginal proposal (samplers/correlated_noise_proposal.h): its
// Crank-Nicolson move keeps N(0, I) the distribution of u and correlates successive u by rho;
// an accepted proposal makes u' current, a rejected one keeps u; it passes theta's proposal
// through unchanged (draws, symmetry, Hastings ratio); a saved and restored state continues
// bit for bit, the adaptive proposal inside included; bad input is refused by name. Through
// MetropolisHastings with a log-target that reads u exactly as the particle filter's does, the
// chain on (theta, u) targets the right marginal of theta.

#include <QTest>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "samplers/adaptive_metropolis.h"
#include "samplers/correlated_noise_proposal.h"
#include "samplers/gaussian_random_walk.h"
#include "samplers/metropolis_hastings.h"
#include "support/statistics.h"

namespace bps {
namespace {

std::unique_ptr<Proposal> Walk(double variance) {
  return std::make_unique<GaussianRandomWalk>(Eigen::MatrixXd::Identity(1, 1) * variance);
}

IterationInfo Info(const Eigen::VectorXd& current, const Eigen::VectorXd& proposed,
                   bool accepted, int iteration) {
  return IterationInfo{0, iteration, current, proposed, 0.0, accepted, false};
}

}  // namespace

class CorrelatedNoiseProposalTest : public QObject {
  Q_OBJECT

 private slots:
  void moveKeepsNormalsAndCorrelatesByRho() {
    // Every move accepted: u_k is an AR(1) chain, stationary N(0, 1) per entry with lag-one
    // correlation rho. 400 entries x 1000 moves at rho = 0.9. The entries are independent
    // chains, so each statistic's time average per entry is one independent draw, and the SE
    // is the sd of the 400 entry averages / sqrt(400): no batch length to choose. The pooled
    // mean, E u^2 and E u_k u_(k-1) within 4 SE of 0, 1 and rho.
    const double rho = 0.9;
    const int entries = 400;
    const int moves = 1000;
    auto noise = std::make_shared<AuxiliaryNoise>();
    CorrelatedNoiseProposal proposal(Walk(1.0), noise, rho);
    Rng rng(7);
    noise->current.resize(entries);
    for (double& value : noise->current) value = StandardNormal(rng);
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(1), proposed;
    std::vector<double> means(entries, 0.0), squares(entries, 0.0), lagged(entries, 0.0);
    for (int move = 1; move <= moves; ++move) {
      const std::vector<double> before = noise->current;
      proposal.Propose(theta, rng, &proposed);
      proposal.Observe(Info(theta, proposed, true, move));
      for (int i = 0; i < entries; ++i) {
        means[i] += noise->current[i] / moves;
        squares[i] += noise->current[i] * noise->current[i] / moves;
        lagged[i] += noise->current[i] * before[i] / moves;
      }
    }
    const testing::SampleMoments mean = testing::Moments(means);
    const testing::SampleMoments square = testing::Moments(squares);
    const testing::SampleMoments lag = testing::Moments(lagged);
    qInfo("mean %.4f (SE %.4f), E u^2 %.4f (SE %.4f), E u u_prev %.4f (SE %.4f)", mean.mean,
          mean.standard_error, square.mean, square.standard_error, lag.mean, lag.standard_error);
    QVERIFY(std::abs(mean.mean) < 4.0 * mean.standard_error);
    QVERIFY(std::abs(square.mean - 1.0) < 4.0 * square.standard_error);
    QVERIFY(std::abs(lag.mean - rho) < 4.0 * lag.standard_error);
  }

  void rejectedProposalKeepsU() {
    auto noise = std::make_shared<AuxiliaryNoise>();
    CorrelatedNoiseProposal proposal(Walk(1.0), noise, 0.5);
    noise->current = {1.0, -2.0, 3.0};
    Rng rng(1);
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(1), proposed;
    proposal.Propose(theta, rng, &proposed);
    const std::vector<double> moved = noise->proposed;
    QVERIFY(moved != noise->current);
    proposal.Observe(Info(theta, proposed, false, 1));
    QCOMPARE(noise->current, (std::vector<double>{1.0, -2.0, 3.0}));
    proposal.Propose(theta, rng, &proposed);
    const std::vector<double> second_move = noise->proposed;
    proposal.Observe(Info(theta, proposed, true, 2));
    QCOMPARE(noise->current, second_move);  // u' became current
  }

  void thetaProposalPassesThrough() {
    // theta' is the wrapped walk's draw from the same generator state (u' is drawn after it).
    auto noise = std::make_shared<AuxiliaryNoise>();
    noise->current = {0.5};
    CorrelatedNoiseProposal proposal(Walk(4.0), noise, 0.99);
    GaussianRandomWalk walk(Eigen::MatrixXd::Identity(1, 1) * 4.0);
    Rng a(9), b(9);
    Eigen::VectorXd theta = Eigen::VectorXd::Constant(1, 2.0), from_wrapper, from_walk;
    proposal.Propose(theta, a, &from_wrapper);
    walk.Propose(theta, b, &from_walk);
    QCOMPARE(from_wrapper[0], from_walk[0]);
    QVERIFY(proposal.is_symmetric());
    QCOMPARE(proposal.LogRatio(theta, from_wrapper), 0.0);
  }

  void saveAndRestoreContinueBitForBit() {
    // Adaptive inside: its state travels with u. Two proposals driven alike after the restore
    // give the same theta' and u' bits.
    AdaptiveMetropolisOptions options;
    options.pre_run = 3;
    auto make = [&options](std::shared_ptr<AuxiliaryNoise> noise) {
      return std::make_unique<CorrelatedNoiseProposal>(
          std::make_unique<AdaptiveMetropolis>(Eigen::MatrixXd::Identity(2, 2), options), noise,
          0.95);
    };
    auto noise = std::make_shared<AuxiliaryNoise>();
    auto original = make(noise);
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(2), proposed;
    original->Reset(theta);
    Rng rng(4);
    noise->current = {0.1, -0.2, 1.0 / 3.0, 1e-300};
    for (int k = 1; k <= 10; ++k) {
      original->Propose(theta, rng, &proposed);
      original->Observe(IterationInfo{0, k, theta, proposed, -0.1, k % 2 == 0, false});
      if (k % 2 == 0) theta = proposed;
    }
    const std::string state = original->SaveState();
    auto restored_noise = std::make_shared<AuxiliaryNoise>();
    auto restored = make(restored_noise);
    restored->Reset(Eigen::VectorXd::Zero(2));
    restored->RestoreState(state);
    QCOMPARE(restored_noise->current, noise->current);
    Rng rng_a = rng, rng_b = rng;
    Eigen::VectorXd a, b;
    original->Propose(theta, rng_a, &a);
    restored->Propose(theta, rng_b, &b);
    QCOMPARE(a, b);
    QCOMPARE(restored_noise->proposed, noise->proposed);
    // A state of another rho, or cut short, is refused by name.
    auto other = std::make_unique<CorrelatedNoiseProposal>(
        std::make_unique<AdaptiveMetropolis>(Eigen::MatrixXd::Identity(2, 2), options),
        std::make_shared<AuxiliaryNoise>(), 0.5);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, other->RestoreState(state));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             restored->RestoreState(state.substr(0, state.find('\n') + 5)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, restored->RestoreState("nonsense"));
  }

  void badInputIsRefused() {
    auto noise = std::make_shared<AuxiliaryNoise>();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             CorrelatedNoiseProposal(Walk(1.0), noise, 1.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             CorrelatedNoiseProposal(Walk(1.0), noise, -0.1));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             CorrelatedNoiseProposal(Walk(1.0), nullptr, 0.5));
    CorrelatedNoiseProposal proposal(Walk(1.0), noise, 0.5);
    Rng rng(1);
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(1), proposed;
    // Before the target drew u there is nothing to move.
    QVERIFY_THROWS_EXCEPTION(std::logic_error, proposal.Propose(theta, rng, &proposed));
  }

  void chainOnThetaAndUTargetsTheMarginal() {
    // A toy pseudo-marginal target: J_hat(theta, u) = exp(theta u_1 - theta^2 / 2) is
    // unbiased for J(theta) = 1 (E exp(theta Z - theta^2/2) = 1), so the marginal of theta
    // is the prior N(0, 1) for every rho, though the estimate is as noisy as theta is large.
    // The log-target reads u as MakeCorrelatedPmmhLogTarget does (current at the first call,
    // proposed after). 200,000 iterations at rho = 0.9 and 0.99: mean and variance of theta
    // within 4 batch-means SE of 0 and 1.
    for (const double rho : {0.9, 0.99}) {
      auto noise = std::make_shared<AuxiliaryNoise>();
      AbortableLogTarget target = [noise](const Eigen::VectorXd& theta, Rng& rng) {
        if (noise->current.empty()) {
          noise->current = {StandardNormal(rng)};
          return LogTargetResult{theta[0] * noise->current[0] - 0.5 * theta[0] * theta[0], false};
        }
        return LogTargetResult{theta[0] * noise->proposed[0] - 0.5 * theta[0] * theta[0], false};
      };
      MetropolisHastingsOptions options;
      options.iterations = 200000;
      options.prior_mean = Eigen::VectorXd::Zero(1);
      options.prior_cov = Eigen::MatrixXd::Identity(1, 1);
      options.initial_theta = Eigen::VectorXd::Zero(1);
      MetropolisHastings chain(options, target,
                               std::make_unique<CorrelatedNoiseProposal>(Walk(1.0), noise, rho),
                               17);
      chain.Initialize();
      while (!chain.done()) chain.Step();
      std::vector<double> theta, square;
      for (std::size_t i = 1000; i < chain.samples().size(); ++i) {
        theta.push_back(chain.samples()[i].theta[0]);
        square.push_back(theta.back() * theta.back());
      }
      const double mean = testing::Moments(theta).mean;
      const double second = testing::Moments(square).mean;
      const double mean_se = testing::BatchMeansStandardError(theta);
      const double second_se = testing::BatchMeansStandardError(square);
      qInfo("rho %.2f: mean %.4f (SE %.4f), E theta^2 %.4f (SE %.4f), acceptance %.3f", rho,
            mean, mean_se, second, second_se,
            static_cast<double>(chain.accepted_count()) / options.iterations);
      QVERIFY(std::abs(mean) < 4.0 * mean_se);
      QVERIFY(std::abs(second - 1.0) < 4.0 * second_se);
    }
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::CorrelatedNoiseProposalTest)
#include "correlated_noise_proposal_test.moc"
