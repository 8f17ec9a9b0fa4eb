#include "animation/playback_clock.h"

#include <algorithm>
#include <cmath>

namespace bps::widgets {
namespace {

// Times set from a row index (k * dt) must land on row k, not k - 1 through rounding: a
// nanosecond of slack is far below any sampling time a plant uses.
constexpr double kRowSlack = 1e-9;

double RowPosition(const Trajectory& trajectory, double t) {
  const int rows = StateRows(trajectory);
  if (rows <= 1 || !(trajectory.dt > 0.0) || !std::isfinite(t)) return 0.0;
  return std::clamp(t / trajectory.dt, 0.0, static_cast<double>(rows - 1));
}

}  // namespace

int StateRows(const Trajectory& trajectory) {
  if (trajectory.state_dim <= 0) return 0;
  return static_cast<int>(trajectory.states.size() / trajectory.state_dim);
}

double RunDuration(const Trajectory& trajectory) {
  const int rows = StateRows(trajectory);
  if (rows <= 1 || !(trajectory.dt > 0.0)) return 0.0;
  return (rows - 1) * trajectory.dt;
}

int RowAt(const Trajectory& trajectory, double t) {
  const int rows = StateRows(trajectory);
  const int row = static_cast<int>(std::floor(RowPosition(trajectory, t) + kRowSlack));
  return std::clamp(row, 0, std::max(0, rows - 1));
}

void StateAt(const Trajectory& trajectory, double t, double* out) {
  const int dim = trajectory.state_dim;
  const int rows = StateRows(trajectory);
  const double position = RowPosition(trajectory, t);
  const int row = RowAt(trajectory, t);
  const double fraction = std::clamp(position - row, 0.0, 1.0);
  const double* here = trajectory.states.data() + static_cast<std::size_t>(row) * dim;
  if (row + 1 >= rows || fraction == 0.0) {
    std::copy(here, here + dim, out);
    return;
  }
  const double* next = here + dim;
  for (int k = 0; k < dim; ++k) out[k] = here[k] + fraction * (next[k] - here[k]);
}

const double* ActionAt(const Trajectory& trajectory, double t) {
  if (trajectory.action_dim <= 0) return nullptr;
  const auto action_rows = trajectory.actions.size() / trajectory.action_dim;
  const auto row = static_cast<std::size_t>(RowAt(trajectory, t));
  if (row >= action_rows) return nullptr;
  return trajectory.actions.data() + row * trajectory.action_dim;
}

void PlaybackClock::SetDuration(double seconds) {
  duration_ = std::isfinite(seconds) ? std::max(0.0, seconds) : 0.0;
  if (time_ > duration_) time_ = duration_ > 0.0 ? std::fmod(time_, duration_) : 0.0;
}

void PlaybackClock::SetSpeed(double factor) {
  if (std::isfinite(factor) && factor > 0.0) speed_ = factor;
}

void PlaybackClock::SetTime(double t) {
  time_ = std::isfinite(t) ? std::clamp(t, 0.0, duration_) : 0.0;
}

void PlaybackClock::Advance(double wall_seconds) {
  if (!(wall_seconds > 0.0) || !std::isfinite(wall_seconds)) return;
  if (duration_ <= 0.0) {
    time_ = 0.0;
    return;
  }
  time_ += wall_seconds * speed_;
  if (time_ > duration_) time_ = std::fmod(time_, duration_);
}

}  // namespace bps::widgets
