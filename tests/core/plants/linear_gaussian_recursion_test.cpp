// The backward recursion for log J (support/linear_gaussian_recursion.h) against the trajectory
// integral of support/linear_gaussian_exact.h (itself checked against quadrature and Monte Carlo
// in linear_gaussian_test.cpp): two routes to one closed form, equal to rounding, on the tests'
// problems, a two-action plant, singular noise, discounting, and a gain so unstable that J
// underflows.
#include <QTest>

#include <cmath>
#include <limits>

#include "support/linear_gaussian_exact.h"
#include "support/linear_gaussian_recursion.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;

// Both routes sum O(n) terms of size |log J| in double precision: agreement to 1e-10 relative
// (plus 1e-12 absolute near log J = 0) is a hundred times their rounding at these sizes.
bool Agree(const LinearGaussianProblem& problem, QString* message) {
  const double direct = testing::ExactLogJ(problem);
  const double recursion = testing::ExactLogJByRecursion(problem);
  *message = QString::asprintf("trajectory integral %.15g, recursion %.15g", direct, recursion);
  return std::abs(direct - recursion) < 1e-10 * std::abs(direct) + 1e-12;
}

// ds = 3, da = 2, gamma 0.9: every block of the recursion non-square and non-trivial.
LinearGaussianProblem TwoActions() {
  LinearGaussianProblem p;
  p.A = Eigen::MatrixXd(3, 3);
  p.A << 1.0, 0.1, 0.0, 0.0, 0.95, 0.1, 0.05, 0.0, 0.9;
  p.B = Eigen::MatrixXd(3, 2);
  p.B << 0.0, 0.1, 0.2, 0.0, 0.1, 0.3;
  p.W = Eigen::MatrixXd(3, 3);
  p.W << 0.02, 0.005, 0.0, 0.005, 0.01, 0.0, 0.0, 0.0, 0.03;
  p.m0 = Eigen::Vector3d(0.5, -1.0, 0.3);
  p.S0 = Eigen::MatrixXd(Eigen::Vector3d(0.1, 0.2, 0.05).asDiagonal());
  p.K = Eigen::MatrixXd(2, 3);
  p.K << -0.5, 0.2, -0.1, 0.3, -0.8, -0.4;
  p.sigma = 0.4;
  p.Q = Eigen::MatrixXd(Eigen::Vector3d(1.0, 0.5, 2.0).asDiagonal());
  p.C = Eigen::MatrixXd(2, 2);
  p.C << 0.1, 0.02, 0.02, 0.2;
  p.horizon = 12;
  p.gamma = 0.9;
  p.kappa = 0.7;
  return p;
}

}  // namespace

class LinearGaussianRecursionTest : public QObject {
  Q_OBJECT

 private slots:
  void agreesWithTheTrajectoryIntegral() {
    QString message;
    for (int horizon : {1, 2, 10, 40}) {
      QVERIFY2(Agree(testing::DampedDoubleIntegrator(horizon, 0.8), &message),
               qPrintable(message));
    }
    QVERIFY2(Agree(testing::ScalarSamplerProblem(), &message), qPrintable(message));
    QVERIFY2(Agree(TwoActions(), &message), qPrintable(message));
    // The two-gain problem of the samplers' posterior tests over the prior's bulk and beyond.
    LinearGaussianProblem p = testing::DampedDoubleIntegrator(10, 0.5);
    for (double k1 : {-3.0, -0.7, 0.0, 1.5}) {
      for (double k2 : {-2.0, -0.8, 0.5, 3.0}) {
        QVERIFY2(Agree(p.WithTheta(Eigen::Vector2d(k1, k2)), &message), qPrintable(message));
      }
    }
  }

  void singularNoise() {
    QString message;
    LinearGaussianProblem p = TwoActions();
    p.W.setZero();
    QVERIFY2(Agree(p, &message), qPrintable(message));
    p.sigma = 0.0;
    QVERIFY2(Agree(p, &message), qPrintable(message));
    p.S0.setZero();  // deterministic: log J = kappa R of the one trajectory
    QVERIFY2(Agree(p, &message), qPrintable(message));
  }

  void overflowIsMinusInfinity() {
    // Closed loop 1 + 0.5 * 1e40: the state passes 1e300 within ten steps.
    LinearGaussianProblem p = testing::ScalarSamplerProblem();
    p.K(0, 0) = 1e40;
    QCOMPARE(testing::ExactLogJByRecursion(p), -std::numeric_limits<double>::infinity());
    // The same on the fixed 3 x 3 path (ds = 2, da = 1).
    const LinearGaussianProblem q =
        testing::DampedDoubleIntegrator(10, 0.5).WithTheta(Eigen::Vector2d(1e40, 1e40));
    QCOMPARE(testing::ExactLogJByRecursion(q), -std::numeric_limits<double>::infinity());
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::LinearGaussianRecursionTest)
#include "linear_gaussian_recursion_test.moc"
