// The animation widget driven as a user would: play advances time on the real timer, pause stops
// it (and the repaints), the speed box scales it, the slider scrubs, the run loops at its end, a
// refreshed trajectory keeps playing, a plant without a drawing says so, and a run whose states
// turn NaN plays through without crashing.

#include <QComboBox>
#include <QElapsedTimer>
#include <QEvent>
#include <QLabel>
#include <QSlider>
#include <QTest>
#include <QToolButton>

#include <cmath>
#include <limits>
#include <memory>

#include "animation/animation_view.h"
#include "experiment/presets/presets.h"
#include "animation/cart_pole_drawing.h"
#include "animation/plant_drawing_registry.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps::widgets {
namespace {

// A cart-pole run of `seconds` at 10 ms: the pole swings +-0.3 rad, the cart moves +-0.5 m.
Trajectory Run(double seconds) {
  Trajectory trajectory;
  trajectory.state_dim = 4;
  trajectory.action_dim = 1;
  trajectory.dt = 0.01;
  const int rows = static_cast<int>(std::lround(seconds / trajectory.dt)) + 1;
  for (int k = 0; k < rows; ++k) {
    const double t = k * trajectory.dt;
    trajectory.states.insert(trajectory.states.end(),
                             {0.3 * std::sin(3.0 * t), 0.0, 0.5 * std::sin(t), 0.0});
    trajectory.actions.push_back(10.0 * std::cos(3.0 * t));
    trajectory.rewards.push_back(-1.0);
  }
  return trajectory;
}

std::unique_ptr<AnimationView> MakeView(double seconds) {
  auto view = std::make_unique<AnimationView>();
  view->SetDrawing(std::make_unique<CartPoleDrawing>(CartPoleParameters{}));
  view->SetTrajectory(Run(seconds));
  view->resize(800, 500);
  return view;
}

// Counts the paint events a widget receives.
class PaintCounter : public QObject {
 public:
  int paints = 0;

 protected:
  bool eventFilter(QObject*, QEvent* event) override {
    if (event->type() == QEvent::Paint) ++paints;
    return false;
  }
};

// Doubles built from a few exact products and sums: 1e-12 absorbs their rounding.
bool Near(double a, double b) { return std::abs(a - b) < 1e-12; }

}  // namespace

class AnimationViewTest : public QObject {
  Q_OBJECT

 private slots:
  void PlayAdvancesTimeOnTheTimer() {
    auto view = MakeView(10.0);
    QCOMPARE(view->time(), 0.0);
    QCOMPARE(view->duration(), 10.0);
    view->Play();
    QVERIFY(view->playing());
    QTRY_VERIFY_WITH_TIMEOUT(view->time() > 0.1, 5000);
    QCOMPARE(view->findChild<QToolButton*>("animation_play")->text(), QString("Pause"));
  }

  void PauseStopsTimeAndRepaints() {
    auto view = MakeView(10.0);
    view->show();
    QVERIFY(QTest::qWaitForWindowExposed(view.get()));
    QWidget* canvas = view->findChild<QWidget*>("animation_canvas");
    QVERIFY(canvas != nullptr);
    PaintCounter counter;
    canvas->installEventFilter(&counter);
    view->Play();
    QTRY_VERIFY_WITH_TIMEOUT(counter.paints >= 3, 5000);  // repaints while playing
    view->findChild<QToolButton*>("animation_play")->click();  // pause, as a user would
    QVERIFY(!view->playing());
    QTest::qWait(50);  // let a repaint already queued by the last frame through
    const double paused_at = view->time();
    const int paints = counter.paints;
    QTest::qWait(300);  // ~9 frame intervals
    QCOMPARE(view->time(), paused_at);
    QCOMPARE(counter.paints, paints);
  }

  void SpeedScalesAdvance() {
    auto view = MakeView(10.0);
    view->Advance(0.5);
    QVERIFY(Near(view->time(), 0.5));  // 1x by default
    auto* speed = view->findChild<QComboBox*>("animation_speed");
    QCOMPARE(speed->count(), 5);
    speed->setCurrentIndex(4);  // "4x"
    QCOMPARE(view->speed(), 4.0);
    view->Advance(0.5);
    QVERIFY(Near(view->time(), 2.5));
    speed->setCurrentIndex(0);  // "0.25x"
    view->Advance(2.0);
    QVERIFY(Near(view->time(), 3.0));
    view->SetSpeed(2.0);
    QCOMPARE(speed->currentIndex(), 3);  // the box follows
  }

