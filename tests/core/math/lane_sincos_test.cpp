// LaneSinCos (core/math/lane_sincos.h) against VectorSinCos, whose reduction and polynomials it
// repeats: the two must agree bit for bit (the cart-pole's StepBatch switched from one to the
// other, and the pinned outputs of the N > 1 presets depend on the last bits), up to the sign
// of a zero result.

#include <QTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "math/lane_sincos.h"
#include "math/vector_sincos.h"

namespace bps {
namespace {

// Empty when LaneSinCos(x) equals VectorSinCos(x) bit for bit (0 == -0 allowed, NaN == NaN),
// else what differs.
QString Difference(double x) {
  double lane_sin = 0.0, lane_cos = 0.0, vector_sin = 0.0, vector_cos = 0.0;
  LaneSinCos(x, lane_sin, lane_cos);
  VectorSinCos(x, vector_sin, vector_cos);
  auto same = [](double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    if (a == 0.0 && b == 0.0) return true;
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  };
  if (same(lane_sin, vector_sin) && same(lane_cos, vector_cos)) return {};
  return QString::asprintf("x = %.17g: sin %a vs %a, cos %a vs %a", x, lane_sin, vector_sin,
                           lane_cos, vector_cos);
}

}  // namespace

class LaneSinCosTest : public QObject {
  Q_OBJECT

 private slots:
  void equalsVectorSinCosOnRandomArguments() {
    // The pendulum's range and the whole valid range, every quadrant many times over.
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> near(-20.0, 20.0);
    std::uniform_real_distribution<double> far(-kVectorSinCosMaxArgument,
                                               kVectorSinCosMaxArgument);
    for (int i = 0; i < 500000; ++i) {
      for (double x : {near(rng), far(rng)}) {
        const QString difference = Difference(x);
        QVERIFY2(difference.isEmpty(), qPrintable(difference));
      }
    }
  }

  void equalsVectorSinCosAtQuadrantBoundaries() {
    // Around q pi/4 for q = -400..400: where the rounded quotient changes and the quadrant bits
    // with it, in steps of a few ulp on either side; and the special values.
    std::vector<double> arguments = {0.0, -0.0, std::numeric_limits<double>::denorm_min(),
                                     std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(),
                                     std::numeric_limits<double>::quiet_NaN(),
                                     kVectorSinCosMaxArgument, -kVectorSinCosMaxArgument};
    for (int q = -400; q <= 400; ++q) {
      double x = q * 0.78539816339744830962;
      for (int step = 0; step < 4; ++step) x = std::nextafter(x, -INFINITY);
      for (int step = 0; step < 9; ++step) {
        arguments.push_back(x);
        x = std::nextafter(x, INFINITY);
      }
    }
    for (double x : arguments) {
      const QString difference = Difference(x);
      QVERIFY2(difference.isEmpty(), qPrintable(difference));
    }
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::LaneSinCosTest)
#include "lane_sincos_test.moc"
