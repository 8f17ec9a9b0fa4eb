// The linear-Gaussian test plant (SPEC.md 3.4) and the closed forms in
// tests/support/linear_gaussian_exact.h that the filter and sampler tests rely on: the plant's
// one-step law, the trajectory's joint Gaussian under the linear policy, and log J and E[R]
// against brute force and quadrature.

#include <QTest>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "plants/linear_gaussian.h"
#include "support/linear_gaussian_exact.h"
#include "support/statistics.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;

LinearGaussianParameters ThreeStateParameters() {
  LinearGaussianParameters p;
  p.A.resize(3, 3);
  p.A << 0.9, 0.2, 0.0, -0.1, 1.0, 0.3, 0.05, 0.0, 0.7;
  p.B.resize(3, 2);
  p.B << 0.0, 1.0, 0.5, 0.0, 0.2, -0.3;
  p.W.resize(3, 3);
  p.W << 0.04, 0.01, 0.0, 0.01, 0.09, -0.02, 0.0, -0.02, 0.01;
  p.m0 = Eigen::Vector3d(1.0, -0.5, 0.25);
  p.S0.resize(3, 3);
  p.S0 << 0.25, 0.05, 0.02, 0.05, 0.16, 0.0, 0.02, 0.0, 0.09;
  p.dt = 0.1;
  return p;
}

// Per-entry comparisons of sample moments against exact ones: each sample mean within `z`
// standard errors, the SE of a covariance entry from the sd of the centred products.
void CheckMoments(const std::vector<Eigen::VectorXd>& draws, const Eigen::VectorXd& mean,
                  const Eigen::MatrixXd& covariance, double z) {
  const int n = static_cast<int>(draws.size());
  const int d = static_cast<int>(mean.size());
  for (int i = 0; i < d; ++i) {
    std::vector<double> values(n);
    for (int r = 0; r < n; ++r) values[r] = draws[r][i];
    const testing::SampleMoments m = testing::Moments(values);
    const double se = std::sqrt(covariance(i, i) / n);
    QVERIFY2(std::abs(m.mean - mean[i]) <= z * se + 1e-12,
             qPrintable(QString::asprintf("mean[%d] %.6f vs %.6f, SE %.2g", i, m.mean, mean[i],
                                          se)));
  }
  for (int i = 0; i < d; ++i) {
    for (int j = i; j < d; ++j) {
      std::vector<double> products(n);
      for (int r = 0; r < n; ++r) products[r] = (draws[r][i] - mean[i]) * (draws[r][j] - mean[j]);
      const testing::SampleMoments m = testing::Moments(products);
      QVERIFY2(std::abs(m.mean - covariance(i, j)) <= z * m.standard_error + 1e-12,
               qPrintable(QString::asprintf("cov[%d][%d] %.6f vs %.6f, SE %.2g", i, j, m.mean,
                                            covariance(i, j), m.standard_error)));
    }
  }
}

// A two-state, one-action problem for the trajectory checks.
LinearGaussianProblem SmallProblem() {
  LinearGaussianProblem p;
  p.A.resize(2, 2);
  p.A << 1.0, 0.1, -0.05, 0.9;
  p.B.resize(2, 1);
  p.B << 0.0, 0.2;
  p.W.resize(2, 2);
  p.W << 0.01, 0.002, 0.002, 0.02;
  p.m0 = Eigen::Vector2d(0.8, -0.3);
  p.S0.resize(2, 2);
  p.S0 << 0.09, 0.02, 0.02, 0.04;
  p.K.resize(1, 2);
  p.K << -1.2, -0.7;
  p.sigma = 0.4;
  p.Q.resize(2, 2);
  p.Q << 1.0, 0.2, 0.2, 0.5;  // not diagonal: QuadraticReward's general branch
  p.C = Eigen::MatrixXd::Constant(1, 1, 0.3);
  p.horizon = 5;
  p.gamma = 0.9;
  p.kappa = 0.4;
  return p;
}

}  // namespace

class LinearGaussianTest : public QObject {
  Q_OBJECT

 private slots:
  void initialStateMoments();
  void secondStateMoments();
  void zeroNoiseIsDeterministic();
  void defaultStepBatchIsStepPerParticle();
  void badDimensionsThrow();
  void covarianceFactorReproducesCovariance();
  void trajectoryMomentsMatchJointGaussian();
  void expectedReturnMatchesSimulation();
  void logJScalarClosedForm();
  void logJAgainstQuadrature();
  void logJAgainstBruteForceGaussian();
  void logJSingularCovariance();
};

