// Adaptive PD (thesis Alg. 9): the exact MIT-rule step, the gain floor, gains that move the way
// that lowers the tracking cost on a double integrator, the stopping rules and bad options.

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <QtTest>

#include "algorithms/adaptive_pd.h"
#include "plants/linear_gaussian.h"
#include "policies/linear_gaussian_policy.h"
#include "policies/task_space_pd_policy.h"
#include "rewards/quadratic_reward.h"

namespace bps {

namespace {

constexpr double kDt = 0.01;  // s

// Two decoupled double integrators in error coordinates, s = (e_x, e_y, e_x_dot, e_y_dot): the
// action a is the commanded acceleration of the actual position, so e_dd = -a (reference at
// rest), integrated exactly over a step with a held. Noise-free, deterministic s_1 = m0.
LinearGaussianParameters DoubleIntegrator(const Eigen::Vector4d& m0) {
  LinearGaussianParameters p;
  p.A = Eigen::Matrix4d::Identity();
  p.A(0, 2) = p.A(1, 3) = kDt;
  p.B = Eigen::MatrixXd::Zero(4, 2);
  p.B(0, 0) = p.B(1, 1) = -0.5 * kDt * kDt;
  p.B(2, 0) = p.B(3, 1) = -kDt;
  p.W = Eigen::Matrix4d::Zero();
  p.m0 = m0;
  p.S0 = Eigen::Matrix4d::Zero();
  p.dt = kDt;
  return p;
}

TaskSpacePdParameters FourStates() {
  TaskSpacePdParameters p;
  p.state_dim = 4;
  p.error_indices = {0, 1, 2, 3};
  p.sigma = 1.0;
  return p;
}

// The plant, policy and reward of one test, kept alive together.
struct Model {
  explicit Model(const Eigen::Vector4d& m0, int horizon, StateBox region = {})
      : plant(DoubleIntegrator(m0)),
        policy(FourStates()),
        reward(Eigen::Matrix4d::Identity(), Eigen::Matrix2d::Zero(), region, -1e8) {
    episode.plant = &plant;
    episode.policy = &policy;
    episode.reward = &reward;
    episode.horizon = horizon;
    episode.gamma = 1.0;
  }
  LinearGaussianPlant plant;
  TaskSpacePdPolicy policy;
  QuadraticReward reward;
  EpisodeModel episode;
};

AdaptivePdOptions Options(const Eigen::Vector4d& theta) {
  AdaptivePdOptions options;
  options.initial_theta = theta;
  return options;
}

// The cost J of one run at fixed gains: eta so small that the gains cannot move.
double FixedGainCost(const Model& model, const Eigen::VectorXd& theta) {
  AdaptivePdOptions options = Options(theta);
  options.eta = 1e-300;
  options.max_iterations = 1;
  AdaptivePd fixed(model.episode, options, 1);
  fixed.Initialize();
  return fixed.Step().cost;
}

}  // namespace

class AdaptivePdTest : public QObject {
  Q_OBJECT

 private slots:
  void OneStepIsTheMitRule() {
    // One step from s_1 = (1 mm, -2 mm, 10 mm/s, 30 mm/s): in 0.1 mm units e = (10, -20) and
    // e_dot = (100, 300), so theta += eta (e_x^2, e_y^2, e_x e_x_dot, e_y e_y_dot) =
    // 0.001 (100, 400, 1000, -6000) = (0.1, 0.4, 1, -6); kd_y = 10 - 6 = 4.
    const Model model(Eigen::Vector4d(1e-3, -2e-3, 0.01, 0.03), 1);
    AdaptivePd adaptive(model.episode, Options(Eigen::Vector4d(50, 60, 20, 10)), 1);
    adaptive.Initialize();
    const AdaptivePdIterate& run = adaptive.Step();
    const Eigen::Vector4d expected(50.1, 60.4, 21.0, 4.0);
    // Rounding of a few products and sums: relative 1e-12 is generous.
    QVERIFY2((run.theta - expected).norm() < 1e-12 * expected.norm(),
             qPrintable(QString("%1 %2 %3 %4").arg(run.theta[0]).arg(run.theta[1])
                            .arg(run.theta[2]).arg(run.theta[3])));
    QCOMPARE(run.theta_start, Eigen::VectorXd(Eigen::Vector4d(50, 60, 20, 10)));
    // J = 1/2 |e|^2 dt in mm^2 s and the mean |e| in mm, over the one step.
    QVERIFY(std::abs(run.cost - 0.5 * 5.0 * kDt) < 1e-12);
    QVERIFY(std::abs(run.mean_abs_error - std::sqrt(5.0)) < 1e-12);
    QCOMPARE(adaptive.theta(), run.theta);
  }

