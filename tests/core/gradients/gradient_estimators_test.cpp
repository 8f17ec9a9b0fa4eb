// The estimators of core/gradients/gradient_estimators.h (thesis Alg. 1-3, SPEC.md 6 items 1-3)
// on small hand-made batches whose estimates are worked out by hand in the comments: the
// per-component optimal baselines, GPOMDP's per-step baselines with episodes of different
// lengths, the 0/0 guard, eNAC's least squares (exact data, the minimum-norm solution when
// under-determined), and the error cases. The statistical tests are in
// gradient_statistics_test.cpp.

#include <QTest>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "gradients/gradient_estimators.h"

namespace bps {
namespace {

// An episode from its per-step cumulative scores (T rows of d) and discounted rewards (T).
GradientEpisode MakeEpisode(const std::vector<double>& cumulative,
                            const std::vector<double>& discounted_rewards) {
  GradientEpisode episode;
  episode.cumulative_grad_log = cumulative;
  episode.discounted_rewards = discounted_rewards;
  for (double r : discounted_rewards) episode.discounted_return += r;
  return episode;
}

// Hand arithmetic is exact in binary up to a few roundings of the divisions: 1e-14.
void CompareVectors(const Eigen::VectorXd& got, const Eigen::VectorXd& expected) {
  QCOMPARE(got.size(), expected.size());
  for (Eigen::Index k = 0; k < got.size(); ++k) {
    QVERIFY2(std::abs(got[k] - expected[k]) <= 1e-14 * (1.0 + std::abs(expected[k])),
             qPrintable(QString::asprintf("component %d: %.17g, expected %.17g",
                                          static_cast<int>(k), got[k], expected[k])));
  }
}

// Three one-step episodes, d = 2: G = (1, 0), (-1, 2), (2, 0); R = -2, -4, -1.
std::vector<GradientEpisode> OneStepBatch() {
  return {MakeEpisode({1.0, 0.0}, {-2.0}), MakeEpisode({-1.0, 2.0}, {-4.0}),
          MakeEpisode({2.0, 0.0}, {-1.0})};
}

}  // namespace

class GradientEstimatorsTest : public QObject {
  Q_OBJECT

