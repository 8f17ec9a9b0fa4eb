// Five-bar kinematics (five_bar_kinematics.h): the home point and Jacobian of the thesis
// pantograph, FK/IK round trips over the workspace and on the reference circle, J and J_dot
// against central differences, the parallelogram closed forms, the singularity measure, and a
// general (unequal, non-zero base) linkage through the same code.

#include <QTest>

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "plants/pantograph/five_bar_kinematics.h"

namespace bps {
namespace {

constexpr double kPi = 3.14159265358979323846;  // not <numbers>: moc parses this file
constexpr double kL = 0.22514;                  // the thesis' link length (m)

// A general five-bar: four different links and a 80 mm base, working about (0, 0.30) m.
FiveBarGeometry GeneralGeometry() {
  FiveBarGeometry g;
  g.l1 = 0.20;
  g.l2 = 0.18;
  g.l3 = 0.26;
  g.l4 = 0.25;
  g.base = 0.08;
  return g;
}

// A grid of end-effector points: nx x ny over [x0, x1] x [y0, y1].
std::vector<Eigen::Vector2d> Grid(double x0, double x1, double y0, double y1, int nx, int ny) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      points.emplace_back(x0 + (x1 - x0) * i / (nx - 1), y0 + (y1 - y0) * j / (ny - 1));
    }
  }
  return points;
}

// The thesis workspace box of (5.18) about cw, and the general linkage's box about (0, 0.30).
std::vector<Eigen::Vector2d> ThesisWorkspace() {
  return Grid(-0.150, 0.150, kL - 0.025, kL + 0.070, 31, 20);
}
std::vector<Eigen::Vector2d> GeneralWorkspace() { return Grid(-0.08, 0.08, 0.24, 0.36, 17, 13); }

double AngleDifference(double a, double b) { return std::remainder(a - b, 2.0 * kPi); }

Eigen::Vector2d Fk(const FiveBarGeometry& g, double q1, double q2) {
  Eigen::Vector2d x;
  if (!FiveBarForwardKinematics(g, q1, q2, &x)) x.setConstant(std::nan(""));
  return x;
}

// Central differences of FK (columns of J). FK is smooth with derivatives of order L, so the
// truncation error is ~h^2 L / 6 = 4e-14 m per rad at h = 1e-6 and rounding ~eps L / h = 5e-11;
// tolerance 1e-9 (relative to L ~ 0.2 m: 5e-9) covers both with a margin.
Eigen::Matrix2d NumericJacobian(const FiveBarGeometry& g, double q1, double q2) {
  const double h = 1e-6;
  Eigen::Matrix2d j;
  j.col(0) = (Fk(g, q1 + h, q2) - Fk(g, q1 - h, q2)) / (2.0 * h);
  j.col(1) = (Fk(g, q1, q2 + h) - Fk(g, q1, q2 - h)) / (2.0 * h);
  return j;
}

}  // namespace

class FiveBarKinematicsTest : public QObject {
  Q_OBJECT

 private slots:
  void homeIsTheCentreOfWorkspace();
  void jacobianAtHome();
  void roundTripOverTheWorkspace();
  void roundTripOnTheCircle();
  void roundTripInJointSpace();
  void jacobianMatchesCentralDifferences();
  void jacobianDotMatchesDifferencesAlongAMotion();
  void parallelogramClosedForms();
  void linkagePointsKeepTheLinkLengths();
  void conditionSineMeasuresTheSingularities();
  void unreachableAndDegenerateInputsFail();
};

void FiveBarKinematicsTest::homeIsTheCentreOfWorkspace() {
  // Thesis 6.3: cw = (0, 225.14 mm) at q1 = 5 pi/6, q2 = pi/6. Rounding only: a few ulp of L.
  const FiveBarGeometry g;
  const Eigen::Vector2d x = Fk(g, 5.0 * kPi / 6.0, kPi / 6.0);
  QVERIFY(std::abs(x.x()) < 1e-15);
  QVERIFY(std::abs(x.y() - kL) < 1e-15);
  double q1 = 0.0, q2 = 0.0;
  QVERIFY(FiveBarInverseKinematics(g, Eigen::Vector2d(0.0, kL), &q1, &q2));
  QVERIFY(std::abs(q1 - 5.0 * kPi / 6.0) < 1e-14);
  QVERIFY(std::abs(q2 - kPi / 6.0) < 1e-14);
}

