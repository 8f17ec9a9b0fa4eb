#pragma once
/// The plant animation of the workbench (issue 5, item 4): a test run played back through the
/// plant's drawing, with play / pause, a speed choice (0.25x to 4x real time), a time slider to
/// scrub, and a caption. Playback loops at the end of the run. The view repaints on a ~30 fps
/// timer that runs only while playing, so a paused animation costs nothing.
///
///   auto* view = new AnimationView(parent);
///   view->SetDrawing(MakePlantDrawing(experiment));  // nullptr: "No drawing for this plant"
///   view->SetTrajectory(test_run);                    // again whenever the test run refreshes
///   view->Play();

#include <array>
#include <memory>

#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <QWidget>

#include "animation/plant_drawing.h"
#include "animation/playback_clock.h"
#include "rollout/episode.h"

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace bps::widgets {

class AnimationCanvas;

class AnimationView : public QWidget {
  Q_OBJECT

 public:
  /// Frame interval of the playback timer (ms), about 30 frames per second.
  static constexpr int kFrameIntervalMs = 33;
  /// The speeds offered (real-time factors), in the order of the speed box.
  static constexpr std::array<double, 5> kSpeeds = {0.25, 0.5, 1.0, 2.0, 4.0};

  explicit AnimationView(QWidget* parent = nullptr);
  ~AnimationView() override;

  /// The plant's drawing (from MakePlantDrawing). nullptr shows "No drawing for this plant".
  /// The current trajectory is handed to the new drawing.
  void SetDrawing(std::unique_ptr<PlantDrawing> drawing);
  /// Replaces the run shown. The time is kept (wrapped into the new run) and a playing view
  /// keeps playing, so a test run refreshed every few seconds does not restart the picture.
  void SetTrajectory(const bps::Trajectory& trajectory);

  void Play();
  void Pause();
  void TogglePlaying();
  bool playing() const { return timer_.isActive(); }

  /// Real-time factor, > 0; the speed box shows the nearest of kSpeeds.
  void SetSpeed(double factor);
  double speed() const { return clock_.speed(); }

  /// Jumps to time `t` (s), clamped to the run.
  void SetTime(double t);
  double time() const { return clock_.time(); }
  /// Time of the run's last sample (s).
  double duration() const { return clock_.duration(); }
  /// What the timer does each frame: advances by `wall_seconds` of real time at the current
  /// speed, looping at the end, and repaints.
  void Advance(double wall_seconds);

  bool has_drawing() const { return drawing_ != nullptr; }
  const bps::Trajectory& trajectory() const { return trajectory_; }
  /// The current frame as an image of `size` pixels (for exports and screenshots).
  QImage RenderFrame(const QSize& size) const;
  /// Paints the current frame (background included) into `viewport`; the canvas calls this.
  void PaintFrame(QPainter& painter, const QRectF& viewport) const;

 signals:
  void TimeChanged(double t);
  void PlayingChanged(bool playing);

 private:
  void OnTick();
  void OnSliderMoved(int row);
  void OnSpeedChosen(int index);
  /// Puts the slider, time label, play button and caption in line with the state.
  void SyncControls();
  void UpdateCaption();

  bps::Trajectory trajectory_;
  std::unique_ptr<PlantDrawing> drawing_;
  PlaybackClock clock_;
  QTimer timer_;
  QElapsedTimer wall_clock_;

  AnimationCanvas* canvas_ = nullptr;
  QToolButton* play_button_ = nullptr;
  QComboBox* speed_box_ = nullptr;
  QSlider* time_slider_ = nullptr;
  QLabel* time_label_ = nullptr;
  QLabel* caption_ = nullptr;
};

}  // namespace bps::widgets
