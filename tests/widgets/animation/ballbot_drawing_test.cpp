// The ballbot drawing: its geometry puts a 5 deg pitch as a body 5 deg from the vertical in the
// side view (in metres and in pixels, through the view's transform), a 5 deg roll as a lean
// towards -y in the top view with the length the tilt scale says, turns the lean with the yaw,
// rolls the ball's spoke with theta_y; and it paints a simulated fall, a diverged state and the
// torques without crashing, in wide, tall and tiny viewports.

#include <QImage>
#include <QPainter>
#include <QTest>

#include <cmath>
#include <limits>
#include <vector>

#include "animation/ballbot_drawing.h"
#include "animation/drawing_style.h"
#include "plants/ballbot/ballbot.h"
#include "rollout/random.h"

namespace bps::widgets {
namespace {

namespace style = drawing_style;
using Index = Ballbot::StateIndex;

constexpr double kPi = 3.14159265358979323846;
constexpr double kFiveDegrees = 5.0 * kPi / 180.0;
// The geometry is a few sines and cosines: equal to rounding.
constexpr double kTight = 1e-12;
// Pixels are doubles through one scale and an offset; 1e-9 rad covers their rounding.
constexpr double kPixelAngle = 1e-9;

Ballbot::State Upright() { return Ballbot::State{}; }

// The angle of the segment from `from` to `to` from the vertical, positive towards +x, for
// world points (y up) or, with `pixels`, view points (y down).
double AngleFromVertical(const QPointF& from, const QPointF& to, bool pixels) {
  const QPointF d = to - from;
  return std::atan2(d.x(), pixels ? -d.y() : d.y());
}

// Zero torque from 5 deg of pitch: the body falls, the ball rolls away under it. 120 steps of
// 10 ms, or fewer when the plant says it has failed; torques made up so that the bars move.
Trajectory Fall() {
  const Ballbot plant;
  Trajectory trajectory;
  trajectory.state_dim = Ballbot::kStateDim;
  trajectory.action_dim = Ballbot::kActionDim;
  trajectory.dt = plant.dt();
  Ballbot::State s = Upright();
  s[Index::kPhiY] = kFiveDegrees;
  s[Index::kPhiZ] = 0.3;
  Rng rng(7);
  for (int k = 0; k < 120; ++k) {
    const double tau[3] = {0.0, 0.0, 0.0};
    trajectory.states.insert(trajectory.states.end(), s.begin(), s.end());
    trajectory.actions.insert(trajectory.actions.end(), {2.5 * std::sin(0.1 * k), -1.0, 0.5});
    trajectory.rewards.push_back(0.0);
    Ballbot::State next{};
    plant.Step(s.data(), tau, next.data(), rng);
    if (plant.IsFailure(next.data())) break;
    s = next;
  }
  return trajectory;
}

int CountColour(const QImage& image, QRgb colour) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      // Antialiased edges blend; 12 levels per channel tell a covered pixel from an edge.
      if (std::abs(qRed(p) - qRed(colour)) <= 12 && std::abs(qGreen(p) - qGreen(colour)) <= 12 &&
          std::abs(qBlue(p) - qBlue(colour)) <= 12) {
        ++count;
      }
    }
  }
  return count;
}

QImage Render(const PlantDrawing& drawing, const QRectF& viewport, const double* s,
              const double* a, double t) {
  QImage image(viewport.size().toSize(), QImage::Format_ARGB32);
  image.fill(QColor(style::kBackground));
  QPainter painter(&image);
  drawing.Paint(painter, viewport, s, a, t);
  painter.end();
  return image;
}

}  // namespace

class BallbotDrawingTest : public QObject {
  Q_OBJECT