void FiveBarKinematicsTest::jacobianAtHome() {
  // J(home) = L [[-1/2, -1/2], [-sqrt(3)/2, sqrt(3)/2]]: raising q1 (the left arm turns CCW,
  // its elbow moves down-left) moves Q left and down; raising q2 moves Q left and up.
  const FiveBarGeometry g;
  Eigen::Matrix2d expected;
  expected << -0.5, -0.5, -std::sqrt(3.0) / 2.0, std::sqrt(3.0) / 2.0;
  expected *= kL;
  const Eigen::Matrix2d j = FiveBarJacobian(g, 5.0 * kPi / 6.0, kPi / 6.0);
  // The general A^-1 B route rounds a handful of times: 1e-15 m/rad is ~20 ulp of L.
  QVERIFY2((j - expected).cwiseAbs().maxCoeff() < 1e-15,
           qPrintable(QString::asprintf("J = [%.17g %.17g; %.17g %.17g]", j(0, 0), j(0, 1), j(1, 0),
                                        j(1, 1))));
}

void FiveBarKinematicsTest::roundTripOverTheWorkspace() {
  // FK(IK(x)) = x on the thesis box and on a general linkage's box. Both are closed forms with
  // a few square roots of well-conditioned arguments (the boxes stay far from singularities):
  // errors are ~10 ulp of 0.3 m = 1e-15; the brief's 1e-12 m holds with room.
  const struct {
    FiveBarGeometry geometry;
    std::vector<Eigen::Vector2d> points;
  } cases[] = {{FiveBarGeometry{}, ThesisWorkspace()}, {GeneralGeometry(), GeneralWorkspace()}};
  for (const auto& c : cases) {
    double worst = 0.0;
    for (const Eigen::Vector2d& x : c.points) {
      double q1 = 0.0, q2 = 0.0;
      QVERIFY(FiveBarInverseKinematics(c.geometry, x, &q1, &q2));
      worst = std::max(worst, (Fk(c.geometry, q1, q2) - x).norm());
    }
    QVERIFY2(worst < 1e-12, qPrintable(QString::asprintf("worst %.3g m", worst)));
  }
}

void FiveBarKinematicsTest::roundTripOnTheCircle() {
  // The 20 mm reference circle about cw (thesis 5.3.2), 360 points; tolerance as above.
  const FiveBarGeometry g;
  double worst = 0.0;
  for (int i = 0; i < 360; ++i) {
    const double angle = 2.0 * kPi * i / 360.0;
    const Eigen::Vector2d x(0.02 * std::cos(angle), kL + 0.02 * std::sin(angle));
    double q1 = 0.0, q2 = 0.0;
    QVERIFY(FiveBarInverseKinematics(g, x, &q1, &q2));
    worst = std::max(worst, (Fk(g, q1, q2) - x).norm());
  }
  QVERIFY2(worst < 1e-12, qPrintable(QString::asprintf("worst %.3g m", worst)));
}

void FiveBarKinematicsTest::roundTripInJointSpace() {
  // IK(FK(q)) = q (mod 2 pi) on a joint grid about home: this also proves that FK and IK pick
  // the same working mode. acos-free closed forms: errors ~1e-15 rad; tolerance 1e-12 rad.
  const FiveBarGeometry g;
  double worst = 0.0;
  for (int i = -5; i <= 5; ++i) {
    for (int j = -5; j <= 5; ++j) {
      const double q1 = 5.0 * kPi / 6.0 + 0.06 * i, q2 = kPi / 6.0 + 0.06 * j;
      double p1 = 0.0, p2 = 0.0;
      QVERIFY(FiveBarInverseKinematics(g, Fk(g, q1, q2), &p1, &p2));
      worst =
          std::max({worst, std::abs(AngleDifference(p1, q1)), std::abs(AngleDifference(p2, q2))});
    }
  }
  QVERIFY2(worst < 1e-12, qPrintable(QString::asprintf("worst %.3g rad", worst)));
}