void LinearGaussianTest::initialStateMoments() {
  const LinearGaussianParameters p = ThreeStateParameters();
  const LinearGaussianPlant plant(p);
  Rng rng(1);
  std::vector<Eigen::VectorXd> draws(100000, Eigen::VectorXd(3));
  for (Eigen::VectorXd& s : draws) plant.SampleInitialState(s.data(), rng);
  // 3 means + 6 covariances: 4 SE each (false alarm ~ 9 * 6e-5).
  CheckMoments(draws, p.m0, p.S0, 4.0);
}

void LinearGaussianTest::secondStateMoments() {
  // s_2 = A s_1 + B a + w with a fixed action: N(A m0 + B a, A S0 A' + W).
  const LinearGaussianParameters p = ThreeStateParameters();
  const LinearGaussianPlant plant(p);
  const Eigen::Vector2d action(0.7, -1.1);
  Rng rng(2);
  std::vector<Eigen::VectorXd> draws(100000, Eigen::VectorXd(3));
  Eigen::VectorXd s1(3);
  for (Eigen::VectorXd& s2 : draws) {
    plant.SampleInitialState(s1.data(), rng);
    plant.Step(s1.data(), action.data(), s2.data(), rng);
  }
  CheckMoments(draws, p.A * p.m0 + p.B * action, p.A * p.S0 * p.A.transpose() + p.W, 4.0);
}

void LinearGaussianTest::zeroNoiseIsDeterministic() {
  LinearGaussianParameters p = ThreeStateParameters();
  p.W.setZero();
  p.S0.setZero();
  const LinearGaussianPlant plant(p);
  Rng rng(3);
  Eigen::VectorXd s(3), next(3);
  plant.SampleInitialState(s.data(), rng);
  QVERIFY((s - p.m0).cwiseAbs().maxCoeff() == 0.0);
  const Eigen::Vector2d a(0.3, 0.4);
  plant.Step(s.data(), a.data(), next.data(), rng);
  QVERIFY((next - (p.A * s + p.B * a)).cwiseAbs().maxCoeff() < 1e-15);
}

void LinearGaussianTest::defaultStepBatchIsStepPerParticle() {
  // Plant::StepBatch's default gathers each particle and calls Step in particle order, so with
  // equal seeds it reproduces a loop over Step exactly (structure-of-arrays layout).
  const LinearGaussianPlant plant(ThreeStateParameters());
  const int count = 13;
  Rng setup(4);
  std::vector<double> s(3 * count), a(2 * count), batch(3 * count);
  for (double& x : s) x = StandardNormal(setup);
  for (double& x : a) x = StandardNormal(setup);
  Rng batch_rng(5), loop_rng(5);
  plant.StepBatch(s.data(), a.data(), count, batch.data(), batch_rng);
  for (int i = 0; i < count; ++i) {
    const double one_s[3] = {s[i], s[count + i], s[2 * count + i]};
    const double one_a[2] = {a[i], a[count + i]};
    double one_next[3];
    plant.Step(one_s, one_a, one_next, loop_rng);
    for (int k = 0; k < 3; ++k) QCOMPARE(batch[k * count + i], one_next[k]);
  }
}

void LinearGaussianTest::badDimensionsThrow() {
  LinearGaussianParameters p = ThreeStateParameters();
  p.B.resize(2, 2);
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, LinearGaussianPlant{p});
  p = ThreeStateParameters();
  p.m0.resize(2);
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, LinearGaussianPlant{p});
  p = ThreeStateParameters();
  p.W(0, 0) = -1.0;  // not positive semi-definite
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, LinearGaussianPlant{p});
}

void LinearGaussianTest::covarianceFactorReproducesCovariance() {
  const Eigen::MatrixXd full = ThreeStateParameters().S0;
  Eigen::MatrixXd singular(3, 3);
  singular << 1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0;  // rank 1
  for (const Eigen::MatrixXd& c : {full, singular, Eigen::MatrixXd(Eigen::MatrixXd::Zero(3, 3))}) {
    const Eigen::MatrixXd l = CovarianceFactor(c);
    QVERIFY((l * l.transpose() - c).cwiseAbs().maxCoeff() < 1e-14);
  }
  Eigen::MatrixXd indefinite(2, 2);
  indefinite << 1.0, 2.0, 2.0, 1.0;
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, CovarianceFactor(indefinite));
}

