// PMMH over a device that aborts some episodes (e-stop, link lost): an aborted estimate is no
// decision. The iteration keeps the chain's state and its stored log J_hat bit for bit, is
// marked aborted and counted, is reported to the proposal as neither accepted nor rejected, and
// the chain carries on normally afterwards.

#include <QTest>

#include <cmath>
#include <limits>
#include <memory>
#include <set>

#include "core/rollout/fake_episode_source.h"
#include "filters/particle_filter.h"
#include "samplers/gaussian_random_walk.h"
#include "samplers/metropolis_hastings.h"
#include "support/linear_gaussian_exact.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;
using testing::LinearGaussianRollout;
using testing::ScriptedDeviceSource;

// The sampler test's scalar problem: s_{t+1} = s_t + 0.5 u_t + w_t, u_t = theta s_t + 0.3 e_t,
// n = 10, kappa = 0.5 (N = 1 mixes).
LinearGaussianProblem ScalarProblem() { return testing::ScalarSamplerProblem(); }

MetropolisHastingsOptions ScalarOptions(int iterations) {
  MetropolisHastingsOptions options;
  options.iterations = iterations;
  options.proposal_cov = Eigen::MatrixXd::Constant(1, 1, 1.5 * 1.5);
  options.prior_mean = Eigen::VectorXd::Constant(1, 0.0);
  options.prior_cov = Eigen::MatrixXd::Constant(1, 1, 1.0);
  options.initial_theta = Eigen::VectorXd::Constant(1, 0.0);
  return options;
}

// Counts what Observe is told.
class CountingWalk final : public Proposal {
 public:
  explicit CountingWalk(const Eigen::MatrixXd& cov) : walk_(cov) {}
  void Propose(const Eigen::VectorXd& current, Rng& rng, Eigen::VectorXd* proposed) override {
    walk_.Propose(current, rng, proposed);
  }
  bool is_symmetric() const override { return true; }
  void Observe(const IterationInfo& info) override {
    if (info.aborted) {
      ++aborted;
      if (info.accepted) ++aborted_and_accepted;
      if (!std::isnan(info.log_acceptance_ratio)) ++aborted_with_ratio;
    } else if (info.accepted) {
      ++accepted;
    } else {
      ++rejected;
    }
  }
  int aborted = 0, accepted = 0, rejected = 0, aborted_and_accepted = 0, aborted_with_ratio = 0;

 private:
  GaussianRandomWalk walk_;
};

// A PMMH chain (N = 1, Alg. 10/11) on the scripted device; calls are 0 (the initial state),
// then one per iteration.
struct DeviceChain {
  DeviceChain(std::set<int> aborted_calls, int iterations)
      : rollout(ScalarProblem()), device(rollout.model(), std::move(aborted_calls)) {
    ParticleFilterOptions filter_options;
    filter_options.particles = 1;
    auto filter = std::make_shared<ParticleFilter>(device, ScalarProblem().kappa, filter_options);
    const MetropolisHastingsOptions options = ScalarOptions(iterations);
    auto owned = std::make_unique<CountingWalk>(options.proposal_cov);
    proposal = owned.get();
    chain = std::make_unique<MetropolisHastings>(options, MakePmmhLogTarget(filter),
                                                 std::move(owned), 17);
    chain->Initialize();
    while (!chain->done()) chain->Step();
  }
  LinearGaussianRollout rollout;
  ScriptedDeviceSource device;
  CountingWalk* proposal = nullptr;
  std::unique_ptr<MetropolisHastings> chain;
};

}  // namespace

class AbortedEstimateTest : public QObject {
  Q_OBJECT

 private slots:
  void abortedIterationKeepsStateAndEstimate();
  void abortedInitialEstimateAcceptsFirstFiniteProposal();
  void noAbortsSameChainAsSimulatedFilter();
};

