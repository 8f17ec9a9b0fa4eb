// The synthetic AR(1) chain of the diagnostics' tests and benchmarks (ar1_chain.h): its
// recursion and its use of the generator (bit for bit against the formula written out here),
// its stationary N(0, 1) marginal and its lag-k autocorrelation rho^k (within Monte Carlo
// error), and bad input refused by name.
#include <QTest>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "rollout/random.h"
#include "samplers/diagnostics/ar1_chain.h"
#include "samplers/diagnostics/convergence.h"

namespace bps {

class Ar1ChainTest : public QObject {
  Q_OBJECT

 private slots:
  void followsTheRecursionFromTheGenerator() {
    const double rho = 0.7;
    Rng rng(5);
    const std::vector<double> chain = Ar1Chain(rho, 6, rng);
    const double next = StandardNormal(rng);  // what the generator hands out after the chain
    Rng copy(5);
    double x = StandardNormal(copy);
    for (int t = 0; t < 6; ++t) {
      QCOMPARE(chain[t], x);  // the same operations in the same order: equal bits
      x = rho * x + std::sqrt(1.0 - rho * rho) * StandardNormal(copy);
    }
    QCOMPARE(StandardNormal(copy), next);  // n + 1 normal draws, as documented
    QCOMPARE(Ar1Chain(rho, 6, std::uint64_t{5}), chain);
    QVERIFY(Ar1Chain(rho, 0, rng).empty());
  }

  void stationaryWithAutocorrelationRhoToTheK() {
    constexpr int n = 100000;
    for (double rho : {0.0, 0.5, 0.9, -0.5}) {
      const std::vector<double> chain = Ar1Chain(rho, n, std::uint64_t{21});
      double mean = 0.0;
      for (double v : chain) mean += v / n;
      double variance = 0.0;
      for (double v : chain) variance += (v - mean) * (v - mean) / (n - 1);
      const double tau = (1.0 + rho) / (1.0 - rho);
      // The mean's sd is sqrt(tau / n); the variance's sqrt(2 tau2 / n) with tau2 = (1 + rho^2)
      // / (1 - rho^2) the time of x^2 (for rho = 0.9: 0.0138). 4 sd each: 6e-5 false alarms.
      QVERIFY2(std::abs(mean) < 4.0 * std::sqrt(tau / n), qPrintable(QString::number(mean)));
      const double tau2 = (1.0 + rho * rho) / (1.0 - rho * rho);
      QVERIFY2(std::abs(variance - 1.0) < 4.0 * std::sqrt(2.0 * tau2 / n),
               qPrintable(QString::number(variance)));
      const std::vector<double> acf = Autocorrelation(chain, 3);
      for (int k = 1; k <= 3; ++k) {
        // Bartlett's formula for an AR(1): Var(r_k) ~ ((1 + rho^2)(1 - rho^2k) / (1 - rho^2) -
        // 2 k rho^2k) / n; 4 sd.
        const double r2 = rho * rho, r2k = std::pow(rho, 2 * k);
        const double sd = std::sqrt(((1.0 + r2) * (1.0 - r2k) / (1.0 - r2) - 2.0 * k * r2k) / n);
        qInfo("rho %.1f lag %d: %.4f, theory %.4f, sd %.4f", rho, k, acf[k], std::pow(rho, k),
              sd);
        QVERIFY(std::abs(acf[k] - std::pow(rho, k)) < 4.0 * sd);
      }
    }
  }

  void badInputIsRefusedByName() {
    Rng rng(1);
    for (double rho : {1.0, -1.0, 1.5, std::nan("")}) {
      try {
        Ar1Chain(rho, 10, rng);
        QFAIL(qPrintable(QString("accepted rho %1").arg(rho)));
      } catch (const std::invalid_argument& error) {
        QVERIFY2(std::string(error.what()).find("rho") != std::string::npos, error.what());
      }
    }
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Ar1Chain(0.5, -1, rng));
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::Ar1ChainTest)
#include "ar1_chain_test.moc"