void LinearGaussianTest::trajectoryMomentsMatchJointGaussian() {
  // Simulated trajectories (plant, policy and SimulateEpisode from the core) against the joint
  // Gaussian of z = (s_1, a_1, ..., s_5, a_5) from the support code. 15 means and 120
  // covariances: 5 SE each (Bonferroni over 135 comparisons, family-wise false alarm ~1e-4).
  const LinearGaussianProblem problem = SmallProblem();
  const testing::LinearGaussianRollout rollout(problem);
  const testing::GaussianFactor z = testing::TrajectoryDistribution(problem);
  const Eigen::VectorXd theta = problem.theta();
  Rng rng(6);
  std::vector<Eigen::VectorXd> draws(50000);
  const int ds = problem.state_dim(), da = problem.action_dim();
  for (Eigen::VectorXd& draw : draws) {
    const Trajectory trajectory = SimulateEpisode(rollout.model(), theta.data(), rng);
    draw.resize(problem.horizon * (ds + da));
    for (int t = 0; t < problem.horizon; ++t) {
      for (int k = 0; k < ds; ++k) draw[t * (ds + da) + k] = trajectory.states[t * ds + k];
      for (int j = 0; j < da; ++j) draw[t * (ds + da) + ds + j] = trajectory.actions[t * da + j];
    }
  }
  CheckMoments(draws, z.mean, z.Covariance(), 5.0);
}

void LinearGaussianTest::expectedReturnMatchesSimulation() {
  const LinearGaussianProblem problem = SmallProblem();
  const testing::LinearGaussianRollout rollout(problem);
  const Eigen::VectorXd theta = problem.theta();
  Rng rng(7);
  std::vector<double> returns(100000);
  for (double& r : returns) r = RunEpisode(rollout.model(), theta.data(), rng).discounted_return;
  const testing::SampleMoments m = testing::Moments(returns);
  const double exact = testing::ExactExpectedReturn(problem);
  // Unbiased sample mean: within 4 SE.
  QVERIFY2(std::abs(m.mean - exact) < 4.0 * m.standard_error,
           qPrintable(QString::asprintf("mean R %.5f vs %.5f, SE %.5f", m.mean, exact,
                                        m.standard_error)));
}

void LinearGaussianTest::logJScalarClosedForm() {
  // n = 1, ds = da = 1, C = 0: kappa R = -kappa Q s_1^2 with s_1 ~ N(m, v), so
  // J = (1 + 2 c v)^(-1/2) exp(-c m^2 / (1 + 2 c v)), c = kappa Q.
  LinearGaussianProblem p;
  p.A = Eigen::MatrixXd::Constant(1, 1, 0.5);
  p.B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.W = Eigen::MatrixXd::Constant(1, 1, 0.1);
  p.m0 = Eigen::VectorXd::Constant(1, 1.3);
  p.S0 = Eigen::MatrixXd::Constant(1, 1, 0.7);
  p.K = Eigen::MatrixXd::Constant(1, 1, -0.4);
  p.sigma = 0.2;
  p.Q = Eigen::MatrixXd::Constant(1, 1, 2.0);
  p.C = Eigen::MatrixXd::Zero(1, 1);
  p.horizon = 1;
  p.kappa = 0.6;
  const double c = p.kappa * 2.0;
  const double expected =
      -0.5 * std::log(1.0 + 2.0 * c * 0.7) - c * 1.3 * 1.3 / (1.0 + 2.0 * c * 0.7);
  QVERIFY(std::abs(testing::ExactLogJ(p) - expected) < 1e-14);
  // With C > 0 the action adds a second, correlated term; a = K s + sigma e, so
  // kappa R = -kappa (Q s^2 + C (K s + sigma e)^2). Integrating e first:
  // E_e[exp(-k C (K s + sigma e)^2)]
  //   = (1 + 2 k C sigma^2)^(-1/2) exp(-k C K^2 s^2 / (1 + 2 k C sigma^2)),
  // then s as above with c = k (Q + C K^2 / (1 + 2 k C sigma^2)).
  p.C = Eigen::MatrixXd::Constant(1, 1, 0.5);
  const double k = p.kappa, q = 2.0, cc = 0.5, K = -0.4, sigma = 0.2;
  const double shrink = 1.0 + 2.0 * k * cc * sigma * sigma;
  const double c2 = k * (q + cc * K * K / shrink);
  const double expected2 = -0.5 * std::log(shrink) - 0.5 * std::log(1.0 + 2.0 * c2 * 0.7) -
                           c2 * 1.3 * 1.3 / (1.0 + 2.0 * c2 * 0.7);
  QVERIFY(std::abs(testing::ExactLogJ(p) - expected2) < 1e-14);
}