void AbortedEstimateTest::abortedIterationKeepsStateAndEstimate() {
  const std::set<int> aborted_calls = {3, 4, 10, 57, 58, 59};
  const int iterations = 400;
  DeviceChain run(aborted_calls, iterations);
  const MetropolisHastings& chain = *run.chain;
  const std::vector<ChainSample>& samples = chain.samples();
  QCOMPARE(run.device.calls(), iterations + 1);
  QCOMPARE(chain.aborted_count(), static_cast<int>(aborted_calls.size()));
  QCOMPARE(chain.nan_count(), 0);
  QVERIFY(!samples[0].aborted);
  int accepted = 0;
  for (int i = 1; i <= iterations; ++i) {
    const bool expect_abort = aborted_calls.count(i) > 0;
    QCOMPARE(samples[i].aborted, expect_abort);
    QCOMPARE(samples[i].iteration, i);
    if (expect_abort) {
      QVERIFY(!samples[i].accepted);
      QVERIFY(samples[i].theta == samples[i - 1].theta);
      QCOMPARE(samples[i].log_j_hat, samples[i - 1].log_j_hat);  // bit for bit
      QCOMPARE(samples[i].log_prior, samples[i - 1].log_prior);
    }
    accepted += samples[i].accepted;
  }
  QCOMPARE(chain.accepted_count(), accepted);
  // Later iterations continue normally: the chain still moves after the last abort.
  int accepted_after = 0;
  for (int i = 60; i <= iterations; ++i) accepted_after += samples[i].accepted;
  QVERIFY(accepted_after > 0);
  // Observe: aborted iterations are neither accepted nor rejected, and carry no ratio.
  QCOMPARE(run.proposal->aborted, static_cast<int>(aborted_calls.size()));
  QCOMPARE(run.proposal->aborted_and_accepted, 0);
  QCOMPARE(run.proposal->aborted_with_ratio, 0);
  QCOMPARE(run.proposal->accepted, accepted);
  QCOMPARE(run.proposal->rejected, iterations - accepted - chain.aborted_count());
  // The summary's acceptance is over decided iterations only.
  const ChainSummary summary = chain.Summarize(0.0);
  QCOMPARE(summary.aborted, chain.aborted_count());
  QCOMPARE(summary.acceptance_rate,
           static_cast<double>(accepted) / (iterations - chain.aborted_count()));
}

void AbortedEstimateTest::abortedInitialEstimateAcceptsFirstFiniteProposal() {
  DeviceChain run({0}, 20);
  const std::vector<ChainSample>& samples = run.chain->samples();
  QVERIFY(samples[0].aborted);
  QCOMPARE(samples[0].log_j_hat, -std::numeric_limits<double>::infinity());
  QCOMPARE(run.chain->aborted_count(), 1);
  // Rewards are finite, so the first proposal's estimate is finite and is accepted.
  QVERIFY(samples[1].accepted);
  QVERIFY(std::isfinite(samples[1].log_j_hat));
  QCOMPARE(run.chain->Summarize(0.0).aborted, 0);  // iteration 0 is no iteration
}

void AbortedEstimateTest::noAbortsSameChainAsSimulatedFilter() {
  // The device path with nothing aborted is the simulated N = 1 chain, bit for bit: the device
  // runs RunEpisode on the same draws and the sampler's arithmetic is the same.
  DeviceChain run({}, 300);
  const LinearGaussianRollout rollout(ScalarProblem());
  ParticleFilterOptions filter_options;
  filter_options.particles = 1;
  auto filter = std::make_shared<ParticleFilter>(rollout.model(), filter_options);
  MetropolisHastings simulated(
      ScalarOptions(300),
      [filter](const Eigen::VectorXd& theta, Rng& rng) {
        return filter->EstimateLogJ(theta.data(), rng);
      },
      17);
  simulated.Initialize();
  while (!simulated.done()) simulated.Step();
  for (std::size_t i = 0; i < simulated.samples().size(); ++i) {
    QVERIFY(simulated.samples()[i].theta == run.chain->samples()[i].theta);
    QCOMPARE(simulated.samples()[i].log_j_hat, run.chain->samples()[i].log_j_hat);
    QCOMPARE(simulated.samples()[i].accepted, run.chain->samples()[i].accepted);
  }
  QCOMPARE(run.chain->aborted_count(), 0);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::AbortedEstimateTest)
#include "aborted_estimate_test.moc"
