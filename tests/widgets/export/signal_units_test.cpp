// Units by signal name (SPEC.md 3: SI inside the core) and the CSV column names built from them.

#include <QtTest>

#include "export/signal_units.h"

using bps::widgets::SignalLabel;
using bps::widgets::SignalUnit;
using bps::widgets::UnitColumnName;

class SignalUnitsTest : public QObject {
  Q_OBJECT

 private slots:
  void Units_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("unit");
    QTest::addColumn<QString>("column");
    QTest::newRow("phi") << "phi"
                         << "rad"
                         << "phi_rad";
    QTest::newRow("phi_dot") << "phi_dot"
                             << "rad/s"
                             << "phi_dot_rad_per_s";
    QTest::newRow("p") << "p"
                       << "m"
                       << "p_m";
    QTest::newRow("p_dot") << "p_dot"
                           << "m/s"
                           << "p_dot_m_per_s";
    QTest::newRow("a") << "a"
                       << "N"
                       << "a_N";
    QTest::newRow("e_x") << "e_x"
                         << "m"
                         << "e_x_m";
    QTest::newRow("e_y_dot") << "e_y_dot"
                             << "m/s"
                             << "e_y_dot_m_per_s";
    QTest::newRow("q1") << "q1"
                        << "rad"
                        << "q1_rad";
    QTest::newRow("q2_ddot") << "q2_ddot"
                             << "rad/s^2"
                             << "q2_ddot_rad_per_s2";
    QTest::newRow("theta_x") << "theta_x"
                             << "rad"
                             << "theta_x_rad";
    QTest::newRow("phi_z_dot") << "phi_z_dot"
                               << "rad/s"
                               << "phi_z_dot_rad_per_s";
    QTest::newRow("t") << "t"
                       << "s"
                       << "t_s";
    // Unknown: no unit is guessed.
    QTest::newRow("s1") << "s1"
                        << ""
                        << "s1";
    QTest::newRow("reward") << "reward"
                            << ""
                            << "reward";
    QTest::newRow("s1_dot") << "s1_dot"
                            << ""
                            << "s1_dot";
    QTest::newRow("alpha") << "alpha"
                           << ""
                           << "alpha";
  }

  void Units() {
    QFETCH(QString, name);
    QFETCH(QString, unit);
    QFETCH(QString, column);
    QCOMPARE(SignalUnit(name), unit);
    QCOMPARE(UnitColumnName(name), column);
  }

  void Labels() {
    QCOMPARE(SignalLabel("phi_dot"), QStringLiteral("phi_dot [rad/s]"));
    QCOMPARE(SignalLabel("s2"), QStringLiteral("s2"));
  }
};

QTEST_GUILESS_MAIN(SignalUnitsTest)
#include "signal_units_test.moc"