void LinearGaussianTest::logJAgainstQuadrature() {
  // n = 2, ds = da = 1 with sigma = 0: z = (s1, K s1, s2, K s2), s2 = (A + B K) s1 + w, a
  // two-dimensional Gaussian integral over (s1, w). Trapezoid rule on +-12 sd with 1201 points
  // per axis: the integrand is smooth and decays like a Gaussian, so the rule converges
  // spectrally and 1e-10 is far above its error.
  LinearGaussianProblem p;
  p.A = Eigen::MatrixXd::Constant(1, 1, 1.1);
  p.B = Eigen::MatrixXd::Constant(1, 1, 0.5);
  p.W = Eigen::MatrixXd::Constant(1, 1, 0.3);
  p.m0 = Eigen::VectorXd::Constant(1, -0.6);
  p.S0 = Eigen::MatrixXd::Constant(1, 1, 0.5);
  p.K = Eigen::MatrixXd::Constant(1, 1, -1.0);
  p.sigma = 0.0;
  p.Q = Eigen::MatrixXd::Constant(1, 1, 1.5);
  p.C = Eigen::MatrixXd::Constant(1, 1, 0.4);
  p.horizon = 2;
  p.gamma = 0.8;
  p.kappa = 0.7;
  const double closed = p.A(0, 0) + p.B(0, 0) * p.K(0, 0);
  const double weight = p.Q(0, 0) + p.C(0, 0) * p.K(0, 0) * p.K(0, 0);
  const int points = 1201;
  const double half = 12.0, h = 2.0 * half / (points - 1);
  double integral = 0.0;
  for (int i = 0; i < points; ++i) {
    const double x = -half + i * h;  // standard normal for s1
    const double s1 = p.m0[0] + std::sqrt(p.S0(0, 0)) * x;
    for (int j = 0; j < points; ++j) {
      const double y = -half + j * h;  // standard normal for w
      const double s2 = closed * s1 + std::sqrt(p.W(0, 0)) * y;
      const double kappa_r = -p.kappa * weight * (s1 * s1 + p.gamma * s2 * s2);
      integral += std::exp(kappa_r - 0.5 * (x * x + y * y));
    }
  }
  integral *= h * h / (2.0 * std::numbers::pi);
  QVERIFY2(std::abs(testing::ExactLogJ(p) - std::log(integral)) < 1e-10,
           qPrintable(QString::asprintf("%.15f vs %.15f", testing::ExactLogJ(p),
                                        std::log(integral))));
}

void LinearGaussianTest::logJAgainstBruteForceGaussian() {
  // E[exp(-z'Mz)] by sampling z = m + G xi directly (no plant, no policy): the mean of the
  // draws is within 4 SE of the closed form.
  const LinearGaussianProblem problem = SmallProblem();
  const testing::GaussianFactor z = testing::TrajectoryDistribution(problem);
  const Eigen::MatrixXd M = testing::RewardWeight(problem);
  const double log_j = testing::LogExpectedExpNegativeQuadratic(z, M);
  Rng rng(8);
  std::vector<double> values(200000);
  Eigen::VectorXd xi(z.factor.cols());
  for (double& v : values) {
    for (Eigen::Index k = 0; k < xi.size(); ++k) xi[k] = StandardNormal(rng);
    const Eigen::VectorXd draw = z.mean + z.factor * xi;
    v = std::exp(-draw.dot(M * draw) - log_j);  // J_hat / J
  }
  const testing::SampleMoments m = testing::Moments(values);
  QVERIFY2(std::abs(m.mean - 1.0) < 4.0 * m.standard_error,
           qPrintable(QString::asprintf("%.5f, SE %.5f", m.mean, m.standard_error)));
}

void LinearGaussianTest::logJSingularCovariance() {
  // W = 0, S0 = 0, sigma = 0: the trajectory is deterministic, S = 0 (singular), and log J is
  // kappa R of that one trajectory exactly.
  LinearGaussianProblem p = SmallProblem();
  p.W.setZero();
  p.S0.setZero();
  p.sigma = 0.0;
  Eigen::VectorXd s = p.m0;
  double r = 0.0, discount = 1.0;
  for (int t = 0; t < p.horizon; ++t) {
    const Eigen::VectorXd a = p.K * s;
    r -= discount * (s.dot(p.Q * s) + a.dot(p.C * a));
    discount *= p.gamma;
    s = p.A * s + p.B * a;
  }
  QVERIFY(std::abs(testing::ExactLogJ(p) - p.kappa * r) < 1e-13);
  QVERIFY(std::abs(testing::ExactExpectedReturn(p) - r) < 1e-13);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::LinearGaussianTest)
#include "linear_gaussian_test.moc"
