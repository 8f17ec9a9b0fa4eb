// VectorSinCos (core/math/vector_sincos.h) against the C library's sin and cos.

#include <QTest>

#include <cmath>
#include <limits>
#include <random>

#include "math/vector_sincos.h"

namespace bps {
namespace {

// The larger of the two absolute errors against std::sin / std::cos at x.
double SinCosError(double x) {
  double sin_x = 0.0, cos_x = 0.0;
  VectorSinCos(x, sin_x, cos_x);
  return std::max(std::abs(sin_x - std::sin(x)), std::abs(cos_x - std::cos(x)));
}

}  // namespace

class VectorSinCosTest : public QObject {
  Q_OBJECT

 private slots:
  void MatchesLibraryOnThePendulumRange() {
    // |phi| up to a few turns is where the cart-pole lives. Both sides are correctly rounded
    // to within an ulp or two, so 2.5e-16 (a bit over one ulp of 1) bounds their difference.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> angle(-20.0, 20.0);
    double worst = 0.0;
    for (int i = 0; i < 1000000; ++i) worst = std::max(worst, SinCosError(angle(rng)));
    QVERIFY2(worst < 2.5e-16, qPrintable(QString::number(worst)));
  }

  void MatchesLibraryUpToTheMaximumArgument() {
    // The three-part reduction keeps q pi/2 exact up to kVectorSinCosMaxArgument, so the error
    // stays at the polynomial's few ulp there too.
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> angle(-kVectorSinCosMaxArgument,
                                                 kVectorSinCosMaxArgument);
    double worst = 0.0;
    for (int i = 0; i < 1000000; ++i) worst = std::max(worst, SinCosError(angle(rng)));
    QVERIFY2(worst < 4e-16, qPrintable(QString::number(worst)));
  }

  void ExactAtQuadrantBoundariesAndSmallArguments() {
    for (double x : {0.0, 1e-300, -1e-300, 1e-8, M_PI_4, -M_PI_4, M_PI_2, -M_PI_2, M_PI, -M_PI,
                     1.5 * M_PI, 2.0 * M_PI, -3.0 * M_PI_2}) {
      QVERIFY2(SinCosError(x) < 2.5e-16, qPrintable(QString::number(x)));
    }
  }

  void NonFiniteGivesNaN() {
    for (double x : {std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
      double sin_x = 0.0, cos_x = 0.0;
      VectorSinCos(x, sin_x, cos_x);
      QVERIFY(std::isnan(sin_x));
      QVERIFY(std::isnan(cos_x));
    }
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::VectorSinCosTest)
#include "vector_sincos_test.moc"
