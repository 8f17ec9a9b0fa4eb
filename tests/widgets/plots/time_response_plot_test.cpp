// TimeResponsePlot (issue 14, point 1): each signal's series holds the trajectory's column
// against t = i * dt in the signal's display unit (degrees, the pantograph's millimetres), with
// that unit in its name; signals are grouped by unit, one chart per group, and a group with
// nothing ticked is hidden; "t" is never a signal; a plant's outputs (the pantograph's motor
// torques) are signals too. Per plant (cart-pole, pantograph, ballbot: an experiment from its
// preset and one noise-free test episode) the signals shown at first are the task's, and the
// exported CSV of the same trajectory is still SI.

#include <cmath>
#include <functional>
#include <numbers>
#include <set>
#include <vector>

#include <QChart>
#include <QFile>
#include <QLineSeries>
#include <QListWidget>
#include <QPen>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>

#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "export/csv_table.h"
#include "metrics/test_run.h"
#include "plots/chart_plot.h"
#include "plots/time_response_plot.h"
#include "rollout/episode.h"

using bps::widgets::TimeResponsePlot;
using bps::widgets::TimeSignal;

namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

// Five steps of a cart-pole-like run: phi = 0.1 i, p = -i, a = 50 i, reward -1 per step.
bps::Trajectory MakeTrajectory() {
  bps::Trajectory trajectory;
  trajectory.state_dim = 2;
  trajectory.action_dim = 1;
  trajectory.dt = 0.02;
  for (int i = 0; i < 5; ++i) {
    trajectory.states.push_back(0.1 * i);
    trajectory.states.push_back(-1.0 * i);
    trajectory.actions.push_back(50.0 * i);
    trajectory.rewards.push_back(-1.0);
  }
  return trajectory;
}

QStringList ToQt(const std::vector<std::string>& names) {
  QStringList list;
  for (const std::string& name : names) list.append(QString::fromStdString(name));
  return list;
}

// One noise-free test episode of a preset's experiment at theta (zeros if empty), from the
// plant's test-run start, as the workbench's test run.
struct PlantRun {
  explicit PlantRun(const char* preset, std::vector<double> theta = {})
      : experiment(bps::ParseExperiment(*bps::PresetJson(preset))), model(experiment) {
    theta.resize(static_cast<std::size_t>(model.policy().parameter_dim()), 0.0);
    const std::vector<double> start = bps::TestRunInitialState(model);
    bps::Rng rng(1);
    bps::SimulateOptions options;
    options.noise_free = true;
    options.initial_state = start.data();
    trajectory = bps::SimulateEpisode(model.episode(), theta.data(), rng, options);
  }
  bps::Experiment experiment;
  bps::ExperimentModel model;
  bps::Trajectory trajectory;
};

// The plot of `run` as the results view draws it: the task's signals first.
void Draw(const PlantRun& run, TimeResponsePlot* plot) {
  plot->resize(900, 700);
  plot->SetDefaultSignals(ToQt(run.model.plant().task().time_response_signals));
  plot->SetTrajectory(run.trajectory, run.model.plant(), run.experiment.plant.type());
}

int SignalIndex(const TimeResponsePlot& plot, const QString& name) {
  return static_cast<int>(plot.signal_names().indexOf(name));
}

QStringList ShownSignals(const TimeResponsePlot& plot) {
  QStringList shown;
  for (int s = 0; s < plot.signal_count(); ++s) {
    if (plot.signal_visible(s)) shown.append(plot.signal_names()[s]);
  }
  return shown;
}

// Every point of signal `name` is (i dt, scale * column(i)) for its own step i.
void CheckDrawnValues(const TimeResponsePlot& plot, const QString& name, double dt,
                      const std::function<double(int)>& column, double scale) {
  const int s = SignalIndex(plot, name);
  QVERIFY2(s >= 0, qPrintable(name));
  const QList<QPointF> points = plot.signal_series(s)->points();
  QVERIFY2(points.size() >= 10, qPrintable(name));
  for (const QPointF& point : points) {
    const int i = static_cast<int>(std::lround(point.x() / dt));
    QCOMPARE(point.x(), i * dt);
    // The same product as the plot's, so equal up to QCOMPARE's relative 1e-12 of doubles.
    QCOMPARE(point.y(), column(i) * scale);
  }
}

