// The cart-pole drawing, rendered offscreen and read back pixel by pixel: it draws something,
// the pole's tip lands where phi says (phi > 0 leans toward +p, SPEC.md 3.1) and swaps sides
// when phi changes sign, the force arrow points the force's way, the track limits sit at
// +-1.5 m, the fitted view holds the whole run, and a diverged (NaN) state does not crash.

#include <QImage>
#include <QPainter>
#include <QTest>

#include <cmath>
#include <limits>

#include "animation/cart_pole_drawing.h"
#include "experiment/presets/presets.h"
#include "animation/drawing_style.h"
#include "animation/plant_drawing_registry.h"
#include "animation/view_transform.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps::widgets {
namespace {

namespace style = drawing_style;

const QRectF kViewport(0.0, 0.0, 900.0, 450.0);

// A swinging run: phi = 0.3 cos(2 pi t / 2 s), the cart between -0.8 and +0.8 m, forces up to
// 20 N; 2 s at 10 ms.
Trajectory SwingingRun() {
  constexpr double kPi = 3.14159265358979323846;
  Trajectory trajectory;
  trajectory.state_dim = 4;
  trajectory.action_dim = 1;
  trajectory.dt = 0.01;
  for (int k = 0; k <= 200; ++k) {
    const double t = k * trajectory.dt;
    trajectory.states.insert(trajectory.states.end(),
                             {0.3 * std::cos(kPi * t), 0.0, 0.8 * std::sin(kPi * t), 0.0});
    trajectory.actions.push_back(20.0 * std::sin(3.0 * kPi * t));
    trajectory.rewards.push_back(0.0);
  }
  return trajectory;
}

QImage Render(const PlantDrawing& drawing, const double* state, const double* action) {
  QImage image(kViewport.size().toSize(), QImage::Format_ARGB32);
  image.fill(QColor(style::kBackground));
  QPainter painter(&image);
  drawing.Paint(painter, kViewport, state, action, 0.5);
  painter.end();
  return image;
}

// Antialiased edges blend with the background; a pixel fully covered by a shape has its
// colour up to rounding, so 12 levels per channel tell "inside the shape" from "edge".
bool IsColour(const QImage& image, int x, int y, QRgb colour) {
  if (!image.rect().contains(x, y)) return false;
  const QRgb pixel = image.pixel(x, y);
  return std::abs(qRed(pixel) - qRed(colour)) <= 12 &&
         std::abs(qGreen(pixel) - qGreen(colour)) <= 12 &&
         std::abs(qBlue(pixel) - qBlue(colour)) <= 12;
}

// The pixel of `colour` farthest from `from`; (-1, -1) when there is none.
QPoint FarthestOfColour(const QImage& image, QRgb colour, const QPointF& from) {
  QPoint best(-1, -1);
  double best_distance = -1.0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (!IsColour(image, x, y, colour)) continue;
      const double distance = std::hypot(x - from.x(), y - from.y());
      if (distance > best_distance) {
        best_distance = distance;
        best = QPoint(x, y);
      }
    }
  }
  return best;
}

int CountOfColour(const QImage& image, QRgb colour, int x_from, int x_to) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = std::max(0, x_from); x < std::min(image.width(), x_to); ++x) {
      if (IsColour(image, x, y, colour)) ++count;
    }
  }
  return count;
}

}  // namespace

class CartPoleDrawingTest : public QObject {
  Q_OBJECT

