// The pantograph's drawing, rendered offscreen and read back: the end effector is drawn where
// the closed-form kinematics put it (a point chosen in the plane, its IK, then the picture), the
// links join the motors, elbows and end effector, the traced path grows with time along the
// reference circle, and NaN states are survived.

#include <QImage>
#include <QPainter>
#include <QTest>

#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "animation/drawing_style.h"
#include "experiment/presets/presets.h"
#include "animation/five_bar_drawing.h"
#include "animation/plant_drawing_registry.h"
#include "plants/pantograph/five_bar_kinematics.h"
#include "plants/pantograph/pantograph.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps::widgets {
namespace {

namespace style = drawing_style;
using Index = PantographPlant::StateIndex;

const QRectF kViewport(0.0, 0.0, 900.0, 450.0);

// The state with joint angles IK(x) and zero error (only q1, q2 place the linkage).
std::array<double, 9> StateAt(const PantographParameters& parameters, const Eigen::Vector2d& x,
                              double t) {
  double q1 = 0.0;
  double q2 = 0.0;
  const bool reached = FiveBarInverseKinematics(parameters.geometry, x, &q1, &q2);
  Q_ASSERT(reached);
  (void)reached;
  std::array<double, 9> s{};
  s[Index::kQ1] = q1;
  s[Index::kQ2] = q2;
  s[Index::kTime] = t;
  return s;
}

// A run that follows the reference exactly for 2.5 s at the plant's 1 ms.
Trajectory PerfectRun(const PantographParameters& parameters) {
  const CircleReference reference = parameters.Reference();
  Trajectory trajectory;
  trajectory.state_dim = 9;
  trajectory.action_dim = 2;
  trajectory.dt = parameters.dt;
  for (int k = 0; k <= 2500; ++k) {
    const double t = k * parameters.dt;
    const auto s = StateAt(parameters, reference.Evaluate(t).position, t);
    trajectory.states.insert(trajectory.states.end(), s.begin(), s.end());
    trajectory.actions.insert(trajectory.actions.end(), {0.0, 0.0});
    trajectory.rewards.push_back(0.0);
  }
  return trajectory;
}

QImage Render(const PlantDrawing& drawing, const double* state, double t) {
  QImage image(kViewport.size().toSize(), QImage::Format_ARGB32);
  image.fill(QColor(style::kBackground));
  QPainter painter(&image);
  drawing.Paint(painter, kViewport, state, nullptr, t);
  painter.end();
  return image;
}

// Within `tolerance` levels per channel of `colour`.
bool IsColour(const QImage& image, const QPointF& at, QRgb colour, int tolerance) {
  const QPoint p = at.toPoint();
  if (!image.rect().contains(p)) return false;
  const QRgb pixel = image.pixel(p);
  return std::abs(qRed(pixel) - qRed(colour)) <= tolerance &&
         std::abs(qGreen(pixel) - qGreen(colour)) <= tolerance &&
         std::abs(qBlue(pixel) - qBlue(colour)) <= tolerance;
}

// Some pixel within `radius` px of `at` has `colour` (to `tolerance`): a thin antialiased line
// passes near a point rather than through a pixel centre.
bool ColourNear(const QImage& image, const QPointF& at, QRgb colour, int radius, int tolerance) {
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      if (IsColour(image, at + QPointF(dx, dy), colour, tolerance)) return true;
    }
  }
  return false;
}

QPointF Map(const ViewTransform& view, const Eigen::Vector2d& p) { return view.Map(p.x(), p.y()); }

}  // namespace

class FiveBarDrawingTest : public QObject {
  Q_OBJECT

