// The MH proposal as a strategy (samplers/proposal.h). An asymmetric proposal with its Hastings
// correction must leave the exact posterior invariant, and the same proposal without the
// correction must visibly not (so the test can fail); the default proposal must give the chain
// of the sampler before proposals were pluggable, bit for bit; the chain index and the Observe
// hook must see every iteration.
//
// The target: log J(theta) = -(theta - 1)^2 / (2 * 0.5^2) with the prior N(0, 1), so the
// posterior is N(0.8, 1/5) exactly (precisions 4 + 1, mean 4 * 1 / 5).

#include <QTest>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "samplers/gaussian_random_walk.h"
#include "samplers/metropolis_hastings.h"
#include "samplers/proposal.h"
#include "support/statistics.h"

namespace bps {
namespace {

constexpr double kPosteriorMean = 0.8;
constexpr double kPosteriorVariance = 0.2;

double LogLikelihood(const Eigen::VectorXd& theta, Rng&) {
  const double z = (theta[0] - 1.0) / 0.5;
  return -0.5 * z * z;
}

MetropolisHastingsOptions ScalarOptions(int iterations) {
  MetropolisHastingsOptions options;
  options.iterations = iterations;
  options.proposal_cov = Eigen::MatrixXd::Constant(1, 1, 1.0);
  options.prior_mean = Eigen::VectorXd::Constant(1, 0.0);
  options.prior_cov = Eigen::MatrixXd::Constant(1, 1, 1.0);
  options.initial_theta = Eigen::VectorXd::Constant(1, 0.0);
  return options;
}

// The independence sampler q(theta' | theta) = N(theta'; 0.5, 1): asymmetric, so the Hastings
// term log q(theta) - log q(theta') is needed. `claim_symmetric` drops it, which makes the
// chain's stationary law proportional to pi(theta) q(theta) instead: N(0.75, 1/6).
class IndependenceProposal final : public Proposal {
 public:
  explicit IndependenceProposal(bool claim_symmetric = false)
      : claim_symmetric_(claim_symmetric) {}
  void Propose(const Eigen::VectorXd& current, Rng& rng, Eigen::VectorXd* proposed) override {
    proposed->resize(current.size());
    (*proposed)[0] = kCentre + StandardNormal(rng);
  }
  bool is_symmetric() const override { return claim_symmetric_; }
  double LogRatio(const Eigen::VectorXd& current, const Eigen::VectorXd& proposed) const override {
    return LogQ(current[0]) - LogQ(proposed[0]);
  }

 private:
  static constexpr double kCentre = 0.5;
  static double LogQ(double x) { return -0.5 * (x - kCentre) * (x - kCentre); }
  bool claim_symmetric_;
};

// Records what the sampler tells it; proposes as the Gaussian random walk does.
class RecordingProposal final : public Proposal {
 public:
  explicit RecordingProposal(const Eigen::MatrixXd& cov) : walk_(cov) {}
  void Reset(const Eigen::VectorXd& initial_theta) override {
    ++resets;
    infos.clear();
    reset_theta = initial_theta;
  }
  void Propose(const Eigen::VectorXd& current, Rng& rng, Eigen::VectorXd* proposed) override {
    walk_.Propose(current, rng, proposed);
  }
  bool is_symmetric() const override { return true; }
  void Observe(const IterationInfo& info) override {
    infos.push_back({info.chain, info.iteration, info.accepted, info.aborted, info.current[0],
                     info.proposed[0], info.log_acceptance_ratio});
  }

  struct Seen {
    int chain, iteration;
    bool accepted, aborted;
    double current, proposed, log_ratio;
  };
  std::vector<Seen> infos;
  int resets = 0;
  Eigen::VectorXd reset_theta;

