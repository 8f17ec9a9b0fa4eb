// ParseTheta, the --theta option of bps estimate and bps simulate: strict, so that a typo is
// an error rather than a silently different policy.
#include <optional>
#include <string>

#include <QtTest>

#include "experiment/experiment.h"

namespace bps {

class ParseThetaTest : public QObject {
  Q_OBJECT

 private slots:
  void Accepts_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("dimension");
    QTest::addColumn<QList<double>>("expected");
    QTest::newRow("gains") << "73.8,15.8,10.9,12.7" << 4 << QList<double>{73.8, 15.8, 10.9, 12.7};
    QTest::newRow("spaces and signs") << " -1 , +2.5e1,\t3 " << 3 << QList<double>{-1, 25, 3};
    QTest::newRow("one") << "0" << 1 << QList<double>{0};
    QTest::newRow("exponent") << "1e-3,-2E+2" << 2 << QList<double>{0.001, -200};
    QTest::newRow("shortest round trip") << "0.1,0.30000000000000004" << 2
                                         << QList<double>{0.1, 0.30000000000000004};
  }

  void Accepts() {
    QFETCH(QString, text);
    QFETCH(int, dimension);
    QFETCH(QList<double>, expected);
    const Eigen::VectorXd theta = ParseTheta(text.toStdString(), dimension);
    QCOMPARE(theta.size(), Eigen::Index{dimension});
    for (int i = 0; i < dimension; ++i) QCOMPARE(theta[i], expected[i]);  // exact
  }

  void Rejects_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("dimension");
    QTest::addColumn<QString>("fragment");
    QTest::newRow("too few") << "1,2" << 3 << "expected 3 comma-separated numbers, got 2";
    QTest::newRow("too many") << "1,2,3,4" << 3 << "expected 3 comma-separated numbers, got 4";
    QTest::newRow("trailing comma") << "1,2,3," << 3 << "got 4";
    QTest::newRow("empty") << "" << 2 << "expected 2 comma-separated numbers, got 0";
    QTest::newRow("blank") << "  " << 1 << "got 0";
    QTest::newRow("empty item") << "1,,3" << 3 << "number 2 is empty";
    QTest::newRow("garbage") << "1,abc,3" << 3 << "number 2 ('abc') is not a number";
    QTest::newRow("suffix") << "1,2x,3" << 3 << "number 2 ('2x') is not a number";
    QTest::newRow("hex") << "0x10" << 1 << "is not a number";
    QTest::newRow("two signs") << "+-1" << 1 << "is not a number";
    QTest::newRow("semicolons") << "1;2" << 2 << "got 1";
    QTest::newRow("inner space") << "1 2,3" << 2 << "number 1 ('1 2') is not a number";
    QTest::newRow("inf") << "inf,0" << 2 << "number 1 ('inf') is not finite";
    QTest::newRow("nan") << "0,nan" << 2 << "number 2 ('nan') is not finite";
    QTest::newRow("overflow") << "1e999" << 1 << "outside the range of a double";
  }

  void Rejects() {
    QFETCH(QString, text);
    QFETCH(int, dimension);
    QFETCH(QString, fragment);
    std::optional<ExperimentError> error;
    try {
      ParseTheta(text.toStdString(), dimension);
    } catch (const ExperimentError& e) {
      error = e;
    }
    QVERIFY2(error.has_value(), "accepted");
    QCOMPARE(error->field(), std::string("--theta"));
    QVERIFY2(QString(error->what()).contains(fragment), error->what());
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ParseThetaTest)
#include "parse_theta_test.moc"
