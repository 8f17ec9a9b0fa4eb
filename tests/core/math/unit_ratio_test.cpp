// UnitRatio (core/math/unit_ratio.h): the gains' units of the thesis' policies, cancelling and
// powers, pure numbers, and units that do not parse kept whole rather than garbled.

#include <QTest>

#include <string>

#include "math/unit_ratio.h"

namespace bps {

class UnitRatioTest : public QObject {
  Q_OBJECT

 private slots:
  void gainsOfTheThesisPolicies_data() {
    QTest::addColumn<QString>("numerator");
    QTest::addColumn<QString>("denominator");
    QTest::addColumn<QString>("ratio");
    // The cart-pole's linear policy (force per state).
    QTest::newRow("k_phi") << "N" << "rad" << "N/rad";
    QTest::newRow("k_phi_dot") << "N" << "rad/s" << "N s/rad";
    QTest::newRow("k_p") << "N" << "m" << "N/m";
    QTest::newRow("k_p_dot") << "N" << "m/s" << "N s/m";
    // The pantograph under computed torque (a commanded acceleration per error).
    QTest::newRow("kp computed torque") << "m/s^2" << "m" << "1/s^2";
    QTest::newRow("kd computed torque") << "m/s^2" << "m/s" << "1/s";
    // The ballbot's torques per tilt and per tilt rate.
    QTest::newRow("ballbot k") << "N m" << "rad" << "N m/rad";
    QTest::newRow("ballbot k_dot") << "N m" << "rad/s" << "N m s/rad";
  }
  void gainsOfTheThesisPolicies() {
    QFETCH(QString, numerator);
    QFETCH(QString, denominator);
    QFETCH(QString, ratio);
    QCOMPARE(QString::fromStdString(UnitRatio(numerator.toStdString(), denominator.toStdString())),
             ratio);
  }

  void cancelsToPureNumbers() {
    QCOMPARE(UnitRatio("rad", "rad"), std::string());
    QCOMPARE(UnitRatio("rad/s", "rad/s"), std::string());
    QCOMPARE(UnitRatio("m s^-1", "m/s"), std::string());  // a negative power is a denominator
    QCOMPARE(UnitRatio("N m", "m N"), std::string());     // the order of a product is no matter
  }

  void powersAddUp() {
    QCOMPARE(UnitRatio("m", "s^2"), std::string("m/s^2"));
    QCOMPARE(UnitRatio("m^2", "m"), std::string("m"));
    QCOMPARE(UnitRatio("1/s", "s"), std::string("1/s^2"));
    QCOMPARE(UnitRatio("N", "m s"), std::string("N/(m s)"));  // two symbols below: bracketed
    QCOMPARE(UnitRatio("rad/s", "1/s"), std::string("rad"));
  }

  void emptyIsAPureNumber() {
    QCOMPARE(UnitRatio("N", ""), std::string("N"));
    QCOMPARE(UnitRatio("", ""), std::string());
    QCOMPARE(UnitRatio("", "rad"), std::string("1/rad"));
    QCOMPARE(UnitRatio("", "rad/s"), std::string("s/rad"));
  }

  void unparsableUnitsStayWhole() {
    // Two slashes and a power that is no integer: one opaque symbol each, never an error.
    QCOMPARE(UnitRatio("a/b/c", "s"), std::string("(a/b/c)/s"));
    QCOMPARE(UnitRatio("N", "m^x"), std::string("N/m^x"));
    QCOMPARE(UnitRatio("m^x", "m^x"), std::string());
    QCOMPARE(UnitRatio("^2", "s"), std::string("^2/s"));
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::UnitRatioTest)
#include "unit_ratio_test.moc"