  void GainFloorHoldsTheProjection() {
    // The same step with kd_y = 5 would give -1: the floor 0 stops it at 0.
    const Model model(Eigen::Vector4d(1e-3, -2e-3, 0.01, 0.03), 1);
    AdaptivePd adaptive(model.episode, Options(Eigen::Vector4d(50, 60, 20, 5)), 1);
    adaptive.Initialize();
    QCOMPARE(adaptive.Step().theta[3], 0.0);
  }

  void GainsMoveToLowerTheCost() {
    // An overdamped start (kd = 10 > sqrt(kp) = 2) from a 1 mm error at rest: the continuous
    // cost is J = e0^2 / 2 (kd / (2 kp) + 1 / (2 kd)), falling with kp and, while kd^2 > kp,
    // with kd too. The MIT rule must raise kp (e^2 > 0) and lower kd (the error decays
    // monotonically, e e_dot < 0), and the new gains must track better at fixed gains.
    const Model model(Eigen::Vector4d(1e-3, 1e-3, 0.0, 0.0), 500);
    const Eigen::Vector4d start(4.0, 4.0, 10.0, 10.0);
    AdaptivePdOptions options = Options(start);
    options.eta = 1e-4;
    options.epsilon = 0.0;
    options.delta = 0.0;
    options.max_iterations = 5;
    AdaptivePd adaptive(model.episode, options, 1);
    adaptive.Initialize();
    double previous_cost = INFINITY;
    Eigen::VectorXd previous = start;
    while (!adaptive.done()) {
      const AdaptivePdIterate& run = adaptive.Step();
      QVERIFY(run.theta[0] > previous[0] && run.theta[1] > previous[1]);  // kp up
      QVERIFY(run.theta[2] < previous[2] && run.theta[3] < previous[3]);  // kd down
      QVERIFY2(run.cost < previous_cost, qPrintable(QString::number(run.cost)));
      previous_cost = run.cost;
      previous = run.theta;
      QCOMPARE(run.failed_at, 0);
    }
    QVERIFY(adaptive.stop_reason() == AdaptivePdStop::kMaxIterations);
    QCOMPARE(adaptive.iterations_done(), 5);
    const double before = FixedGainCost(model, start);
    const double after = FixedGainCost(model, adaptive.theta());
    QVERIFY2(after < 0.9 * before, qPrintable(QString("%1 -> %2").arg(before).arg(after)));
    // Restarting repeats the run exactly.
    const Eigen::VectorXd first = adaptive.theta();
    adaptive.Initialize();
    while (!adaptive.done()) adaptive.Step();
    QCOMPARE(adaptive.theta(), first);
  }