void FiveBarKinematicsTest::jacobianMatchesCentralDifferences() {
  const struct {
    FiveBarGeometry geometry;
    std::vector<Eigen::Vector2d> points;
  } cases[] = {{FiveBarGeometry{}, ThesisWorkspace()}, {GeneralGeometry(), GeneralWorkspace()}};
  for (const auto& c : cases) {
    double worst = 0.0;
    for (const Eigen::Vector2d& x : c.points) {
      double q1 = 0.0, q2 = 0.0;
      QVERIFY(FiveBarInverseKinematics(c.geometry, x, &q1, &q2));
      const Eigen::Matrix2d difference =
          FiveBarJacobian(c.geometry, q1, q2) - NumericJacobian(c.geometry, q1, q2);
      worst = std::max(worst, difference.cwiseAbs().maxCoeff());
    }
    // Tolerance: NumericJacobian's comment.
    QVERIFY2(worst < 1e-9, qPrintable(QString::asprintf("worst %.3g m/rad", worst)));
  }
}

void FiveBarKinematicsTest::jacobianDotMatchesDifferencesAlongAMotion() {
  // J_dot = d/dt J(q + t q_dot) at t = 0 by central differences, h = 1e-6 s: J's second
  // derivatives are of order L (m/rad^3) times |q_dot|^2 ~ 10, so truncation ~h^2 |q_dot|^3 L
  // ~ 1e-12 and rounding ~eps L / h ~ 5e-11; tolerance 1e-8 m/rad/s.
  const double h = 1e-6;
  const double rates[][2] = {{1.3, -0.7}, {-2.0, -1.1}, {0.4, 2.5}};
  const struct {
    FiveBarGeometry geometry;
    std::vector<Eigen::Vector2d> points;
  } cases[] = {{FiveBarGeometry{}, ThesisWorkspace()}, {GeneralGeometry(), GeneralWorkspace()}};
  for (const auto& c : cases) {
    double worst = 0.0;
    for (const Eigen::Vector2d& x : c.points) {
      double q1 = 0.0, q2 = 0.0;
      QVERIFY(FiveBarInverseKinematics(c.geometry, x, &q1, &q2));
      for (const auto& w : rates) {
        const Eigen::Matrix2d numeric =
            (FiveBarJacobian(c.geometry, q1 + h * w[0], q2 + h * w[1]) -
             FiveBarJacobian(c.geometry, q1 - h * w[0], q2 - h * w[1])) /
            (2.0 * h);
        const Eigen::Matrix2d analytic = FiveBarJacobianDot(c.geometry, q1, q2, w[0], w[1]);
        worst = std::max(worst, (analytic - numeric).cwiseAbs().maxCoeff());
      }
    }
    QVERIFY2(worst < 1e-8, qPrintable(QString::asprintf("worst %.3g", worst)));
  }
}