// Groups: one chart per display unit (the reward alone), each signal in its group's unit,
// shown exactly while a signal of it is ticked; "t" is never a signal.
void CheckGroups(const TimeResponsePlot& plot) {
  QVERIFY(!plot.signal_names().contains(QStringLiteral("t")));
  std::set<QString> units;
  for (int g = 0; g < plot.group_count(); ++g) {
    QString unit;
    bool first = true, any_shown = false, reward = false;
    for (int s = 0; s < plot.signal_count(); ++s) {
      if (plot.signal_group(s) != g) continue;
      reward = plot.signal(s).source == TimeSignal::Source::kReward;
      if (first) unit = plot.signal(s).unit;
      QCOMPARE(plot.signal(s).unit, unit);
      first = false;
      any_shown = any_shown || plot.signal_visible(s);
      // Its line is in its group's chart.
      QVERIFY(plot.group_chart(g)->chart()->series().contains(plot.signal_series(s)));
    }
    QVERIFY2(!first, "a group without signals");
    QCOMPARE(plot.group_shown(g), any_shown);
    if (!reward) QVERIFY2(units.insert(unit).second, qPrintable(unit));  // one chart per unit
  }
}

}  // namespace

class TimeResponsePlotTest : public QObject {
  Q_OBJECT

 private slots:
  void SeriesHoldTheColumnsInDisplayUnits() {
    TimeResponsePlot plot;
    plot.SetTrajectory(MakeTrajectory(), {"phi", "p"}, {"a"});
    QCOMPARE(plot.signal_count(), 4);
    QCOMPARE(plot.signal_names(), QStringList({"phi", "p", "a", "reward"}));
    // phi's unit read off its name (rad), drawn in degrees; metres stay off the pantograph.
    QCOMPARE(plot.signal_series(0)->name(), QStringLiteral("phi [deg]"));
    QCOMPARE(plot.signal(0).si_unit, QStringLiteral("rad"));
    QCOMPARE(plot.signal_series(1)->name(), QStringLiteral("p [m]"));
    QCOMPARE(plot.signal_series(2)->name(), QStringLiteral("a [N]"));
    const QList<QPointF> phi = plot.signal_series(0)->points();
    QCOMPARE(phi.size(), 5);
    QCOMPARE(phi[3].x(), 3 * 0.02);
    QCOMPARE(phi[3].y(), 0.1 * 3 * kDegreesPerRadian);
    QCOMPARE(plot.signal_series(1)->points()[4].y(), -4.0);
    QCOMPARE(plot.signal_series(2)->points()[2].y(), 100.0);
    QCOMPARE(plot.signal_series(3)->points()[0].y(), -1.0);
    QCOMPARE(plot.signal_list()->count(), 4);
    // Four units, four charts; each fits its time axis to the run.
    QCOMPARE(plot.group_count(), 4);
    for (int g = 0; g < plot.group_count(); ++g) {
      const QValueAxis* x = plot.group_chart(g)->x_axis();
      QVERIFY(x->min() == 0.0 && x->max() >= 4 * 0.02);
    }
    CheckGroups(plot);
    // The pantograph's metres are millimetres.
    TimeResponsePlot pantograph;
    pantograph.SetTrajectory(MakeTrajectory(), {"e_x", "q1"}, {"a_x"}, {"m", "rad", "m/s^2"},
                             "pantograph");
    QCOMPARE(pantograph.signal_series(0)->name(), QStringLiteral("e_x [mm]"));
    QCOMPARE(pantograph.signal_series(0)->points()[2].y(), 0.2 * 1000.0);
    QCOMPARE(pantograph.signal_series(2)->name(), QStringLiteral("a_x [mm/s^2]"));
  }

