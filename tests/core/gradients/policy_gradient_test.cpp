// PolicyGradient (core/gradients/policy_gradient.h): eNAC run to convergence on a linear-Gaussian
// problem reaches the best stationary linear policy (found here by maximising the closed-form
// E[R]); the update rules and the record of each Step(); options rejected with the field's
// name; plants that produce NaN or overflow never poison theta; the same seed gives the same
// history.

#include <QTest>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "gradients/policy_gradient.h"
#include "plants/linear_gaussian.h"
#include "policies/linear_gaussian_policy.h"
#include "rewards/interval_reward.h"
#include "rewards/quadratic_reward.h"
#include "rollout/episode.h"
#include "support/linear_gaussian_exact.h"
#include "support/linear_gaussian_gradient.h"
#include "support/test_plants.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;
using testing::LinearGaussianRollout;

// ds = 2, da = 1, n = 20, an unstable open loop (eigenvalue 1.1): from theta = 0 E[R] is
// -197.7, against -7.535 at the best linear gain (about (-1.126, -0.517)).
LinearGaussianProblem LearningProblem() {
  LinearGaussianProblem p;
  p.A.resize(2, 2);
  p.A << 1.1, 0.2, 0.0, 0.8;
  p.B.resize(2, 1);
  p.B << 0.5, 1.0;
  p.W = Eigen::Vector2d(0.01, 0.01).asDiagonal();
  p.m0 = Eigen::Vector2d(1.0, -0.5);
  p.S0 = Eigen::Vector2d(0.1, 0.1).asDiagonal();
  p.K = Eigen::MatrixXd::Zero(1, 2);
  p.sigma = 0.5;
  p.Q = Eigen::Vector2d(1.0, 0.5).asDiagonal();
  p.C = Eigen::MatrixXd::Constant(1, 1, 0.1);
  p.horizon = 20;
  p.gamma = 0.95;
  return p;
}

PolicyGradientOptions LearningOptions(const LinearGaussianProblem& problem) {
  PolicyGradientOptions options;
  options.method = GradientMethod::kEnac;
  options.iterations = 30;
  options.episodes = 20;
  options.step_rule = StepRule::kNormalised;
  options.eps = 1e-3;
  options.initial_theta = problem.theta();
  return options;
}

std::vector<GradientIterate> Run(PolicyGradient& learner) {
  learner.Initialize();
  while (!learner.done()) learner.Step();
  return learner.history();
}

bool SameHistory(const std::vector<GradientIterate>& a, const std::vector<GradientIterate>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].iteration != b[i].iteration || a[i].theta != b[i].theta ||
        a[i].average_return != b[i].average_return || a[i].gradient != b[i].gradient ||
        a[i].step_size != b[i].step_size || a[i].skipped != b[i].skipped) {
      return false;
    }
  }
  return true;
}

// A linear Gaussian policy whose score is NaN: the worst a policy or plant can hand the
// estimators, to prove the learner's guard.
class NanScorePolicy final : public Policy {
 public:
  NanScorePolicy() : inner_(1, 1, 0.5) {}
  int parameter_dim() const override { return 1; }
  int state_dim() const override { return 1; }
  int action_dim() const override { return 1; }
  double noise_sd() const override { return inner_.noise_sd(); }
  void Mean(const double* theta, const double* s, double* a) const override {
    inner_.Mean(theta, s, a);
  }
  void AccumulateGradLogDensity(const double*, const double*, const double*,
                                double* grad) const override {
    grad[0] += std::numeric_limits<double>::quiet_NaN();
  }

 private:
  LinearGaussianPolicy inner_;
};

const GradientMethod kMethods[] = {GradientMethod::kReinforce, GradientMethod::kGpomdp,
                                   GradientMethod::kEnac};

}  // namespace

class PolicyGradientTest : public QObject {
  Q_OBJECT

 private slots:
  void enacConvergesToBestLinearPolicy_data();
  void enacConvergesToBestLinearPolicy();
  void stepRecordsAndUpdateRules();
  void optionsRejectedWithFieldName();
  void constructorChecksModel();
  void nanPlantNeverPoisonsTheta();
  void nonFiniteGradientSkipsTheUpdate();
  void overflowingPlantKeepsThetaFinite();
  void sameSeedSameHistory();
};