void FiveBarKinematicsTest::parallelogramClosedForms() {
  // For a parallelogram Q = E1 + E2, J = [dE1/dq1, dE2/dq2] and J_dot = -[l1 q1_dot (c1, s1),
  // l2 q2_dot (c2, s2)]; the general code must give the same to rounding (1e-14: ~100 ulp of
  // L, for the A^-1 B products).
  FiveBarGeometry unequal;  // a non-rhombic parallelogram: l1 = l4 = 0.2, l2 = l3 = 0.25
  unequal.l1 = unequal.l4 = 0.20;
  unequal.l2 = unequal.l3 = 0.25;
  QVERIFY(FiveBarIsParallelogram(FiveBarGeometry{}));
  QVERIFY(FiveBarIsParallelogram(unequal));
  QVERIFY(!FiveBarIsParallelogram(GeneralGeometry()));
  for (const FiveBarGeometry& g : {FiveBarGeometry{}, unequal}) {
    for (int i = 0; i < 20; ++i) {
      const double q1 = 2.0 + 0.05 * i, q2 = 0.3 + 0.04 * i, w1 = 1.1 - 0.1 * i, w2 = -0.6;
      const Eigen::Vector2d x = Fk(g, q1, q2);
      const Eigen::Vector2d expected(g.l1 * std::cos(q1) + g.l2 * std::cos(q2),
                                     g.l1 * std::sin(q1) + g.l2 * std::sin(q2));
      QVERIFY((x - expected).norm() < 1e-14);
      Eigen::Matrix2d j, j_dot;
      j << -g.l1 * std::sin(q1), -g.l2 * std::sin(q2), g.l1 * std::cos(q1), g.l2 * std::cos(q2);
      j_dot << -g.l1 * w1 * std::cos(q1), -g.l2 * w2 * std::cos(q2), -g.l1 * w1 * std::sin(q1),
          -g.l2 * w2 * std::sin(q2);
      QVERIFY((FiveBarJacobian(g, q1, q2) - j).cwiseAbs().maxCoeff() < 1e-14);
      QVERIFY((FiveBarJacobianDot(g, q1, q2, w1, w2) - j_dot).cwiseAbs().maxCoeff() < 1e-13);
      // The condition sine of a parallelogram is sin(q1 - q2).
      QVERIFY(std::abs(FiveBarConditionSine(g, q1, q2) - std::sin(q1 - q2)) < 1e-14);
    }
  }
}

void FiveBarKinematicsTest::linkagePointsKeepTheLinkLengths() {
  // Every link keeps its length and the motors sit at -+base/2 (rounding: 1e-15 m).
  for (const FiveBarGeometry& g : {FiveBarGeometry{}, GeneralGeometry()}) {
    for (const Eigen::Vector2d& x : (g.base == 0.0 ? ThesisWorkspace() : GeneralWorkspace())) {
      double q1 = 0.0, q2 = 0.0;
      QVERIFY(FiveBarInverseKinematics(g, x, &q1, &q2));
      FiveBarPoints p;
      QVERIFY(FiveBarLinkagePoints(g, q1, q2, &p));
      QVERIFY((p.motor_left - Eigen::Vector2d(-0.5 * g.base, 0.0)).norm() < 1e-15);
      QVERIFY((p.motor_right - Eigen::Vector2d(0.5 * g.base, 0.0)).norm() < 1e-15);
      QVERIFY(std::abs((p.elbow_left - p.motor_left).norm() - g.l1) < 1e-15);
      QVERIFY(std::abs((p.elbow_right - p.motor_right).norm() - g.l2) < 1e-15);
      QVERIFY(std::abs((p.end_effector - p.elbow_left).norm() - g.l3) < 1e-15);
      QVERIFY(std::abs((p.end_effector - p.elbow_right).norm() - g.l4) < 1e-15);
      // The working mode: left elbow left of the end effector, right elbow right of it.
      QVERIFY(p.elbow_left.x() < p.end_effector.x());
      QVERIFY(p.elbow_right.x() > p.end_effector.x());
    }
  }
}

