#pragma once
/// The time base of an animation: which frame of a trajectory is shown when, and how a wall
/// clock advances it. No Qt here beyond the widget library's conventions, so the arithmetic is
/// tested on its own (tests/widgets/animation/playback_clock_test.cpp).
///
/// Sample k (0-based row of Trajectory::states, the thesis' s_{k+1}) is shown at t = k dt; the
/// run lasts (rows - 1) dt.

#include "rollout/episode.h"

namespace bps::widgets {

/// Rows of the trajectory's state table (states.size() / state_dim; 0 for an empty run).
int StateRows(const Trajectory& trajectory);

/// The time of the last sample, (rows - 1) dt (s); 0 for a run of at most one sample.
double RunDuration(const Trajectory& trajectory);

/// The row shown at time `t` (s): the last sample at or before t, clamped to the run.
/// Requires a run with at least one row.
int RowAt(const Trajectory& trajectory, double t);

/// The state at time `t` (s), linearly interpolated between the samples around it so that slow
/// motion (0.25x with dt = 10 ms is 2.5 ms of run per 30 fps frame) moves smoothly instead of in
/// steps; clamped to the first and last sample. A non-finite neighbour makes the result
/// non-finite (the drawing then says the run diverged). Writes state_dim values to `out`.
/// Requires a run with at least one row.
void StateAt(const Trajectory& trajectory, double t, double* out);

/// The action applied over the step that contains `t` (zero-order hold, as the plant saw it),
/// or nullptr where the trajectory records no action.
const double* ActionAt(const Trajectory& trajectory, double t);

/// Playback time that advances with a wall clock at a speed factor and loops at the end.
class PlaybackClock {
 public:
  /// Sets the run's length (s, >= 0); the current time is kept, wrapped into the new run
  /// (a refreshed test run carries on from where the old one was).
  void SetDuration(double seconds);
  /// Real-time factor, > 0 (1 = real time, 0.25 = four times slower); other values are ignored.
  void SetSpeed(double factor);
  /// Jumps to `t` (s), clamped to [0, duration]; NaN goes to 0.
  void SetTime(double t);
  /// Advances by `wall_seconds` of real time times the speed; past the end it starts again
  /// from the beginning (t modulo the duration). A run of zero length stays at 0.
  void Advance(double wall_seconds);

  double time() const { return time_; }
  double speed() const { return speed_; }
  double duration() const { return duration_; }

 private:
  double time_ = 0.0;
  double speed_ = 1.0;
  double duration_ = 0.0;
};

}  // namespace bps::widgets