 private slots:
  void BodyAxisFollowsTheHeadersSigns() {
    Ballbot::State s = Upright();
    s[Index::kPhiX] = kFiveDegrees;  // leans the top towards -y (ballbot.h)
    BodyAxis u = BallbotBodyAxis(s.data());
    QVERIFY(std::abs(u.x) < kTight);
    QVERIFY(std::abs(u.y + std::sin(kFiveDegrees)) < kTight);
    QVERIFY(std::abs(u.z - std::cos(kFiveDegrees)) < kTight);
    s = Upright();
    s[Index::kPhiY] = kFiveDegrees;  // towards +x
    u = BallbotBodyAxis(s.data());
    QVERIFY(std::abs(u.x - std::sin(kFiveDegrees)) < kTight);
    QVERIFY(std::abs(u.y) < kTight);
  }

  void FiveDegreesOfPitchIsFiveDegreesInTheSideView() {
    const BallbotDrawing drawing{BallbotParameters{}};
    for (double phi_y : {kFiveDegrees, -kFiveDegrees}) {
      Ballbot::State s = Upright();
      s[Index::kPhiY] = phi_y;
      s[Index::kPhiX] = 0.1;  // a roll does not change the pitch's projection
      s[Index::kThetaY] = 0.8;
      const QPointF centre = drawing.SideBallCentre(s.data());
      const QPointF top = drawing.SideBodyTop(s.data());
      QVERIFY(std::abs(AngleFromVertical(centre, top, false) - phi_y) < kTight);
      // The same on screen: one scale for both axes keeps the angle.
      const QRectF viewport(0, 0, 1000, 500);
      const ViewTransform view = drawing.SideTransform(viewport);
      const QPointF centre_px = view.Map(centre.x(), centre.y());
      const QPointF top_px = view.Map(top.x(), top.y());
      QVERIFY(std::abs(AngleFromVertical(centre_px, top_px, true) - phi_y) < kPixelAngle);
      // The ball sits on the floor where theta_y has rolled it.
      QVERIFY(std::abs(centre.x() - 0.125 * 0.8) < kTight);
      QVERIFY(std::abs(centre.y() - 0.125) < kTight);
    }
  }

  void RollIsALeanTowardsMinusYInTheTopView() {
    const BallbotParameters parameters;
    const BallbotDrawing drawing(parameters);
    Ballbot::State s = Upright();
    s[Index::kPhiX] = kFiveDegrees;
    s[Index::kThetaX] = 0.4;  // the ball at y = -r theta_x
    const QPointF centre = drawing.TopBallCentre(s.data());
    QVERIFY(std::abs(centre.y() + parameters.ball_radius * 0.4) < kTight);
    const QPointF lean = drawing.TopLeanHead(s.data()) - centre;
    // 5 deg of a 20 deg failure tilt: a quarter of the ring's radius, straight towards -y.
    const double expected =
        kFiveDegrees / parameters.max_tilt * BallbotDrawing::kLeanRingRadii * parameters.ball_radius;
    QVERIFY(std::abs(lean.x()) < kTight);
    QVERIFY(std::abs(lean.y() + expected) < kTight);
    // The side view sees no pitch: the body stands vertical, foreshortened by cos 5 deg.
    const QPointF side = drawing.SideBodyTop(s.data()) - drawing.SideBallCentre(s.data());
    QVERIFY(std::abs(side.x()) < kTight);
    QVERIFY(std::abs(side.y() - 2.0 * parameters.body_com_height * std::cos(kFiveDegrees)) <
            kTight);
  }

  void YawTurnsTheLean() {
    const BallbotDrawing drawing{BallbotParameters{}};
    Ballbot::State s = Upright();
    s[Index::kPhiY] = kFiveDegrees;  // towards +x in the body frame
    s[Index::kPhiZ] = 0.5 * kPi;     // the body frame turned a quarter: +x becomes +y
    const QPointF lean = drawing.TopLeanHead(s.data()) - drawing.TopBallCentre(s.data());
    QVERIFY(std::abs(lean.x()) < 1e-12);
    QVERIFY(lean.y() > 0.0);
    // Upright: no lean arrow at all.
    const Ballbot::State up = Upright();
    QCOMPARE(drawing.TopLeanHead(up.data()), drawing.TopBallCentre(up.data()));
  }

