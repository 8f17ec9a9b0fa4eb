#pragma once
/// Which drawing animates which plant: one line per plant type (Ceres' factory switch; STYLE.md
/// "Adding an algorithm is a fixed small change").

#include <memory>

#include "animation/plant_drawing.h"
#include "experiment/experiment.h"

namespace bps::widgets {

/// The drawing of `experiment.plant.type`, built from its parameters (and, for the cart-pole,
/// the track limits of the reward's box on "p" when it has one, else +-1.5 m); nullptr for a plant
/// without a drawing (AnimationView then says so).
std::unique_ptr<PlantDrawing> MakePlantDrawing(const bps::Experiment& experiment);

}  // namespace bps::widgets