  void ChoosingSignalsShowsAndHidesCharts() {
    TimeResponsePlot plot;
    plot.SetTrajectory(MakeTrajectory(), {"phi", "p"}, {"a"});
    // The reward starts hidden, and its chart with it; phi, p and a each on a chart of its own
    // whose axis fits it alone (p's -4 m does not squash phi's 23 deg, nor a's 200 N either).
    QVERIFY(!plot.signal_visible(3));
    QVERIFY(!plot.group_shown(plot.signal_group(3)));
    const QValueAxis* phi_axis = plot.group_chart(plot.signal_group(0))->y_axis();
    const QValueAxis* a_axis = plot.group_chart(plot.signal_group(2))->y_axis();
    QVERIFY(plot.group_shown(plot.signal_group(0)));
    // phi reaches 0.4 rad = 22.9 deg; the 5 % padding and round ticks stay below 30.
    QVERIFY(phi_axis->min() <= 0.0 && phi_axis->max() >= 0.4 * kDegreesPerRadian);
    QVERIFY(phi_axis->max() <= 30.0);
    QVERIFY(a_axis->max() >= 200.0);
    QCOMPARE(phi_axis->titleText(), QStringLiteral("phi [deg]"));
    QCOMPARE(a_axis->titleText(), QStringLiteral("a [N]"));
    // Only the bottom chart shown names the time axis.
    QVERIFY(plot.group_chart(plot.signal_group(2))->x_axis()->isTitleVisible());
    QVERIFY(!plot.group_chart(plot.signal_group(0))->x_axis()->isTitleVisible());
    QCOMPARE(plot.group_chart(plot.signal_group(2))->x_axis()->titleText(),
             QStringLiteral("time [s]"));
    // Unticking a hides its chart; the time title moves up to p's.
    plot.SetSignalVisible(2, false);
    QCOMPARE(plot.signal_list()->item(2)->checkState(), Qt::Unchecked);
    QVERIFY(!plot.group_shown(plot.signal_group(2)));
    QVERIFY(plot.group_chart(plot.signal_group(1))->x_axis()->isTitleVisible());
    // Ticking in the list is the same as the setter.
    plot.signal_list()->item(3)->setCheckState(Qt::Checked);
    QVERIFY(plot.signal_visible(3));
    QVERIFY(plot.group_shown(plot.signal_group(3)));
    QVERIFY(plot.group_chart(plot.signal_group(3))->y_axis()->min() <= -1.0);
    CheckGroups(plot);
    // A new run with the same signals keeps the choice.
    plot.SetTrajectory(MakeTrajectory(), {"phi", "p"}, {"a"});
    QVERIFY(!plot.signal_visible(2));
    QVERIFY(plot.signal_visible(3));
  }

  void TitleNamesThePolicy() {
    TimeResponsePlot plot;
    plot.SetSource(1200, {1.5, -0.25});
    QVERIFY(plot.title().contains(QStringLiteral("1200")));
    QVERIFY(plot.title().contains(QStringLiteral("1.5, -0.25")));
    // 30 gains: the first four and the count, not a title wider than the window.
    std::vector<double> gains(30, 7.0);
    gains[3] = 2.5;
    gains[4] = 9.75;
    plot.SetSource(5, gains);
    QVERIFY(plot.title().contains(QStringLiteral("7, 7, 7, 2.5, … 30 values in all")));
    QVERIFY(!plot.title().contains(QStringLiteral("9.75")));
  }

  void DefaultSignalsPickTheTiltsOfTenStates() {
    // A ballbot-like run: 10 states, 3 torques; the plant shows phi_x, phi_y and the torques.
    bps::Trajectory trajectory;
    trajectory.state_dim = 10;
    trajectory.action_dim = 3;
    trajectory.dt = 0.01;
    for (int i = 0; i < 4; ++i) {
      for (int k = 0; k < 10; ++k) trajectory.states.push_back(0.01 * (k + 1) * i);
      trajectory.actions.insert(trajectory.actions.end(), {1.0 * i, -2.0 * i, 0.5});
      trajectory.rewards.push_back(-1.0);
    }
    const QStringList states = {"phi_x", "phi_x_dot", "phi_y", "phi_y_dot", "phi_z",
                                "phi_z_dot", "theta_x", "theta_x_dot", "theta_y", "theta_y_dot"};
    const QStringList actions = {"tau_1", "tau_2", "tau_3"};
    QStringList units;
    for (int k = 0; k < 5; ++k) units << "rad" << "rad/s";
    units << "N m" << "N m" << "N m";
    TimeResponsePlot plot;
    plot.SetDefaultSignals({"phi_x", "phi_y", "tau_1", "tau_2", "tau_3", "not_a_signal"});
    plot.SetTrajectory(trajectory, states, actions, units);
    QCOMPARE(plot.signal_count(), 14);
    for (int s = 0; s < plot.signal_count(); ++s) {
      const bool expected = s == 0 || s == 2 || (s >= 10 && s <= 12);
      QCOMPARE(plot.signal_visible(s), expected);
      QCOMPARE(plot.signal_list()->item(s)->checkState(),
               expected ? Qt::Checked : Qt::Unchecked);
    }
    // deg, deg/s, N m, reward: the tilts' and the torques' charts shown, the rates' not.
    QCOMPARE(plot.group_count(), 4);
    QVERIFY(plot.group_shown(plot.signal_group(0)));
    QVERIFY(!plot.group_shown(plot.signal_group(1)));
    QVERIFY(plot.group_shown(plot.signal_group(10)));
    QCOMPARE(plot.group_chart(plot.signal_group(10))->y_axis()->titleText(),
             QStringLiteral("tau_1, tau_2, tau_3 [N m]"));
    // The tilts' axis fits phi_x and phi_y only (up to 0.03 * 3 rad = 5.2 deg), not theta_y's
    // 0.27 rad = 15.5 deg in the same unit.
    const QValueAxis* tilt = plot.group_chart(plot.signal_group(0))->y_axis();
    QVERIFY(tilt->max() >= 0.09 * kDegreesPerRadian && tilt->max() < 10.0);
    QCOMPARE(plot.group_chart(plot.signal_group(0))->y_axis()->titleText(),
             QStringLiteral("phi_x, phi_y [deg]"));
    QVERIFY(plot.group_chart(plot.signal_group(10))->y_axis()->min() <= -6.0);  // tau_2
    // Within a chart each signal has its own colour.
    QVERIFY(plot.signal_series(0)->pen().color() != plot.signal_series(2)->pen().color());
    QVERIFY(plot.signal_series(10)->pen().color() != plot.signal_series(11)->pen().color());
    QVERIFY(plot.signal_series(11)->pen().color() != plot.signal_series(12)->pen().color());
    CheckGroups(plot);
    // Defaults naming none of the signals: every state and action, as without defaults.
    TimeResponsePlot other;
    other.SetDefaultSignals({"e_x"});
    other.SetTrajectory(trajectory, states, actions, units);
    QVERIFY(other.signal_visible(5) && other.signal_visible(12) && !other.signal_visible(13));
    // Nothing ticked: every chart hidden.
    for (int s = 0; s < other.signal_count(); ++s) other.SetSignalVisible(s, false);
    for (int g = 0; g < other.group_count(); ++g) QVERIFY(!other.group_shown(g));
  }