  void SpokeTurnsWithTheBall() {
    const BallbotDrawing drawing{BallbotParameters{}};
    Ballbot::State s = Upright();
    s[Index::kThetaY] = 0.5 * kPi;  // a quarter turn rolling towards +x: the top mark is ahead
    const QPointF spoke = drawing.SideSpokeEnd(s.data()) - drawing.SideBallCentre(s.data());
    QVERIFY(std::abs(spoke.x() - 0.125) < kTight);
    QVERIFY(std::abs(spoke.y()) < kTight);
  }

  void PaintsAFallWithoutCrashing() {
    BallbotDrawing drawing{BallbotParameters{}};
    const Trajectory fall = Fall();
    drawing.SetTrajectory(fall);
    QVERIFY(fall.steps() > 10);
    QCOMPARE(drawing.torque_scale(), 2.5 * std::sin(1.6));  // the largest |tau_1|, k = 16
    QVERIFY(drawing.Caption().contains(QStringLiteral("Ballbot")));
    for (const QRectF& viewport :
         {QRectF(0, 0, 900, 450), QRectF(0, 0, 360, 640), QRectF(0, 0, 120, 80)}) {
      for (int k : {0, fall.steps() / 2, fall.steps() - 1}) {
        const double* s = fall.states.data() + k * Ballbot::kStateDim;
        const double* a = fall.actions.data() + k * Ballbot::kActionDim;
        const QImage image = Render(drawing, viewport, s, a, k * fall.dt);
        if (viewport.width() >= 300) {
          // The body (blue), the ball (orange) and the torque bars (green) are on screen.
          QVERIFY(CountColour(image, style::kBody) > 50);
          QVERIFY(CountColour(image, style::kLink) > 50);
          QVERIFY(CountColour(image, style::kAction) > 20);
        }
      }
    }
    // No action (after the last step) and a diverged state: drawn, with no crash.
    const double* last = fall.states.data() + (fall.steps() - 1) * Ballbot::kStateDim;
    Render(drawing, QRectF(0, 0, 600, 300), last, nullptr, 1.0);
    Ballbot::State diverged = Upright();
    diverged[Index::kPhiX] = std::numeric_limits<double>::quiet_NaN();
    const QImage image = Render(drawing, QRectF(0, 0, 600, 300), diverged.data(), nullptr, 1.0);
    QCOMPARE(CountColour(image, style::kBody), 0);
    Render(drawing, QRectF(0, 0, 600, 300), nullptr, nullptr, 0.0);
  }

  void FittedViewsHoldTheRun() {
    BallbotDrawing drawing{BallbotParameters{}};
    const Trajectory fall = Fall();
    drawing.SetTrajectory(fall);
    const QRectF viewport(0, 0, 900, 450);
    const ViewTransform side = drawing.SideTransform(viewport);
    const ViewTransform top = drawing.TopTransform(viewport);
    const QRectF side_rect = drawing.SideRect(viewport);
    const QRectF top_rect = drawing.TopRect(viewport);
    for (int k = 0; k < fall.steps(); ++k) {
      const double* s = fall.states.data() + k * Ballbot::kStateDim;
      const QPointF body_top = drawing.SideBodyTop(s);
      QVERIFY(side_rect.contains(side.Map(body_top.x(), body_top.y())));
      const QPointF ball = drawing.TopBallCentre(s);
      QVERIFY(top_rect.contains(top.Map(ball.x(), ball.y())));
    }
    // The views and the torque panel do not overlap.
    QVERIFY(!side_rect.intersects(drawing.TorqueRect(viewport)));
    QVERIFY(!top_rect.intersects(drawing.TorqueRect(viewport)));
    QVERIFY(!side_rect.intersects(top_rect));
  }
};

}  // namespace bps::widgets

QTEST_MAIN(bps::widgets::BallbotDrawingTest)
#include "ballbot_drawing_test.moc"
