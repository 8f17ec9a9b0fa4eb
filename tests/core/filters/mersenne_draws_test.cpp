// MersenneDraws (core/filters/mersenne_draws.h) must give exactly the numbers of the engine it
// wraps, and leave the engine in exactly the state the engine's own calls would: the filter
// draws through it while the plants draw from the engine, and every seed's chain and the
// pinned outputs depend on the sequence.

#include <QTest>

#include <cstdint>
#include <vector>

#include <boost/random/exponential_distribution.hpp>
#include <boost/random/normal_distribution.hpp>

#include "filters/mersenne_draws.h"
#include "rollout/random.h"

namespace bps {

class MersenneDrawsTest : public QObject {
  Q_OBJECT

 private slots:
  void sameNumbersAndStateAsTheEngine() {
    // Over several refills of the 312-word block (10,000 draws), from several seeds and
    // starting offsets, mixing calls through the wrapper with calls to the engine itself.
    for (std::uint64_t seed : {1ULL, 11ULL, 12345ULL, 0xffffffffffffffffULL}) {
      for (int offset : {0, 1, 155, 311, 312, 313}) {
        Rng reference(seed), engine(seed);
        reference.discard(offset);
        engine.discard(offset);
        MersenneDraws draws(engine);
        for (int i = 0; i < 10000; ++i) {
          const Rng::result_type expected = reference();
          const Rng::result_type actual = i % 7 == 3 ? engine() : draws();
          QVERIFY2(expected == actual,
                   qPrintable(QString("seed %1 offset %2 draw %3").arg(seed).arg(offset).arg(i)));
        }
        QVERIFY(reference == engine);
      }
    }
  }

  void distributionsDrawTheSame() {
    // The filter's normals and exponentials: Boost's ziggurats through the wrapper give the
    // values StandardNormal and a distribution on the engine give (rejections included).
    Rng reference(7), engine(7);
    MersenneDraws draws(engine);
    boost::random::normal_distribution<double> normal;
    boost::random::exponential_distribution<double> exponential, reference_exponential;
    for (int i = 0; i < 200000; ++i) {
      QCOMPARE(normal(draws), StandardNormal(reference));
      QCOMPARE(exponential(draws), reference_exponential(reference));
    }
    QVERIFY(reference == engine);
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::MersenneDrawsTest)
#include "mersenne_draws_test.moc"