  void MissingNamesAreNumbered() {
    TimeResponsePlot plot;
    plot.SetTrajectory(MakeTrajectory(), {}, {});
    QCOMPARE(plot.signal_names(), QStringList({"s1", "s2", "a1", "reward"}));
    QCOMPARE(plot.band_signal_names(), QStringList({"s1", "s2", "a1", "reward"}));
  }

  void CartPoleShowsPhiInDegrees() {
    const PlantRun run("cartpole-quadratic-default", {25.2, 12.94, -3.11, 5.892});
    TimeResponsePlot plot;
    Draw(run, &plot);
    QCOMPARE(ShownSignals(plot), QStringList({"phi", "p", "a"}));
    CheckGroups(plot);
    // phi (deg), p (m), a (N): three charts shown, phi_dot's and p_dot's and the reward's not.
    int shown = 0;
    for (int g = 0; g < plot.group_count(); ++g) shown += plot.group_shown(g) ? 1 : 0;
    QCOMPARE(shown, 3);
    const bps::Trajectory& t = run.trajectory;
    QVERIFY(t.steps() > 100);
    CheckDrawnValues(plot, "phi", t.dt, [&](int i) { return t.states[i * 4 + 0]; },
                     kDegreesPerRadian);
    CheckDrawnValues(plot, "p", t.dt, [&](int i) { return t.states[i * 4 + 2]; }, 1.0);
    CheckDrawnValues(plot, "a", t.dt, [&](int i) { return t.actions[i]; }, 1.0);
    QCOMPARE(plot.signal_series(SignalIndex(plot, "phi"))->name(), QStringLiteral("phi [deg]"));
  }

