#include "animation/animation_view.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

#include "animation/drawing_style.h"

namespace bps::widgets {

/// The picture area: paints whatever frame its view says is current.
class AnimationCanvas final : public QWidget {
 public:
  explicit AnimationCanvas(AnimationView* view) : QWidget(view), view_(view) {
    setMinimumSize(320, 200);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setObjectName("animation_canvas");
    setAttribute(Qt::WA_OpaquePaintEvent);  // PaintFrame fills every pixel
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    view_->PaintFrame(painter, QRectF(rect()));
  }

 private:
  AnimationView* view_;
};

namespace {

// A stalled event loop (a modal dialog, a debugger) must not make the picture leap ahead:
// one frame advances by at most this much wall time (s).
constexpr double kLongestFrame = 0.2;

QString SpeedLabel(double factor) {
  return AnimationView::tr("%1x").arg(factor);
}

}  // namespace

AnimationView::AnimationView(QWidget* parent) : QWidget(parent) {
  canvas_ = new AnimationCanvas(this);

  play_button_ = new QToolButton(this);
  play_button_->setObjectName("animation_play");
  play_button_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  connect(play_button_, &QToolButton::clicked, this, &AnimationView::TogglePlaying);

  speed_box_ = new QComboBox(this);
  speed_box_->setObjectName("animation_speed");
  speed_box_->setToolTip(tr("Playback speed relative to real time"));
  for (double factor : kSpeeds) speed_box_->addItem(SpeedLabel(factor), factor);
  speed_box_->setCurrentIndex(2);  // 1x
  connect(speed_box_, &QComboBox::currentIndexChanged, this, &AnimationView::OnSpeedChosen);

  time_slider_ = new QSlider(Qt::Horizontal, this);
  time_slider_->setObjectName("animation_time");
  time_slider_->setToolTip(tr("Drag to move through the test run"));
  connect(time_slider_, &QSlider::valueChanged, this, &AnimationView::OnSliderMoved);

  time_label_ = new QLabel(this);
  time_label_->setObjectName("animation_time_label");
  time_label_->setMinimumWidth(time_label_->fontMetrics().horizontalAdvance("000.00 / 000.00 s"));
  time_label_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

  caption_ = new QLabel(this);
  caption_->setObjectName("animation_caption");
  caption_->setWordWrap(true);

  auto* controls = new QHBoxLayout;
  controls->addWidget(play_button_);
  controls->addWidget(new QLabel(tr("Speed:"), this));
  controls->addWidget(speed_box_);
  controls->addWidget(time_slider_, 1);
  controls->addWidget(time_label_);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(canvas_, 1);
  layout->addLayout(controls);
  layout->addWidget(caption_);

  timer_.setInterval(kFrameIntervalMs);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &AnimationView::OnTick);

  SyncControls();
  UpdateCaption();
}

AnimationView::~AnimationView() = default;

void AnimationView::SetDrawing(std::unique_ptr<PlantDrawing> drawing) {
  drawing_ = std::move(drawing);
  if (drawing_ != nullptr) drawing_->SetTrajectory(trajectory_);
  UpdateCaption();
  canvas_->update();
}

void AnimationView::SetTrajectory(const bps::Trajectory& trajectory) {
  trajectory_ = trajectory;
  if (drawing_ != nullptr) drawing_->SetTrajectory(trajectory_);
  clock_.SetDuration(RunDuration(trajectory_));
  SyncControls();
  UpdateCaption();
  canvas_->update();
  emit TimeChanged(clock_.time());
}

void AnimationView::Play() {
  if (playing()) return;
  wall_clock_.start();
  timer_.start();
  SyncControls();
  emit PlayingChanged(true);
}

void AnimationView::Pause() {
  if (!playing()) return;
  timer_.stop();
  SyncControls();
  emit PlayingChanged(false);
}

void AnimationView::TogglePlaying() {
  if (playing()) {
    Pause();
  } else {
    Play();
  }
}