  void StoppingRules() {
    const Model model(Eigen::Vector4d(1e-3, 1e-3, 0.0, 0.0), 200);
    const Eigen::Vector4d start(4.0, 4.0, 10.0, 10.0);
    const auto run = [&](double epsilon, double delta, int max_iterations) {
      AdaptivePdOptions options = Options(start);
      options.epsilon = epsilon;
      options.delta = delta;
      options.max_iterations = max_iterations;
      auto adaptive = std::make_unique<AdaptivePd>(model.episode, options, 1);
      adaptive->Initialize();
      while (!adaptive->done()) adaptive->Step();
      return adaptive;
    };
    // Any change is below a huge threshold: the rule fires at the first comparison, run 2.
    auto cost = run(1e9, 0.0, 50);
    QVERIFY(cost->stop_reason() == AdaptivePdStop::kCostSettled);
    QCOMPARE(cost->iterations_done(), 2);
    auto error = run(0.0, 1e9, 50);
    QVERIFY(error->stop_reason() == AdaptivePdStop::kErrorSettled);
    QCOMPARE(error->iterations_done(), 2);
    // Thresholds 0 never fire (|change| < 0 is impossible): the limit ends it.
    auto limit = run(0.0, 0.0, 4);
    QVERIFY(limit->stop_reason() == AdaptivePdStop::kMaxIterations);
    QCOMPARE(limit->iterations_done(), 4);
    QVERIFY_THROWS_EXCEPTION(std::logic_error, limit->Step());
    QCOMPARE(AdaptivePdStopName(AdaptivePdStop::kCostSettled), std::string("cost settled"));
  }

  void FailedRunStopsAndKeepsItsStartingGains() {
    // The reward's region allows |e_x| <= 0.5 mm; the run starts at 1 mm: step 1 fails.
    StateBox region;
    region.bounds.push_back({0, -5e-4, 5e-4});
    const Model model(Eigen::Vector4d(1e-3, 0.0, 0.0, 0.0), 100, region);
    const Eigen::Vector4d start(4.0, 4.0, 10.0, 10.0);
    AdaptivePd adaptive(model.episode, Options(start), 1);
    adaptive.Initialize();
    const AdaptivePdIterate& run = adaptive.Step();
    QCOMPARE(run.failed_at, 1);
    QCOMPARE(run.discounted_return, -1e8);
    QVERIFY(adaptive.done());
    QVERIFY(adaptive.stop_reason() == AdaptivePdStop::kFailed);
    QCOMPARE(adaptive.theta(), Eigen::VectorXd(start));
  }

  void BadOptionsAreRefusedByName() {
    const Eigen::Vector4d start(4.0, 4.0, 10.0, 10.0);
    const auto message = [](const AdaptivePdOptions& options) {
      std::string error;
      return options.IsValid(&error) ? std::string("valid") : error;
    };
    QCOMPARE(message(Options(start)), std::string("valid"));
    AdaptivePdOptions options = Options(start);
    options.eta = 0.0;
    QVERIFY(message(options).rfind("eta:", 0) == 0);
    options = Options(start);
    options.error_unit = -1.0;
    QVERIFY(message(options).rfind("error_unit:", 0) == 0);
    options = Options(start);
    options.epsilon = NAN;
    QVERIFY(message(options).rfind("epsilon:", 0) == 0);
    options = Options(start);
    options.max_iterations = 0;
    QVERIFY(message(options).rfind("max_iterations:", 0) == 0);
    options = Options(start);
    options.initial_theta = Eigen::Vector3d(1, 2, 3);
    QVERIFY(message(options).rfind("initial_theta:", 0) == 0);
    options = Options(start);
    options.gain_floor = 5.0;  // kp = 4 is below it
    QVERIFY(message(options).rfind("initial_theta[0]:", 0) == 0);

    const Model model(Eigen::Vector4d(1e-3, 0.0, 0.0, 0.0), 10);
    options = Options(start);
    options.eta = -1.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, AdaptivePd(model.episode, options, 1));
    // Adaptive PD needs the task-space PD policy (its error states and du/dtheta).
    const LinearGaussianPolicy linear(4, 2, 1.0);
    EpisodeModel other = model.episode;
    other.policy = &linear;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, AdaptivePd(other, Options(start), 1));
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::AdaptivePdTest)
#include "adaptive_pd_test.moc"