 private slots:
  void DrawsSomething() {
    CartPoleDrawing drawing{CartPoleParameters{}};
    drawing.SetTrajectory(SwingingRun());
    const double state[4] = {0.1, 0.0, 0.2, 0.0};
    const double action = 5.0;
    const QImage image = Render(drawing, state, &action);
    int changed = 0;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        if (image.pixel(x, y) != QColor(style::kBackground).rgb()) ++changed;
      }
    }
    // Track, ground, cart, pole and labels cover well over 2% of the picture.
    QVERIFY2(changed > image.width() * image.height() / 50, qPrintable(QString::number(changed)));
  }

  void PoleTipFollowsPhiAndSwapsSidesWithItsSign() {
    CartPoleDrawing drawing{CartPoleParameters{}};
    drawing.SetTrajectory(SwingingRun());
    const ViewTransform view = drawing.Transform(kViewport);
    const double pole_width = std::max(4.0, view.Length(0.022));
    double tip_x[2] = {0.0, 0.0};
    const double phis[2] = {0.4, -0.4};
    for (int i = 0; i < 2; ++i) {
      const double state[4] = {phis[i], 0.0, 0.1, 0.0};
      const QImage image = Render(drawing, state, nullptr);
      const QPointF pivot_world = drawing.PivotPosition(state);
      const QPointF pivot = view.Map(pivot_world.x(), pivot_world.y());
      const QPointF tip_world = drawing.TipPosition(state);
      const QPointF expected = view.Map(tip_world.x(), tip_world.y());
      const QPoint tip = FarthestOfColour(image, style::kLink, pivot);
      QVERIFY(tip.x() >= 0);
      // The farthest solid pole pixel is at the tip, within the round cap's half width plus
      // two pixels of antialiasing.
      const double miss = std::hypot(tip.x() - expected.x(), tip.y() - expected.y());
      QVERIFY2(miss <= 0.5 * pole_width + 2.0, qPrintable(QString::number(miss)));
      // The drawn pole has the model's length: l = 0.6 m in pixels, to the same tolerance.
      const double drawn = std::hypot(tip.x() - pivot.x(), tip.y() - pivot.y());
      QVERIFY(std::abs(drawn - view.Length(0.6)) <= 0.5 * pole_width + 2.0);
      QVERIFY(tip.y() < pivot.y());  // upright half-plane: above the pivot on screen
      tip_x[i] = tip.x() - pivot.x();
    }
    // phi > 0 leans toward +p, which is to the right on screen; phi < 0 to the left.
    QVERIFY(tip_x[0] > 0.2 * view.Length(0.6));
    QVERIFY(tip_x[1] < -0.2 * view.Length(0.6));
  }

  void ForceArrowPointsTheForcesWay() {
    CartPoleDrawing drawing{CartPoleParameters{}};
    drawing.SetTrajectory(SwingingRun());
    const ViewTransform view = drawing.Transform(kViewport);
    const double state[4] = {0.0, 0.0, 0.0, 0.0};
    const int cart_left = static_cast<int>(view.Map(-0.5 * CartPoleDrawing::kCartWidth, 0).x());
    const int cart_right = static_cast<int>(view.Map(0.5 * CartPoleDrawing::kCartWidth, 0).x());
    const double push_right = 15.0;
    const double push_left = -15.0;
    const QImage right = Render(drawing, state, &push_right);
    const QImage left = Render(drawing, state, &push_left);
    // A push toward +p is drawn left of the cart, ending at it; toward -p on the right.
    QVERIFY(CountOfColour(right, style::kAction, 0, cart_left) > 100);
    QCOMPARE(CountOfColour(right, style::kAction, cart_right, right.width()), 0);
    QVERIFY(CountOfColour(left, style::kAction, cart_right, left.width()) > 100);
    QCOMPARE(CountOfColour(left, style::kAction, 0, cart_left), 0);
    // The arrow's length scales with the force: 15 N of the run's 20 N.
    QCOMPARE(drawing.force_scale(), 20.0);
  }

  void TrackLimitsAreMarkedWhereTheRewardSays() {
    const std::vector<BoxBoundSpec> bounded = {{"phi", -0.2, 0.2}, {"p", -1.0, 1.0}};
    for (const auto& [box, limit] : {std::pair{std::vector<BoxBoundSpec>{}, 1.5},
                                     std::pair{bounded, 1.0}}) {
      // The interval reward's box, given in code (the drawing needs no valid experiment).
      Experiment e = DefaultExperiment();
      SetSectionType(e, "reward", "interval");
      BoxOf(e) = box;
      const std::unique_ptr<PlantDrawing> drawing = MakePlantDrawing(e);
      QVERIFY(dynamic_cast<CartPoleDrawing*>(drawing.get()) != nullptr);
      const auto& cart_pole = static_cast<const CartPoleDrawing&>(*drawing);
      const double state[4] = {0.0, 0.0, 0.0, 0.0};
      const QImage image = Render(*drawing, state, nullptr);
      const ViewTransform view = cart_pole.Transform(kViewport);
      for (double x : {-limit, limit}) {
        const QPointF post = view.Map(x, 0.5 * CartPoleDrawing::kCartHeight);
        QVERIFY2(IsColour(image, qRound(post.x()), qRound(post.y()), style::kLimit),
                 qPrintable(QString("no limit post at %1 m").arg(x)));
      }
    }
  }

  void FittedViewHoldsTheWholeRun() {
    CartPoleDrawing drawing{CartPoleParameters{}};
    const Trajectory run = SwingingRun();
    drawing.SetTrajectory(run);
    const ViewTransform view = drawing.Transform(kViewport);
    for (int k = 0; k < run.steps(); ++k) {
      const double* s = run.states.data() + 4 * k;
      const QPointF tip_world = drawing.TipPosition(s);
      const QPointF tip = view.Map(tip_world.x(), tip_world.y());
      const QPointF cart_left = view.Map(s[2] - 0.5 * CartPoleDrawing::kCartWidth, 0.0);
      const QPointF cart_right = view.Map(s[2] + 0.5 * CartPoleDrawing::kCartWidth, 0.0);
      QVERIFY(kViewport.contains(tip));
      QVERIFY(kViewport.contains(cart_left));
      QVERIFY(kViewport.contains(cart_right));
    }
  }

  void NonFiniteStateIsNotDrawn() {
    CartPoleDrawing drawing{CartPoleParameters{}};
    Trajectory run = SwingingRun();
    run.states[4 * 150] = std::numeric_limits<double>::quiet_NaN();
    run.states[4 * 151 + 2] = std::numeric_limits<double>::infinity();
    drawing.SetTrajectory(run);  // the fit skips the bad rows
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double state[4] = {nan, 0.0, 0.0, 0.0};
    const QImage image = Render(drawing, state, &nan);
    QCOMPARE(CountOfColour(image, style::kLink, 0, image.width()), 0);  // no pole
    QCOMPARE(CountOfColour(image, style::kBody, 0, image.width()), 0);  // no cart
    QVERIFY(CountOfColour(image, style::kLimit, 0, image.width()) > 0);  // the track is there
    // A fit of a run that is all NaN still gives a finite picture.
    for (double& value : run.states) value = nan;
    drawing.SetTrajectory(run);
    const ViewTransform view = drawing.Transform(kViewport);
    QVERIFY(std::isfinite(view.pixels_per_metre()) && view.pixels_per_metre() > 0.0);
  }

  void PlantsWithoutADrawingGetNone() {
    const Experiment experiment = ParseExperiment(*PresetJson("linear-gaussian-example"));
    QVERIFY(MakePlantDrawing(experiment) == nullptr);
  }
};

}  // namespace bps::widgets

QTEST_MAIN(bps::widgets::CartPoleDrawingTest)
#include "cart_pole_drawing_test.moc"