void PolicyGradientTest::enacConvergesToBestLinearPolicy_data() {
  QTest::addColumn<bool>("normalised");
  QTest::addColumn<double>("rate");  // eps for the normalised step, alpha for the fixed one
  QTest::addColumn<int>("iterations");
  // 50 episodes per batch; 100 or 200 batches, about 0.03 s per run.
  QTest::newRow("normalised eps=1e-3") << true << 1e-3 << 100;
  QTest::newRow("fixed alpha=0.05") << false << 0.05 << 200;
}

void PolicyGradientTest::enacConvergesToBestLinearPolicy() {
  // SPEC.md 6 item 3 and issue 3: eNAC run to convergence reaches E[R] within 2% of the best
  // stationary linear policy. The best is found from the closed form (damped Newton on the
  // exact gradient, checked by its gradient norm); the learner's final theta is judged by the
  // same closed form, so the only randomness is the learner's. 2% is the criterion;
  // five seeds each (the measured gaps are 0.05-0.4%).
  QFETCH(bool, normalised);
  QFETCH(double, rate);
  QFETCH(int, iterations);
  const LinearGaussianProblem problem = LearningProblem();
  const LinearGaussianRollout rollout(problem);
  const testing::ExpectedReturnMaximum best = testing::MaximiseExpectedReturn(problem);
  QVERIFY2(best.gradient_norm < 1e-8, qPrintable(QString::number(best.gradient_norm)));
  const double start = testing::ExactExpectedReturn(problem);
  qInfo("best linear gain (%.4f, %.4f): E[R] = %.5f; at theta_0: %.3f", best.theta[0],
        best.theta[1], best.value, start);
  QVERIFY(start < 1.02 * best.value);  // the start is far outside the 2% band (best < 0)

  PolicyGradientOptions options = LearningOptions(problem);
  options.iterations = iterations;
  options.episodes = 50;
  options.step_rule = normalised ? StepRule::kNormalised : StepRule::kFixed;
  options.eps = rate;
  options.learning_rate = rate;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    PolicyGradient learner(rollout.model(), options, seed);
    Run(learner);
    const double reached = testing::ExactExpectedReturn(problem.WithTheta(learner.theta()));
    const double gap = (best.value - reached) / std::abs(best.value);
    qInfo("seed %d: theta (%.4f, %.4f), E[R] %.5f, %.3f%% below the best",
          static_cast<int>(seed), learner.theta()[0], learner.theta()[1], reached, 100.0 * gap);
    // The maximiser must not be beaten (else it found a poorer local maximum): rounding only.
    QVERIFY(reached <= best.value + 1e-9 * std::abs(best.value));
    QVERIFY2(gap < 0.02, qPrintable(QString::asprintf("seed %d: gap %.3f%%",
                                                      static_cast<int>(seed), 100.0 * gap)));
    QCOMPARE(learner.skipped_updates(), 0);
  }
}