 private:
  GaussianRandomWalk walk_;
};

void RunChain(MetropolisHastings& chain) {
  chain.Initialize();
  while (!chain.done()) chain.Step();
}

std::vector<double> Draws(const MetropolisHastings& chain, int first) {
  std::vector<double> values;
  for (std::size_t i = first; i < chain.samples().size(); ++i) {
    values.push_back(chain.samples()[i].theta[0]);
  }
  return values;
}

// FNV-1a over every sample's theta, log J_hat, log prior and accepted flag.
std::uint64_t ChainHash(const std::vector<ChainSample>& samples) {
  std::uint64_t hash = 1469598103934665603ull;
  auto mix = [&hash](double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    for (int i = 0; i < 8; ++i) {
      hash ^= (bits >> (8 * i)) & 0xff;
      hash *= 1099511628211ull;
    }
  };
  for (const ChainSample& s : samples) {
    for (int k = 0; k < s.theta.size(); ++k) mix(s.theta[k]);
    mix(s.log_j_hat);
    mix(s.log_prior);
    mix(s.accepted ? 1.0 : 0.0);
  }
  return hash;
}

// A 2-D chain with a noisy target (draws interleaved with the proposal's) and a full proposal
// covariance: every part of the default step's arithmetic and draw order shows in its hash.
MetropolisHastings PinnedChain(std::unique_ptr<Proposal> proposal) {
  MetropolisHastingsOptions o;
  o.iterations = 2000;
  o.proposal_cov.resize(2, 2);
  o.proposal_cov << 0.5, 0.2, 0.2, 0.3;
  o.prior_mean = Eigen::Vector2d(0.5, -0.5);
  o.prior_cov.resize(2, 2);
  o.prior_cov << 2.0, 0.3, 0.3, 1.0;
  o.initial_theta = Eigen::Vector2d(1.0, 1.0);
  LogTarget target = [](const Eigen::VectorXd& t, Rng& rng) {
    return -0.5 * (t - Eigen::Vector2d(1.0, -1.0)).squaredNorm() + 0.3 * StandardNormal(rng);
  };
  if (proposal) return MetropolisHastings(o, target, std::move(proposal), 42);
  return MetropolisHastings(o, target, 42);
}

}  // namespace

class ProposalTest : public QObject {
  Q_OBJECT