void AnimationView::SetSpeed(double factor) {
  clock_.SetSpeed(factor);
  SyncControls();
}

void AnimationView::SetTime(double t) {
  clock_.SetTime(t);
  SyncControls();
  canvas_->update();
  emit TimeChanged(clock_.time());
}

void AnimationView::Advance(double wall_seconds) {
  clock_.Advance(wall_seconds);
  SyncControls();
  canvas_->update();
  emit TimeChanged(clock_.time());
}

void AnimationView::OnTick() {
  const double elapsed = 1e-3 * static_cast<double>(wall_clock_.restart());
  Advance(std::min(elapsed, kLongestFrame));
}

void AnimationView::OnSliderMoved(int row) {
  if (!(trajectory_.dt > 0.0)) return;
  SetTime(row * trajectory_.dt);
}

void AnimationView::OnSpeedChosen(int index) {
  if (index < 0 || index >= static_cast<int>(kSpeeds.size())) return;
  clock_.SetSpeed(kSpeeds[index]);
}

void AnimationView::SyncControls() {
  const QSignalBlocker block_slider(time_slider_);
  const QSignalBlocker block_speed(speed_box_);
  const int rows = StateRows(trajectory_);
  time_slider_->setEnabled(rows > 1);
  time_slider_->setRange(0, std::max(0, rows - 1));
  if (rows > 0) time_slider_->setValue(RowAt(trajectory_, clock_.time()));
  time_label_->setText(tr("%1 / %2 s")
                           .arg(clock_.time(), 0, 'f', 2)
                           .arg(clock_.duration(), 0, 'f', 2));

  // The speed box shows the offered speed nearest to the clock's (by ratio).
  int nearest = 0;
  for (int i = 1; i < static_cast<int>(kSpeeds.size()); ++i) {
    if (std::abs(std::log(kSpeeds[i] / clock_.speed())) <
        std::abs(std::log(kSpeeds[nearest] / clock_.speed()))) {
      nearest = i;
    }
  }
  speed_box_->setCurrentIndex(nearest);

  const bool is_playing = playing();
  play_button_->setText(is_playing ? tr("Pause") : tr("Play"));
  play_button_->setIcon(style()->standardIcon(is_playing ? QStyle::SP_MediaPause
                                                         : QStyle::SP_MediaPlay));
  play_button_->setToolTip(is_playing ? tr("Pause the animation")
                                      : tr("Play the test run, looping at the end"));
}

void AnimationView::UpdateCaption() {
  QString text;
  if (drawing_ == nullptr) {
    text = tr("No drawing for this plant.");
  } else {
    text = drawing_->Caption();
  }
  if (trajectory_.failed_at > 0) {
    text += QLatin1Char(' ') + tr("This run failed at step %1 (t = %2 s).")
                                   .arg(trajectory_.failed_at)
                                   .arg((trajectory_.failed_at - 1) * trajectory_.dt, 0, 'f', 2);
  }
  caption_->setText(text);
}

void AnimationView::PaintFrame(QPainter& painter, const QRectF& viewport) const {
  painter.fillRect(viewport, QColor(drawing_style::kBackground));
  if (drawing_ == nullptr) {
    drawing_style::DrawMessage(painter, viewport, tr("No drawing for this plant"));
    return;
  }
  if (StateRows(trajectory_) == 0) {
    drawing_style::DrawMessage(painter, viewport, tr("No test run to show yet"));
    return;
  }
  std::vector<double> state(trajectory_.state_dim);
  StateAt(trajectory_, clock_.time(), state.data());
  drawing_->Paint(painter, viewport, state.data(), ActionAt(trajectory_, clock_.time()),
                  clock_.time());
}

QImage AnimationView::RenderFrame(const QSize& size) const {
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  QPainter painter(&image);
  PaintFrame(painter, QRectF(QPointF(0.0, 0.0), QSizeF(size)));
  return image;
}

}  // namespace bps::widgets
