#pragma once
/// The interface every plant's animation implements (the cart and pole, the five-bar linkage,
/// and each later plant): a drawing is built from the plant's parameters, told once per test run
/// which trajectory it will show (to fit its world-to-view transform and keep what it needs of
/// the run's history), then asked to paint single frames.
///
/// Adding a plant's drawing is one class implementing this and one line in MakePlantDrawing
/// (plant_drawing_registry.h).

#include <QCoreApplication>
#include <QPainter>
#include <QRectF>
#include <QString>

#include "rollout/episode.h"

namespace bps::widgets {

class PlantDrawing {
 public:
  virtual ~PlantDrawing() = default;

  /// Fits the world-to-view transform to every point the run `trajectory` will show (so the
  /// picture does not jump from frame to frame) and keeps what the drawing shows of the run's
  /// history (e.g. the five-bar's traced path). Non-finite states are ignored. Call once per
  /// trajectory, before Paint; without a call the drawing uses its plant's default extent.
  virtual void SetTrajectory(const Trajectory& trajectory) = 0;

  /// Paints one frame into `viewport` (pixels): the plant in `state` (state_dim values, SI units
  /// as in the core) under `action` (action_dim values, SI; nullptr when there is none, e.g. after
  /// the last step) at time `t` (s from the start of the run), with the time written on it. A
  /// state with a non-finite component is not drawn; a message says the run diverged. Does not
  /// fill the background (the caller does) and leaves the painter's state as it found it.
  virtual void Paint(QPainter& painter, const QRectF& viewport, const double* state,
                     const double* action, double t) const = 0;

  /// A one-line legend for the picture, translated (e.g. "Cart-pole: pole 0.60 m, ...").
  virtual QString Caption() const = 0;
};

}  // namespace bps::widgets