 private slots:
  void reinforceByHand();
  void gpomdpWithEpisodesOfDifferentLengthsByHand();
  void oneStepEpisodesMakeGpomdpReinforce();
  void zeroScoreComponentHasZeroBaseline();
  void enacRecoversExactLinearReturns();
  void enacUnderdeterminedGivesMinimumNorm();
  void enacNonFiniteScoresGiveNonFiniteGradient();
  void namesRoundTrip();
  void badInputsThrow();
};

void GradientEstimatorsTest::reinforceByHand() {
  const std::vector<GradientEpisode> batch = OneStepBatch();
  // No baseline: g = 1/3 sum G R = 1/3 (1*-2 + -1*-4 + 2*-1, 2*-4) = (0, -8/3).
  CompareVectors(EstimateGradient(GradientMethod::kReinforce, Baseline::kNone, batch, 2),
                 Eigen::Vector2d(0.0, -8.0 / 3.0));
  // Optimal baseline (eq. 3.15, per component):
  //   b_1 = (1*-2 + 1*-4 + 4*-1) / (1 + 1 + 4) = -5/3,   b_2 = (4*-4) / 4 = -4;
  //   g_1 = 1/3 (1 (-2 + 5/3) - 1 (-4 + 5/3) + 2 (-1 + 5/3)) = 1/3 (-1/3 + 7/3 + 4/3) = 10/9,
  //   g_2 = 1/3 (2 (-4 + 4)) = 0.
  CompareVectors(EstimateGradient(GradientMethod::kReinforce, Baseline::kOptimal, batch, 2),
                 Eigen::Vector2d(10.0 / 9.0, 0.0));
}

void GradientEstimatorsTest::gpomdpWithEpisodesOfDifferentLengthsByHand() {
  // d = 1. Episode 1 runs 3 steps: C = (1, 3, 2), gamma^(j-1) r_j = (-1, -2, -3). Episode 2
  // fails and ends at step 1: C = (2), r = (-4).
  const std::vector<GradientEpisode> batch = {MakeEpisode({1.0, 3.0, 2.0}, {-1.0, -2.0, -3.0}),
                                              MakeEpisode({2.0}, {-4.0})};
  // No baseline: g = 1/2 sum_e sum_j C r = 1/2 ((-1 - 6 - 6) + (-8)) = -21/2.
  CompareVectors(EstimateGradient(GradientMethod::kGpomdp, Baseline::kNone, batch, 1),
                 Eigen::VectorXd::Constant(1, -10.5));
  // Per-step baselines. After its end episode 2 earns 0 with its score frozen at C = 2 (the
  // stopped sum; gradient_estimators.cpp says why):
  //   j = 1: b = (1*-1 + 4*-4) / (1 + 4) = -17/5; sum C r - b sum C = -9 + 51/5 = 6/5;
  //   j = 2: b = (9*-2 + 4*0) / (9 + 4) = -18/13; -6 + (18/13) 5 = 12/13;
  //   j = 3: b = (4*-3 + 4*0) / (4 + 4) = -3/2; -6 + (3/2) 4 = 0;
  //   g = 1/2 (6/5 + 12/13) = 69/65.
  CompareVectors(EstimateGradient(GradientMethod::kGpomdp, Baseline::kOptimal, batch, 1),
                 Eigen::VectorXd::Constant(1, 69.0 / 65.0));
  // REINFORCE on the same batch: G = (2, 2), R = (-6, -4); no baseline g = (-12 - 8) / 2 = -10;
  // b = (4*-6 + 4*-4) / 8 = -5, g = (2 (-6 + 5) + 2 (-4 + 5)) / 2 = 0.
  CompareVectors(EstimateGradient(GradientMethod::kReinforce, Baseline::kNone, batch, 1),
                 Eigen::VectorXd::Constant(1, -10.0));
  CompareVectors(EstimateGradient(GradientMethod::kReinforce, Baseline::kOptimal, batch, 1),
                 Eigen::VectorXd::Constant(1, 0.0));
}

void GradientEstimatorsTest::oneStepEpisodesMakeGpomdpReinforce() {
  // With n = 1, C_e1 = G_e and r_e1 = R_e: Alg. 2 is Alg. 1, with and without baselines.
  const std::vector<GradientEpisode> batch = OneStepBatch();
  for (Baseline baseline : {Baseline::kNone, Baseline::kOptimal}) {
    CompareVectors(EstimateGradient(GradientMethod::kGpomdp, baseline, batch, 2),
                   EstimateGradient(GradientMethod::kReinforce, baseline, batch, 2));
  }
}

void GradientEstimatorsTest::zeroScoreComponentHasZeroBaseline() {
  // Component 2 has a zero score in every episode and step: its baseline is 0/0, taken as 0,
  // and its estimate is exactly 0 (not NaN); component 1 is unaffected.
  const std::vector<GradientEpisode> batch = {MakeEpisode({1.0, 0.0, 2.0, 0.0}, {-1.0, -1.0}),
                                              MakeEpisode({-1.0, 0.0}, {-3.0})};
  for (GradientMethod method : {GradientMethod::kReinforce, GradientMethod::kGpomdp}) {
    const Eigen::VectorXd g = EstimateGradient(method, Baseline::kOptimal, batch, 2);
    QVERIFY(g.allFinite());
    QCOMPARE(g[1], 0.0);
  }
  // REINFORCE component 1: G = (2, -1), R = (-2, -3); b = (4*-2 + 1*-3) / 5 = -11/5;
  // g = (2 (-2 + 11/5) - (-3 + 11/5)) / 2 = (2/5 + 4/5) / 2 = 3/5.
  CompareVectors(EstimateGradient(GradientMethod::kReinforce, Baseline::kOptimal, batch, 2),
                 Eigen::Vector2d(0.6, 0.0));
}

void GradientEstimatorsTest::enacRecoversExactLinearReturns() {
  // If R_e = G_e' w + v exactly, the least-squares solution is exact: eNAC returns w.
  const Eigen::Vector3d w(0.5, -2.0, 3.25);
  const double v = -7.0;
  Rng rng(5);
  std::vector<GradientEpisode> batch;
  for (int e = 0; e < 9; ++e) {
    // Two steps per episode; the totals are the last row.
    std::vector<double> cumulative(6);
    for (double& c : cumulative) c = StandardNormal(rng);
    const Eigen::Vector3d total(cumulative[3], cumulative[4], cumulative[5]);
    const double r = total.dot(w) + v;
    batch.push_back(MakeEpisode(cumulative, {0.25 * r, 0.75 * r}));
  }
  const Eigen::VectorXd got = EstimateGradient(GradientMethod::kEnac, Baseline::kOptimal, batch, 3);
  // A well-conditioned 9 x 4 least-squares problem: the residual is rounding, 1e-12.
  QVERIFY2((got - w).norm() <= 1e-12 * w.norm(),
           qPrintable(QString::asprintf("|w_hat - w| = %.3g", (got - w).norm())));
  // eNAC ignores the baseline argument (v plays its role).
  QVERIFY(EstimateGradient(GradientMethod::kEnac, Baseline::kNone, batch, 3) == got);
}

void GradientEstimatorsTest::enacUnderdeterminedGivesMinimumNorm() {
  // One episode, d = 2: psi = [G', 1] (1 x 3), an under-determined system whose minimum-norm
  // solution is psi' R / |psi|^2, so w = G R / (|G|^2 + 1). G = (1, 2), R = -6: w = (-1, -2).
  const std::vector<GradientEpisode> one = {MakeEpisode({1.0, 2.0}, {-6.0})};
  const Eigen::VectorXd got = EstimateGradient(GradientMethod::kEnac, Baseline::kOptimal, one, 2);
  QVERIFY2((got - Eigen::Vector2d(-1.0, -2.0)).norm() <= 1e-14 * 3.0,
           qPrintable(QString::asprintf("w = (%.17g, %.17g)", got[0], got[1])));
  // Collinear scores (rank 2 of 3 columns) still give a finite answer that fits the data.
  const std::vector<GradientEpisode> collinear = {MakeEpisode({1.0, 1.0}, {-1.0}),
                                                  MakeEpisode({2.0, 2.0}, {-3.0}),
                                                  MakeEpisode({3.0, 3.0}, {-5.0})};
  const Eigen::VectorXd w = EstimateGradient(GradientMethod::kEnac, Baseline::kOptimal,
                                             collinear, 2);
  QVERIFY(w.allFinite());
  // R = -2 (G_1 + G_2)/2 + 1 exactly; the minimum-norm w splits the weight equally: (-1, -1).
  QVERIFY2((w - Eigen::Vector2d(-1.0, -1.0)).norm() <= 1e-12,
           qPrintable(QString::asprintf("w = (%.17g, %.17g)", w[0], w[1])));
}

void GradientEstimatorsTest::enacNonFiniteScoresGiveNonFiniteGradient() {
  // A diverged rollout must not be hidden: the learner checks for a non-finite estimate.
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<GradientEpisode> batch = {MakeEpisode({inf, 1.0}, {-1.0}),
                                              MakeEpisode({1.0, 2.0}, {-3.0})};
  QVERIFY(!EstimateGradient(GradientMethod::kEnac, Baseline::kOptimal, batch, 2).allFinite());
}

void GradientEstimatorsTest::namesRoundTrip() {
  for (GradientMethod method :
       {GradientMethod::kReinforce, GradientMethod::kGpomdp, GradientMethod::kEnac}) {
    QVERIFY(ParseGradientMethod(GradientMethodName(method)) == std::optional(method));
  }
  for (Baseline baseline : {Baseline::kOptimal, Baseline::kNone}) {
    QVERIFY(ParseBaseline(BaselineName(baseline)) == std::optional(baseline));
  }
  QVERIFY(GradientMethodName(GradientMethod::kGpomdp) == "gpomdp");
  QVERIFY(BaselineName(Baseline::kOptimal) == "optimal");
  QVERIFY(!ParseGradientMethod("REINFORCE").has_value());
  QVERIFY(!ParseGradientMethod("").has_value());
  QVERIFY(!ParseBaseline("zero").has_value());
}

void GradientEstimatorsTest::badInputsThrow() {
  const std::vector<GradientEpisode> none;
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                           EstimateGradient(GradientMethod::kReinforce, Baseline::kNone, none, 2));
  // Rows of 2 entries read as d = 3: refused rather than read out of bounds.
  const std::vector<GradientEpisode> batch = OneStepBatch();
  for (GradientMethod method :
       {GradientMethod::kReinforce, GradientMethod::kGpomdp, GradientMethod::kEnac}) {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             EstimateGradient(method, Baseline::kNone, batch, 3));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             EstimateGradient(method, Baseline::kNone, batch, 0));
  }
  const std::vector<GradientEpisode> empty_episode = {GradientEpisode{}};
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                           EstimateGradient(GradientMethod::kGpomdp, Baseline::kNone,
                                            empty_episode, 1));
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::GradientEstimatorsTest)
#include "gradient_estimators_test.moc"