 private slots:
  void asymmetricProposalWithLogRatioRecoversPosterior();
  void asymmetricProposalWithoutLogRatioIsBiased();
  void defaultProposalChainIsPinned();
  void explicitRandomWalkIsTheDefault();
  void observeSeesEveryIterationWithChainIndex();
  void customProposalNeedsNoProposalCov();
};

void ProposalTest::asymmetricProposalWithLogRatioRecoversPosterior() {
  const int iterations = 40000;
  MetropolisHastings chain(ScalarOptions(iterations), LogLikelihood,
                           std::make_unique<IndependenceProposal>(), 31);
  RunChain(chain);
  const std::vector<double> draws = Draws(chain, 100);
  std::vector<double> squares;
  for (double x : draws) squares.push_back((x - kPosteriorMean) * (x - kPosteriorMean));
  const double mean = testing::Moments(draws).mean;
  const double variance = testing::Moments(squares).mean;
  // 4 batch-means standard errors of the chain (correlated draws), fixed seed.
  const double mean_se = testing::BatchMeansStandardError(draws);
  const double variance_se = testing::BatchMeansStandardError(squares);
  qInfo("mean %.4f (exact %.4f, SE %.4f), variance %.4f (exact %.4f, SE %.4f)", mean,
        kPosteriorMean, mean_se, variance, kPosteriorVariance, variance_se);
  QVERIFY(std::abs(mean - kPosteriorMean) < 4.0 * mean_se);
  QVERIFY(std::abs(variance - kPosteriorVariance) < 4.0 * variance_se);
}

void ProposalTest::asymmetricProposalWithoutLogRatioIsBiased() {
  // Without the Hastings term the chain targets pi q: N(0.75, 1/6). It must be found there
  // (within 4 SE) and not at the posterior's 0.8, or the test above proves nothing.
  const int iterations = 40000;
  MetropolisHastings chain(ScalarOptions(iterations), LogLikelihood,
                           std::make_unique<IndependenceProposal>(true), 31);
  RunChain(chain);
  const std::vector<double> draws = Draws(chain, 100);
  const double mean = testing::Moments(draws).mean;
  const double se = testing::BatchMeansStandardError(draws);
  qInfo("uncorrected mean %.4f (pi q: 0.75, pi: 0.8, SE %.4f)", mean, se);
  QVERIFY(std::abs(mean - 0.75) < 4.0 * se);
  QVERIFY(std::abs(mean - kPosteriorMean) > 8.0 * se);
}

void ProposalTest::defaultProposalChainIsPinned() {
  // The hash and last state of PinnedChain computed with the sampler as it was before the
  // proposal became a strategy (commit aa63d46): the default chain must not move a bit.
  MetropolisHastings chain = PinnedChain(nullptr);
  RunChain(chain);
  QCOMPARE(chain.accepted_count(), 1163);
  QCOMPARE(ChainHash(chain.samples()), std::uint64_t{0x25bc2ec657e1b114ull});
  QCOMPARE(chain.samples().back().theta[0], 0x1.2ea6b43f56646p-2);
  QCOMPARE(chain.samples().back().theta[1], 0x1.c548bf8692bfp-5);
  QCOMPARE(chain.samples().back().log_j_hat, -0x1.cdbff46ce19a5p-1);
}

void ProposalTest::explicitRandomWalkIsTheDefault() {
  Eigen::MatrixXd cov(2, 2);
  cov << 0.5, 0.2, 0.2, 0.3;
  MetropolisHastings defaulted = PinnedChain(nullptr);
  MetropolisHastings explicit_walk = PinnedChain(std::make_unique<GaussianRandomWalk>(cov));
  RunChain(defaulted);
  RunChain(explicit_walk);
  QCOMPARE(ChainHash(explicit_walk.samples()), ChainHash(defaulted.samples()));
  QVERIFY(explicit_walk.proposal().is_symmetric());
}

void ProposalTest::observeSeesEveryIterationWithChainIndex() {
  MetropolisHastingsOptions options = ScalarOptions(500);
  options.chain = 3;
  auto owned = std::make_unique<RecordingProposal>(options.proposal_cov);
  RecordingProposal* proposal = owned.get();
  MetropolisHastings chain(options, LogLikelihood, std::move(owned), 8);
  QCOMPARE(chain.chain(), 3);
  RunChain(chain);
  QCOMPARE(proposal->resets, 1);
  QCOMPARE(proposal->reset_theta[0], 0.0);
  QCOMPARE(static_cast<int>(proposal->infos.size()), 500);
  const std::vector<ChainSample>& samples = chain.samples();
  for (const ChainSample& sample : samples) QCOMPARE(sample.chain, 3);
  for (int i = 1; i <= 500; ++i) {
    const auto& seen = proposal->infos[i - 1];
    QCOMPARE(seen.chain, 3);
    QCOMPARE(seen.iteration, i);
    QCOMPARE(seen.accepted, samples[i].accepted);
    QVERIFY(!seen.aborted);
    QCOMPARE(seen.current, samples[i - 1].theta[0]);
    if (seen.accepted) QCOMPARE(seen.proposed, samples[i].theta[0]);
    // The reported ratio is the chain's: target plus prior difference (symmetric q).
    Rng unused(0);
    const Eigen::VectorXd proposed = Eigen::VectorXd::Constant(1, seen.proposed);
    const double expected = LogLikelihood(proposed, unused) + chain.LogPrior(proposed) -
                            samples[i - 1].log_j_hat - samples[i - 1].log_prior;
    QVERIFY(std::abs(seen.log_ratio - expected) <= 1e-12 * std::max(1.0, std::abs(expected)));
  }
  QCOMPARE(chain.Summarize(0.0).chain, 3);
}

void ProposalTest::customProposalNeedsNoProposalCov() {
  MetropolisHastingsOptions options = ScalarOptions(10);
  options.proposal_cov.resize(0, 0);
  std::string error;
  QVERIFY(!options.IsValid(&error));  // the default proposal needs it
  MetropolisHastings chain(options, LogLikelihood, std::make_unique<IndependenceProposal>(), 1);
  RunChain(chain);
  QCOMPARE(chain.iterations_done(), 10);
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MetropolisHastings(options, LogLikelihood, 1));
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                           MetropolisHastings(options, LogLikelihood, nullptr, 1));
  options.chain = -1;
  options.proposal_cov = Eigen::MatrixXd::Constant(1, 1, 1.0);
  QVERIFY(!options.IsValid(&error));
  QVERIFY2(QString::fromStdString(error).contains("chain"), error.c_str());
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ProposalTest)
#include "proposal_test.moc"