void PolicyGradientTest::stepRecordsAndUpdateRules() {
  const LinearGaussianProblem problem = LearningProblem();
  const LinearGaussianRollout rollout(problem);
  const EpisodeModel model = rollout.model();
  for (GradientMethod method : kMethods) {
    for (StepRule rule : {StepRule::kNormalised, StepRule::kFixed}) {
      PolicyGradientOptions options = LearningOptions(problem);
      options.method = method;
      options.step_rule = rule;
      options.iterations = 5;
      options.learning_rate = 1e-3;
      PolicyGradient learner(model, options, 77);
      QVERIFY_THROWS_EXCEPTION(std::logic_error, learner.Step());  // before Initialize
      learner.Initialize();
      QCOMPARE(learner.iterations_done(), 0);  // no iteration 0 is recorded
      QVERIFY(learner.theta() == options.initial_theta);
      while (!learner.done()) learner.Step();
      QVERIFY_THROWS_EXCEPTION(std::logic_error, learner.Step());  // after the last
      const std::vector<GradientIterate>& history = learner.history();
      QCOMPARE(static_cast<int>(history.size()), options.iterations);
      QVERIFY(history.front().theta == options.initial_theta);
      for (std::size_t i = 0; i < history.size(); ++i) {
        const GradientIterate& it = history[i];
        QCOMPARE(it.iteration, static_cast<int>(i) + 1);
        QVERIFY(!it.skipped && it.gradient.allFinite());
        const Eigen::VectorXd next =
            i + 1 < history.size() ? history[i + 1].theta : learner.theta();
        // theta_{i+1} = theta_i + alpha g_i, the same floating-point expression.
        QVERIFY(next == it.theta + it.step_size * it.gradient);
        if (rule == StepRule::kFixed) {
          QCOMPARE(it.step_size, options.learning_rate);
        } else {
          // The normalised step has length sqrt(eps) (rounding of a norm: 1e-12).
          QVERIFY(std::abs((next - it.theta).norm() - std::sqrt(options.eps)) <= 1e-12);
        }
      }
      // Iteration 1's batch is the first `episodes` episodes of Rng(seed): its average return
      // is the mean of as many RunEpisode returns (the same draws, see episode_batch.h).
      Rng rng(77);
      double total = 0.0;
      for (int e = 0; e < options.episodes; ++e) {
        total += RunEpisode(model, options.initial_theta.data(), rng).discounted_return;
      }
      QVERIFY(std::abs(history.front().average_return - total / options.episodes) <=
              1e-12 * std::abs(total / options.episodes));
    }
  }
}

void PolicyGradientTest::optionsRejectedWithFieldName() {
  const LinearGaussianProblem problem = LearningProblem();
  const PolicyGradientOptions good = LearningOptions(problem);
  std::string error;
  QVERIFY2(good.IsValid(&error), error.c_str());
  QVERIFY(good.IsValid(nullptr));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* field;
    PolicyGradientOptions options;
  };
  std::vector<Case> cases;
  auto with = [&](const char* field, auto change) {
    PolicyGradientOptions options = good;
    change(options);
    cases.push_back({field, options});
  };
  with("iterations", [](PolicyGradientOptions& o) { o.iterations = 0; });
  with("iterations", [](PolicyGradientOptions& o) { o.iterations = -3; });
  with("episodes", [](PolicyGradientOptions& o) { o.episodes = 0; });
  for (double bad : {0.0, -1.0, nan, inf}) {
    with("learning_rate", [bad](PolicyGradientOptions& o) {
      o.step_rule = StepRule::kFixed;
      o.learning_rate = bad;
    });
    with("eps", [bad](PolicyGradientOptions& o) {
      o.step_rule = StepRule::kNormalised;
      o.eps = bad;
    });
  }
  with("initial_theta", [](PolicyGradientOptions& o) { o.initial_theta.resize(0); });
  with("initial_theta", [nan](PolicyGradientOptions& o) { o.initial_theta[1] = nan; });
  with("method", [](PolicyGradientOptions& o) { o.method = static_cast<GradientMethod>(7); });
  with("baseline", [](PolicyGradientOptions& o) { o.baseline = static_cast<Baseline>(5); });
  with("step_rule", [](PolicyGradientOptions& o) { o.step_rule = static_cast<StepRule>(9); });
  const LinearGaussianRollout rollout(problem);
  for (const Case& c : cases) {
    error.clear();
    QVERIFY(!c.options.IsValid(&error));
    QVERIFY(!c.options.IsValid(nullptr));
    // "field: must be ..., got ...": the field first, then the allowed range.
    QVERIFY2(error.rfind(std::string(c.field) + ": ", 0) == 0, error.c_str());
    QVERIFY2(error.find("must") != std::string::npos || error.find("has a") != std::string::npos,
             error.c_str());
    qInfo("%s", error.c_str());
    try {
      PolicyGradient learner(rollout.model(), c.options, 1);
      QFAIL("the constructor accepted invalid options");
    } catch (const std::invalid_argument& e) {
      QCOMPARE(std::string(e.what()), error);
    }
  }
  PolicyGradientOptions episodes = good;
  episodes.episodes = 0;
  episodes.IsValid(&error);
  QCOMPARE(error, std::string("episodes: must be >= 1, got 0"));
  PolicyGradientOptions rate = good;
  rate.step_rule = StepRule::kFixed;
  rate.learning_rate = -1.0;
  rate.IsValid(&error);
  QCOMPARE(error, std::string("learning_rate: must be a finite number > 0, got -1"));
  // The rule's unused field is never read, so it is not checked (as in the experiment layer).
  rate.step_rule = StepRule::kNormalised;
  QVERIFY(rate.IsValid(nullptr));
  PolicyGradientOptions eps = good;
  eps.step_rule = StepRule::kFixed;
  eps.eps = nan;
  QVERIFY(eps.IsValid(nullptr));
}