  void PantographShowsErrorsInMillimetresAndTheMotorTorques() {
    // Gains of a 300-iteration PMMH run (kp_x, kp_y, kd_x, kd_y): the errors stay under 1 mm.
    const PlantRun run("pantograph-5p3-pmmh", {158.7, 179.7, 54.09, 49.71});
    TimeResponsePlot plot;
    Draw(run, &plot);
    // Thesis Fig. 6.5: the tracking errors and the motor torques (outputs, not states).
    QCOMPARE(ShownSignals(plot), QStringList({"e_x", "e_y", "tau1", "tau2"}));
    CheckGroups(plot);
    // 8 states but t, 2 actions, 6 outputs, the reward.
    QCOMPARE(plot.signal_count(), 8 + 2 + 6 + 1);
    QCOMPARE(plot.signal_names().mid(10, 6),
             QStringList({"tau1", "tau2", "x", "y", "x_ref", "y_ref"}));
    const int e_x = SignalIndex(plot, "e_x");
    QCOMPARE(plot.signal_series(e_x)->name(), QStringLiteral("e_x [mm]"));
    QCOMPARE(plot.signal_group(e_x), plot.signal_group(SignalIndex(plot, "e_y")));
    QCOMPARE(plot.signal_group(SignalIndex(plot, "tau1")),
             plot.signal_group(SignalIndex(plot, "tau2")));
    QVERIFY(plot.signal_group(e_x) != plot.signal_group(SignalIndex(plot, "tau1")));
    QCOMPARE(plot.group_chart(plot.signal_group(e_x))->y_axis()->titleText(),
             QStringLiteral("e_x, e_y [mm]"));
    const bps::Trajectory& t = run.trajectory;
    const int ds = t.state_dim;
    QCOMPARE(t.steps(), 5000);  // 5 s at 1 kHz, no failure
    // The drawn y is 1000 x the trajectory's SI value.
    CheckDrawnValues(plot, "e_x", t.dt, [&](int i) { return t.states[i * ds + 0]; }, 1000.0);
    CheckDrawnValues(plot, "e_y", t.dt, [&](int i) { return t.states[i * ds + 1]; }, 1000.0);
    // The errors are tenths of a millimetre: an axis in mm, not 1e-4 m on a 2.6 rad scale.
    const QValueAxis* error_axis = plot.group_chart(plot.signal_group(e_x))->y_axis();
    QVERIFY(error_axis->max() > 0.05 && error_axis->max() < 5.0);
    // The torques are the plant's outputs at each step, in N m.
    const bps::Plant& plant = run.model.plant();
    const auto torque = [&](int i, int which) {
      std::vector<double> out(plant.OutputSignals().size());
      plant.Outputs(t.states.data() + static_cast<std::size_t>(i) * ds,
                    t.actions.data() + static_cast<std::size_t>(i) * t.action_dim, out.data());
      return out[which];
    };
    CheckDrawnValues(plot, "tau1", t.dt, [&](int i) { return torque(i, 0); }, 1.0);
    CheckDrawnValues(plot, "tau2", t.dt, [&](int i) { return torque(i, 1); }, 1.0);
    QCOMPARE(plot.signal_series(SignalIndex(plot, "tau1"))->name(), QStringLiteral("tau1 [N m]"));
    // The band keeps the trajectory's order, t included.
    QCOMPARE(plot.band_signal_names().size(), 9 + 2 + 1);
    QCOMPARE(plot.band_signal_names()[8], QStringLiteral("t"));

    // The CSV of the same trajectory is SI, as before: e_x in metres.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("time_response.csv"));
    QString error;
    QVERIFY2(bps::widgets::WriteTrajectoryCsv(path, t, plant, &error), qPrintable(error));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    bool ok = false;
    const std::vector<QStringList> csv = bps::widgets::ParseCsv(file.readAll(), &ok);
    QVERIFY(ok);
    QCOMPARE(static_cast<int>(csv.size()), 1 + t.steps());
    const int column = static_cast<int>(csv[0].indexOf(QStringLiteral("e_x_m")));
    QVERIFY(column >= 0);
    for (int i : {0, 250, 1234, 4999}) {
      QCOMPARE(csv[1 + i][column].toDouble(), t.states[static_cast<std::size_t>(i) * ds]);
    }
  }

  void BallbotShowsTheTiltsAndTorques() {
    const PlantRun run("ballbot-5p4-pmmh");
    TimeResponsePlot plot;
    Draw(run, &plot);
    QCOMPARE(ShownSignals(plot), QStringList({"phi_x", "phi_y", "tau_1", "tau_2", "tau_3"}));
    CheckGroups(plot);
    const bps::Trajectory& t = run.trajectory;
    QVERIFY(t.steps() > 10);
    CheckDrawnValues(plot, "phi_x", t.dt, [&](int i) { return t.states[i * 10 + 0]; },
                     kDegreesPerRadian);
    QCOMPARE(plot.signal_series(SignalIndex(plot, "phi_y"))->name(), QStringLiteral("phi_y [deg]"));
    QCOMPARE(plot.signal_series(SignalIndex(plot, "tau_1"))->name(), QStringLiteral("tau_1 [N m]"));
    // Its outputs are signals too, not ticked: the ball's position stays in metres.
    QCOMPARE(plot.signal_series(SignalIndex(plot, "x_ball"))->name(), QStringLiteral("x_ball [m]"));
    QVERIFY(!plot.signal_visible(SignalIndex(plot, "x_ball")));
  }
};

QTEST_MAIN(TimeResponsePlotTest)
#include "time_response_plot_test.moc"