void FiveBarKinematicsTest::conditionSineMeasuresTheSingularities() {
  const FiveBarGeometry g;
  // Thesis workspace box: |Q| between 0.2 and 0.331 m, q1 - q2 between 1.49 and 2.22 rad, so
  // the condition sine stays above sin(2.22) = 0.79: the box is far from every singularity.
  double smallest = 1.0;
  for (const Eigen::Vector2d& x : ThesisWorkspace()) {
    double q1 = 0.0, q2 = 0.0;
    QVERIFY(FiveBarInverseKinematics(g, x, &q1, &q2));
    smallest = std::min(smallest, FiveBarConditionSine(g, q1, q2));
  }
  QVERIFY2(smallest > 0.79, qPrintable(QString::asprintf("smallest %.3f", smallest)));
  // Stretching out (|Q| -> 2L, q1 - q2 -> 0) and folding in (|Q| -> 0, q1 - q2 -> pi) both
  // drive it to zero, and J's determinant L^2 sin(q2 - q1) with it.
  for (double gap : {0.5, 0.1, 0.01}) {
    const double stretched = FiveBarConditionSine(g, kPi / 2.0 + gap / 2.0, kPi / 2.0 - gap / 2.0);
    const double folded =
        FiveBarConditionSine(g, kPi / 2.0 + (kPi - gap) / 2.0, kPi / 2.0 - (kPi - gap) / 2.0);
    QVERIFY(std::abs(stretched - std::sin(gap)) < 1e-12);
    QVERIFY(std::abs(folded - std::sin(gap)) < 1e-12);
  }
  // A general linkage with short distal links (l3 + l4 = 0.31 m < the elbows' largest spread
  // 0.46 m): with q1 = pi, turning q2 down spreads the elbows until the distal links are
  // stretched collinear. Bisect for the q2 where they fall 1e-12 m short of it (monotone on
  // [0, 3 pi/4]: E1 lies on the axis through the centre of E2's circle).
  FiveBarGeometry general = GeneralGeometry();
  general.l3 = 0.16;
  general.l4 = 0.15;
  const double q1 = kPi;
  auto shortfall = [&](double q2) {
    const Eigen::Vector2d e1(-0.5 * general.base + general.l1 * std::cos(q1),
                             general.l1 * std::sin(q1));
    const Eigen::Vector2d e2(0.5 * general.base + general.l2 * std::cos(q2),
                             general.l2 * std::sin(q2));
    return (general.l3 + general.l4) - (e2 - e1).norm() - 1e-12;
  };
  double reachable = 0.75 * kPi, unreachable = 0.0;
  QVERIFY(shortfall(reachable) > 0.0 && shortfall(unreachable) < 0.0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (reachable + unreachable);
    (shortfall(mid) > 0.0 ? reachable : unreachable) = mid;
  }
  // 1e-12 m short of straight, the distal links make an angle of about
  // sqrt(2 * 1e-12 (l3 + l4) / (l3 l4)) ~ 5e-6 rad: the sine is positive and below 1e-5.
  const double near_singular = FiveBarConditionSine(general, q1, reachable);
  QVERIFY2(near_singular > 0.0 && near_singular < 1e-5, qPrintable(QString::number(near_singular)));
  // Well past it the distal links cannot meet: FK fails and the measure says so.
  Eigen::Vector2d x;
  QVERIFY(!FiveBarForwardKinematics(general, q1, reachable - 1e-3, &x));
  QCOMPARE(FiveBarConditionSine(general, q1, reachable - 1e-3), -1.0);
}

void FiveBarKinematicsTest::unreachableAndDegenerateInputsFail() {
  const FiveBarGeometry g;
  double q1 = 7.0, q2 = 7.0;
  // Out of reach (|Q| > 2L), at the motors' common axis (|Q| = 0: the elbows' circles coincide)
  // and non-finite targets: false, outputs untouched, no exception.
  QVERIFY(!FiveBarInverseKinematics(g, Eigen::Vector2d(0.0, 0.5), &q1, &q2));
  QVERIFY(!FiveBarInverseKinematics(g, Eigen::Vector2d(0.0, 0.0), &q1, &q2));
  QVERIFY(!FiveBarInverseKinematics(g, Eigen::Vector2d(std::nan(""), 0.2), &q1, &q2));
  QCOMPARE(q1, 7.0);
  QCOMPARE(q2, 7.0);
  // Coincident elbows (q1 = q2 with equal proximal links and base 0) leave Q undetermined.
  Eigen::Vector2d x(3.0, 3.0);
  QVERIFY(!FiveBarForwardKinematics(g, 1.0, 1.0, &x));
  QVERIFY(!FiveBarForwardKinematics(g, std::nan(""), 1.0, &x));
  QCOMPARE(x, Eigen::Vector2d(3.0, 3.0));
  QVERIFY(FiveBarJacobian(g, 1.0, 1.0).hasNaN());
}

}  // namespace bps

QTEST_GUILESS_MAIN(bps::FiveBarKinematicsTest)
#include "five_bar_kinematics_test.moc"