  void SpeedScalesTheRealTimer() {
    auto view = MakeView(100.0);
    view->SetSpeed(4.0);
    QElapsedTimer wall;
    wall.start();
    view->Play();
    QTest::qWait(400);
    view->Pause();
    const double seconds = 1e-3 * static_cast<double>(wall.elapsed());
    // Playback never runs ahead of speed x wall time (each frame advances by the wall time
    // since the last one); and at 4x it must beat real time even if a loaded machine drops
    // half the frames.
    QVERIFY2(view->time() <= 4.0 * seconds + 1e-9, qPrintable(QString::number(view->time())));
    QVERIFY2(view->time() > 1.0 * seconds, qPrintable(QString::number(view->time())));
  }

  void LoopsAtTheEnd() {
    auto view = MakeView(1.0);
    view->SetTime(0.95);
    view->Advance(0.1);
    QVERIFY(std::abs(view->time() - 0.05) < 1e-9);  // 1.05 s mod 1 s; fmod rounding only
  }

  void SliderScrubs() {
    auto view = MakeView(2.0);
    auto* slider = view->findChild<QSlider*>("animation_time");
    QCOMPARE(slider->maximum(), 200);
    const QImage start = view->RenderFrame(QSize(400, 250));
    slider->setValue(50);
    QVERIFY(Near(view->time(), 0.5));
    QVERIFY(view->RenderFrame(QSize(400, 250)) != start);  // the picture moved
    view->SetTime(1.25);
    QCOMPARE(slider->value(), 125);  // and the slider follows the time
    QCOMPARE(view->findChild<QLabel*>("animation_time_label")->text(), QString("1.25 / 2.00 s"));
  }

  void NewTrajectoryKeepsPlaying() {
    auto view = MakeView(10.0);
    view->Play();
    view->SetTime(7.0);
    view->SetTrajectory(Run(5.0));
    QVERIFY(view->playing());
    QCOMPARE(view->duration(), 5.0);
    QVERIFY(std::abs(view->time() - 2.0) < 1e-9);  // 7 s wrapped into the 5 s run
    QTRY_VERIFY_WITH_TIMEOUT(view->time() > 2.05, 5000);
  }

  void PlantWithoutDrawingSaysSo() {
    AnimationView view;
    const Experiment experiment = ParseExperiment(*PresetJson("linear-gaussian-example"));
    view.SetDrawing(MakePlantDrawing(experiment));
    view.SetTrajectory(Run(1.0));
    QVERIFY(!view.has_drawing());
    QVERIFY(view.findChild<QLabel*>("animation_caption")->text().contains(
        "No drawing for this plant"));
    const QImage frame = view.RenderFrame(QSize(300, 200));
    QVERIFY(!frame.isNull());
    view.Play();
    view.Advance(0.5);
    QVERIFY(Near(view.time(), 0.5));  // the clock still works
  }

  void NanStatesDoNotCrash() {
    Trajectory run = Run(1.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int k = 60; k < run.steps(); ++k) {
      for (int i = 0; i < 4; ++i) run.states[4 * k + i] = nan;
      run.actions[k] = nan;
    }
    run.failed_at = 61;
    auto view = std::make_unique<AnimationView>();
    view->SetDrawing(MakePlantDrawing(DefaultExperiment()));
    view->SetTrajectory(run);
    const QImage healthy = view->RenderFrame(QSize(400, 250));
    for (int frame = 0; frame < 40; ++frame) {
      view->Advance(0.033);
      QVERIFY(!view->RenderFrame(QSize(400, 250)).isNull());
    }
    view->SetTime(0.8);
    QVERIFY(view->RenderFrame(QSize(400, 250)) != healthy);  // the diverged frame differs
    QVERIFY(view->findChild<QLabel*>("animation_caption")->text().contains("failed at step 61"));
  }
};

}  // namespace bps::widgets

QTEST_MAIN(bps::widgets::AnimationViewTest)
#include "animation_view_test.moc"