void PolicyGradientTest::constructorChecksModel() {
  const LinearGaussianProblem problem = LearningProblem();
  const LinearGaussianRollout rollout(problem);
  PolicyGradientOptions options = LearningOptions(problem);
  options.initial_theta = Eigen::VectorXd::Zero(3);  // the policy has 2 parameters
  try {
    PolicyGradient learner(rollout.model(), options, 1);
    QFAIL("accepted a theta of the wrong size");
  } catch (const std::invalid_argument& e) {
    QVERIFY2(std::string(e.what()).rfind("initial_theta: ", 0) == 0, e.what());
  }
  const LinearGaussianPolicy noiseless(2, 1, 0.0);
  EpisodeModel model = rollout.model();
  model.policy = &noiseless;
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                           PolicyGradient(model, LearningOptions(problem), 1));
}

void PolicyGradientTest::nanPlantNeverPoisonsTheta() {
  // NanAfterPlant's state turns NaN at step 4: a plant failure, with a terminating reward
  // (quadratic) and a non-terminating one (interval: the failure reward for every remaining
  // step). Every method, both baselines: no crash, finite records, finite theta throughout.
  const testing::NanAfterPlant plant(1.0, 0.9, 0.5, 4);
  const LinearGaussianPolicy policy(2, 1, 0.5);
  const QuadraticReward quadratic(Eigen::Vector2d(1.0, 0.0).asDiagonal(),
                                  Eigen::MatrixXd::Constant(1, 1, 0.1), StateBox{}, -1e8);
  const IntervalReward interval(StateBox{{{0, -5.0, 5.0}}}, -10.0);
  for (const Reward* reward :
       {static_cast<const Reward*>(&quadratic), static_cast<const Reward*>(&interval)}) {
    const EpisodeModel model{&plant, &policy, reward, 10, 0.95, 1.0};
    for (GradientMethod method : kMethods) {
      for (Baseline baseline : {Baseline::kOptimal, Baseline::kNone}) {
        for (StepRule rule : {StepRule::kNormalised, StepRule::kFixed}) {
          PolicyGradientOptions options;
          options.method = method;
          options.baseline = baseline;
          options.step_rule = rule;
          options.iterations = 10;
          options.episodes = 8;
          options.learning_rate = 1e-3;
          options.initial_theta = Eigen::Vector2d(-0.2, 0.0);
          PolicyGradient learner(model, options, 5);
          Run(learner);
          QVERIFY(learner.theta().allFinite());
          for (const GradientIterate& it : learner.history()) {
            QVERIFY(it.theta.allFinite());
            QVERIFY(std::isfinite(it.average_return));
            QVERIFY(std::isfinite(it.step_size));
          }
        }
      }
    }
  }
}

