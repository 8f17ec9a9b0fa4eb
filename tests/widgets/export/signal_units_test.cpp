// Units by signal name (SPEC.md 3: SI inside the core) and the CSV column names built from them.

#include <QtTest>

#include "export/signal_units.h"
#include "plants/cart_pole.h"
#include "plants/pantograph/pantograph.h"

using bps::widgets::PlantSignalUnit;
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

  // Units given (by a plant): spaces and powers spelt for a column name.
  void GivenUnits() {
    QCOMPARE(UnitColumnName("tau1", "N m"), QStringLiteral("tau1_N_m"));
    QCOMPARE(UnitColumnName("a_x", "m/s^2"), QStringLiteral("a_x_m_per_s2"));
    QCOMPARE(UnitColumnName("s1", QString()), QStringLiteral("s1"));
    QCOMPARE(SignalLabel("tau1", "N m"), QStringLiteral("tau1 [N m]"));
    QCOMPARE(SignalLabel("s1", QString()), QStringLiteral("s1"));
  }

  // The plants' own units, and where the name conventions agree with them.
  void PlantUnits() {
    const bps::CartPole cart_pole;
    for (const bps::SignalInfo& signal : cart_pole.StateSignals()) {
      const QString name = QString::fromStdString(signal.name);
      QCOMPARE(PlantSignalUnit(cart_pole, name), QString::fromStdString(signal.unit));
      QCOMPARE(SignalUnit(name), QString::fromStdString(signal.unit));
    }
    QCOMPARE(PlantSignalUnit(cart_pole, "a"), QStringLiteral("N"));
    QCOMPARE(PlantSignalUnit(cart_pole, "e_x"), QString());
    bps::PantographParameters parameters;
    const bps::PantographPlant computed_torque(parameters);
    for (const bps::SignalInfo& signal : computed_torque.StateSignals()) {
      const QString name = QString::fromStdString(signal.name);
      QCOMPARE(PlantSignalUnit(computed_torque, name), QString::fromStdString(signal.unit));
      QCOMPARE(SignalUnit(name), QString::fromStdString(signal.unit));
    }
    QCOMPARE(PlantSignalUnit(computed_torque, "a_x"), QStringLiteral("m/s^2"));
    QCOMPARE(PlantSignalUnit(computed_torque, "tau2"), QStringLiteral("N m"));
    QCOMPARE(PlantSignalUnit(computed_torque, "x_ref"), QStringLiteral("m"));
    parameters.control_law = bps::PantographControlLaw::kPlainPd;
    QCOMPARE(PlantSignalUnit(bps::PantographPlant(parameters), "a_y"), QStringLiteral("N"));
  }
};

QTEST_GUILESS_MAIN(SignalUnitsTest)
#include "signal_units_test.moc"