 private slots:
  void EndEffectorIsDrawnWhereKinematicsPutIt() {
    const PantographParameters parameters;
    FiveBarDrawing drawing(parameters);
    drawing.SetTrajectory(PerfectRun(parameters));
    const ViewTransform view = drawing.Transform(kViewport);
    // Solid fills: 12 levels per channel tell a covered pixel from an antialiased edge.
    constexpr int kSolid = 12;
    const QRgb effector = QColor(style::kPath).darker(130).rgb();
    for (const Eigen::Vector2d& x : {Eigen::Vector2d(0.0, 0.22514), Eigen::Vector2d(0.06, 0.25),
                                     Eigen::Vector2d(-0.1, 0.21)}) {
      const auto s = StateAt(parameters, x, 0.0);
      const QImage image = Render(drawing, s.data(), 0.0);
      // FK of the IK angles gives x back (closed forms; 1e-9 m is far below a pixel).
      Eigen::Vector2d fk;
      QVERIFY(FiveBarForwardKinematics(parameters.geometry, s[Index::kQ1], s[Index::kQ2], &fk));
      QVERIFY((fk - x).norm() < 1e-9);
      QVERIFY2(IsColour(image, Map(view, x), effector, kSolid),
               qPrintable(QString("no end effector at (%1, %2) m").arg(x.x()).arg(x.y())));
      // The links run from the joints FiveBarLinkagePoints gives: their midpoints carry the
      // proximal (blue) and distal (orange) colours, the elbows the joints' white.
      FiveBarPoints points;
      QVERIFY(FiveBarLinkagePoints(parameters.geometry, s[Index::kQ1], s[Index::kQ2], &points));
      QVERIFY(IsColour(image, Map(view, 0.5 * (points.motor_left + points.elbow_left)),
                       style::kBody, kSolid));
      QVERIFY(IsColour(image, Map(view, 0.5 * (points.motor_right + points.elbow_right)),
                       style::kBody, kSolid));
      QVERIFY(IsColour(image, Map(view, 0.5 * (points.elbow_left + x)), style::kLink, kSolid));
      QVERIFY(IsColour(image, Map(view, 0.5 * (points.elbow_right + x)), style::kLink, kSolid));
      QVERIFY(IsColour(image, Map(view, points.elbow_left), 0xffffffff, kSolid));
      QVERIFY(IsColour(image, Map(view, points.elbow_right), 0xffffffff, kSolid));
    }
  }

  void TracedPathGrowsAlongTheReference() {
    const PantographParameters parameters;
    FiveBarDrawing drawing(parameters);
    const Trajectory run = PerfectRun(parameters);
    drawing.SetTrajectory(run);
    const ViewTransform zoom = drawing.InsetTransform(kViewport);
    const CircleReference reference = parameters.Reference();
    const double now = 1.5;
    const int row = static_cast<int>(std::lround(now / parameters.dt));
    const QImage image = Render(drawing, run.states.data() + 9 * row, now);
    // In the magnified inset, the path is on the reference where the run has been (0.8 s to
    // 1.4 s) and absent where it has yet to go (1.7 s to 2.3 s: more than 2 px from every point
    // of the first 1.5 s, since that arc is 0.2 periods, about 25 mm, away from it). A 2 px
    // line's nearest pixel is at least half covered: 30 levels of blending allowed.
    for (double t = 0.8; t < 1.45; t += 0.1) {
      QVERIFY2(ColourNear(image, Map(zoom, reference.Evaluate(t).position), style::kPath, 1, 30),
               qPrintable(QString("no path at t = %1 s").arg(t)));
    }
    for (double t = 1.7; t < 2.35; t += 0.1) {
      QVERIFY2(!ColourNear(image, Map(zoom, reference.Evaluate(t).position), style::kPath, 2, 30),
               qPrintable(QString("path drawn ahead of time at t = %1 s").arg(t)));
      // ... while the dashed reference is there (a 7 px window always holds part of a dash:
      // the gaps are 4 px).
      QVERIFY(ColourNear(image, Map(zoom, reference.Evaluate(t).position), style::kReference, 3,
                         40));
    }
  }

  void NanStatesAreSurvived() {
    const PantographParameters parameters;
    FiveBarDrawing drawing(parameters);
    Trajectory run = PerfectRun(parameters);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int k = 1000; k < run.steps(); ++k) run.states[9 * k + Index::kQ1] = nan;
    drawing.SetTrajectory(run);
    const QImage image = Render(drawing, run.states.data() + 9 * 1200, 1.2);
    const ViewTransform view = drawing.Transform(kViewport);
    // No linkage is drawn for a NaN state: the left proximal link's middle is not blue.
    FiveBarPoints points;
    const auto home = StateAt(parameters, Eigen::Vector2d(0.0, 0.22514), 0.0);
    QVERIFY(FiveBarLinkagePoints(parameters.geometry, home[Index::kQ1], home[Index::kQ2],
                                 &points));
    QVERIFY(!IsColour(image, Map(view, 0.5 * (points.motor_left + points.elbow_left)),
                      style::kBody, 30));
    const double all_nan[9] = {nan, nan, nan, nan, nan, nan, nan, nan, nan};
    QVERIFY(!Render(drawing, all_nan, nan).isNull());
  }

  void RegistryDrawsThePantograph() {
    const Experiment experiment = ParseExperiment(*PresetJson("pantograph-5p3-pmmh"));
    const std::unique_ptr<PlantDrawing> drawing = MakePlantDrawing(experiment);
    QVERIFY(dynamic_cast<FiveBarDrawing*>(drawing.get()) != nullptr);
  }
};

}  // namespace bps::widgets

QTEST_MAIN(bps::widgets::FiveBarDrawingTest)
#include "five_bar_drawing_test.moc"
