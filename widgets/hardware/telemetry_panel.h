#pragma once
/// The live telemetry of a device episode (issue 15, point 5): the end effector's path against
/// the reference circle, the tracking error and the applied torques over the last seconds.
/// Fed frame by frame (AddTelemetry) on the GUI thread by the Hardware dock's poll timer; every
/// repaint is a QPainter polyline (strip_chart.h, xy_path_view.h), so the panel keeps up with
/// 1 kHz telemetry at the dock's ~33 Hz poll without holding the GUI thread.
///
/// Tracking error |x_ref(t) - x| in mm, t = (tick - 1) / control_rate, with x_ref the circle of
/// the episode's reference parameters (circle_reference.h). Samples are thinned to every
/// kSampleStride-th tick for display (200 points per second and signal).

#include <cstdint>

#include <QWidget>

#include "link/protocol/messages.h"

class QLabel;

namespace bps::widgets {

class StripChart;
class XyPathView;

class TelemetryPanel : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kSampleStride = 5;

  explicit TelemetryPanel(QWidget* parent = nullptr);

  /// The device's limits (torque range, workspace box, control rate) from the handshake.
  void SetLimits(const bps::link::DeviceLimits& limits);
  /// The reference of the episodes that follow (the thesis' circle unless set).
  void SetReference(const bps::link::ReferenceParameters& reference);
  /// One telemetry frame; frames of a new episode clear the plots.
  void AddTelemetry(const bps::link::Telemetry& frame);

  std::uint32_t episode_id() const { return episode_id_; }
  /// The latest tracking error (mm) and ticks shown of the current episode.
  double latest_error_mm() const { return latest_error_mm_; }
  std::uint32_t latest_tick() const { return latest_tick_; }
  StripChart* error_chart() const { return error_; }
  StripChart* torque_chart() const { return torques_; }
  XyPathView* path_view() const { return path_; }

 private:
  void StartEpisode(std::uint32_t episode_id);

  bps::link::DeviceLimits limits_;
  bool limits_set_ = false;
  bps::link::ReferenceParameters reference_;
  std::uint32_t episode_id_ = 0;
  std::uint32_t latest_tick_ = 0;
  double latest_error_mm_ = 0.0;
  XyPathView* path_ = nullptr;
  StripChart* error_ = nullptr;
  StripChart* torques_ = nullptr;
  QLabel* caption_ = nullptr;
};

}  // namespace bps::widgets