void PolicyGradientTest::nonFiniteGradientSkipsTheUpdate() {
  // A NaN score makes every estimate NaN: each update is skipped, counted, recorded with
  // step size 0, and theta stays at its initial value.
  LinearGaussianProblem problem;
  problem.A = Eigen::MatrixXd::Constant(1, 1, 0.9);
  problem.B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  problem.W = Eigen::MatrixXd::Constant(1, 1, 0.01);
  problem.m0 = Eigen::VectorXd::Constant(1, 1.0);
  problem.S0 = Eigen::MatrixXd::Constant(1, 1, 0.1);
  problem.K = Eigen::MatrixXd::Constant(1, 1, -0.2);
  problem.sigma = 0.5;
  problem.Q = Eigen::MatrixXd::Constant(1, 1, 1.0);
  problem.C = Eigen::MatrixXd::Constant(1, 1, 0.1);
  const LinearGaussianRollout rollout(problem);
  const NanScorePolicy policy;
  EpisodeModel model = rollout.model();
  model.policy = &policy;
  for (GradientMethod method : kMethods) {
    for (StepRule rule : {StepRule::kNormalised, StepRule::kFixed}) {
      PolicyGradientOptions options;
      options.method = method;
      options.step_rule = rule;
      options.iterations = 4;
      options.episodes = 5;
      options.initial_theta = problem.theta();
      PolicyGradient learner(model, options, 3);
      Run(learner);
      QCOMPARE(learner.skipped_updates(), options.iterations);
      QVERIFY(learner.theta() == options.initial_theta);
      for (const GradientIterate& it : learner.history()) {
        QVERIFY(it.skipped);
        QCOMPARE(it.step_size, 0.0);
        QVERIFY(!it.gradient.allFinite());
        QVERIFY(std::isfinite(it.average_return));
      }
    }
  }
}

void PolicyGradientTest::overflowingPlantKeepsThetaFinite() {
  // A plant that diverges without failing until the state overflows: s_{t+1} = 1e120 s_t + a_t,
  // so the scores reach 1e240 and their squares (the REINFORCE and GPOMDP baselines) overflow
  // to inf/inf = NaN. Whatever the method, theta stays finite; the optimal-baseline runs must
  // have skipped (that is the overflow path being exercised).
  LinearGaussianParameters parameters;
  parameters.A = Eigen::MatrixXd::Constant(1, 1, 1e120);
  parameters.B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  parameters.W = Eigen::MatrixXd::Zero(1, 1);
  parameters.m0 = Eigen::VectorXd::Constant(1, 1.0);
  parameters.S0 = Eigen::MatrixXd::Zero(1, 1);
  const LinearGaussianPlant plant(parameters);
  const LinearGaussianPolicy policy(1, 1, 1.0);
  const IntervalReward interval(StateBox{}, -10.0);  // no region: only the plant can fail
  const EpisodeModel model{&plant, &policy, &interval, 6, 0.99, 1.0};
  for (GradientMethod method : kMethods) {
    for (Baseline baseline : {Baseline::kOptimal, Baseline::kNone}) {
      for (StepRule rule : {StepRule::kNormalised, StepRule::kFixed}) {
        PolicyGradientOptions options;
        options.method = method;
        options.baseline = baseline;
        options.step_rule = rule;
        options.iterations = 3;
        options.episodes = 4;
        options.initial_theta = Eigen::VectorXd::Zero(1);
        PolicyGradient learner(model, options, 8);
        Run(learner);
        QVERIFY(learner.theta().allFinite());
        for (const GradientIterate& it : learner.history()) QVERIFY(it.theta.allFinite());
        if (method != GradientMethod::kEnac && baseline == Baseline::kOptimal) {
          QVERIFY(learner.skipped_updates() > 0);
        }
      }
    }
  }
}

void PolicyGradientTest::sameSeedSameHistory() {
  const LinearGaussianProblem problem = LearningProblem();
  const LinearGaussianRollout rollout(problem);
  for (GradientMethod method : kMethods) {
    PolicyGradientOptions options = LearningOptions(problem);
    options.method = method;
    options.iterations = 15;
    PolicyGradient first(rollout.model(), options, 2024);
    PolicyGradient second(rollout.model(), options, 2024);
    PolicyGradient other(rollout.model(), options, 2025);
    const std::vector<GradientIterate> a = Run(first);
    QVERIFY(SameHistory(a, Run(second)));
    QVERIFY(!SameHistory(a, Run(other)));
    // Initialize() restarts the run from its seed: a second run repeats the first exactly.
    QVERIFY(SameHistory(a, Run(first)));
    QVERIFY(first.theta() == second.theta());
  }
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PolicyGradientTest)
#include "policy_gradient_test.moc"
