#include "hardware/telemetry_panel.h"

#include <cmath>
#include <vector>

#include <QLabel>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "hardware/strip_chart.h"
#include "hardware/xy_path_view.h"
#include "plants/pantograph/circle_reference.h"

namespace bps::widgets {
namespace {

bps::CircleReference Circle(const bps::link::ReferenceParameters& p) {
  bps::CircleReference circle;
  circle.centre = Eigen::Vector2d(p.center_x, p.center_y);
  circle.radius = p.radius;
  circle.period = p.period > 0.0 ? p.period : 2.5;  // the device refuses period <= 0 anyway
  circle.ramp_time = std::max(p.ramp_time, 0.0);
  circle.phase = p.phase;
  return circle;
}

}  // namespace

TelemetryPanel::TelemetryPanel(QWidget* parent) : QWidget(parent) {
  caption_ = new QLabel(tr("No episode yet: telemetry appears here while the device runs one."),
                        this);
  caption_->setWordWrap(true);
  path_ = new XyPathView(this);
  error_ = new StripChart(this);
  error_->SetTitle(tr("tracking error"));
  error_->SetSignals({tr("|e| [mm]")}, {QColor(200, 40, 40)});
  torques_ = new StripChart(this);
  torques_->SetTitle(tr("applied torques"));
  torques_->SetSignals({tr("τ1 [N m]"), tr("τ2 [N m]")}, {QColor(25, 90, 200), QColor(0, 140, 70)});
  // The path beside the two charts: the dock is narrow and tall, and mid-session all three
  // must be in view without scrolling.
  auto* charts = new QVBoxLayout;
  charts->addWidget(error_);
  charts->addWidget(torques_);
  auto* row = new QHBoxLayout;
  row->addWidget(path_, 2);
  row->addLayout(charts, 3);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(caption_);
  layout->addLayout(row, 1);
  SetLimits(limits_);
  SetReference(reference_);
}

void TelemetryPanel::SetLimits(const bps::link::DeviceLimits& limits) {
  // Called on every poll of the link's health: repaint only when the limits change.
  const bool same = limits.torque_limit == limits_.torque_limit &&
                    limits.workspace_x_min == limits_.workspace_x_min &&
                    limits.workspace_x_max == limits_.workspace_x_max &&
                    limits.workspace_y_min == limits_.workspace_y_min &&
                    limits.workspace_y_max == limits_.workspace_y_max &&
                    limits.control_rate_hz == limits_.control_rate_hz;
  if (same && limits_set_) return;
  limits_set_ = true;
  limits_ = limits;
  torques_->SetRange(-limits.torque_limit, limits.torque_limit);
  path_->SetWorkspace(QRectF(QPointF(limits.workspace_x_min, limits.workspace_y_min),
                             QPointF(limits.workspace_x_max, limits.workspace_y_max)));
}

void TelemetryPanel::SetReference(const bps::link::ReferenceParameters& reference) {
  reference_ = reference;
  const bps::CircleReference circle = Circle(reference);
  // One revolution after the ramp, at 2 ms steps along the period.
  std::vector<QPointF> points;
  const int steps = 400;
  const double start = circle.ramp_time;
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector2d p = circle.Evaluate(start + circle.period * i / steps).position;
    points.emplace_back(p.x(), p.y());
  }
  path_->SetReference(std::move(points));
}

void TelemetryPanel::StartEpisode(std::uint32_t episode_id) {
  episode_id_ = episode_id;
  latest_tick_ = 0;
  path_->ClearActual();
  error_->Clear();
  torques_->Clear();
  caption_->setText(tr("Episode %1").arg(episode_id));
}

void TelemetryPanel::AddTelemetry(const bps::link::Telemetry& frame) {
  // Outside episodes (episode_id 0) the device reports at 25 Hz while it holds: the plots keep
  // the last episode, the caption says the device holds.
  if (frame.episode_id == 0 || frame.first_tick == 0) return;
  if (frame.episode_id != episode_id_) StartEpisode(frame.episode_id);
  const bps::CircleReference circle = Circle(reference_);
  const double rate = limits_.control_rate_hz > 0 ? limits_.control_rate_hz : 1000.0;
  const int count = std::min<int>(frame.count, bps::link::kMaxSamplesPerTelemetry);
  for (int i = 0; i < count; ++i) {
    const std::uint32_t tick = frame.first_tick + static_cast<std::uint32_t>(i);
    if (tick <= latest_tick_) continue;  // a resent sample: already shown
    latest_tick_ = tick;
    if (tick % kSampleStride != 1 % kSampleStride) continue;
    const bps::link::TelemetrySample& s = frame.samples[i];
    const double t = (tick - 1) / rate;
    const Eigen::Vector2d ref = circle.Evaluate(t).position;
    latest_error_mm_ = 1e3 * std::hypot(ref.x() - s.x, ref.y() - s.y);
    path_->AppendActual(QPointF(s.x, s.y));
    error_->Append(t, {latest_error_mm_});
    torques_->Append(t, {s.tau1, s.tau2});
  }
  caption_->setText(tr("Episode %1: %2 s of telemetry, tracking error %3 mm")
                        .arg(episode_id_)
                        .arg(latest_tick_ / rate, 0, 'f', 2)
                        .arg(latest_error_mm_, 0, 'f', 2));
}

}  // namespace bps::widgets
