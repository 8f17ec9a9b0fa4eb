#include "animation/plant_drawing_registry.h"

#include <functional>
#include <string>
#include <vector>

#include "animation/ballbot_drawing.h"
#include "animation/cart_pole_drawing.h"
#include "animation/five_bar_drawing.h"
#include "plants/ballbot/ballbot.h"
#include "plants/cart_pole.h"
#include "plants/pantograph/pantograph.h"

namespace bps::widgets {
namespace {

TrackLimits CartTrackLimits(const bps::Experiment& experiment) {
  TrackLimits limits;
  for (const BoxBoundSpec& bound : bps::RewardBox(experiment)) {
    if (bound.state == "p" && bound.upper > bound.lower) {
      limits.lower = bound.lower;
      limits.upper = bound.upper;
    }
  }
  return limits;
}

struct DrawingEntry {
  const char* plant_type;
  std::function<std::unique_ptr<PlantDrawing>(const bps::Experiment&)> make;
};

// One line per plant with a picture; the linear-Gaussian plant has none.
const std::vector<DrawingEntry>& Drawings() {
  static const std::vector<DrawingEntry> drawings = {
      {"cart_pole",
       [](const bps::Experiment& experiment) {
         return std::make_unique<CartPoleDrawing>(
             experiment.plant.As<bps::CartPoleParameters>(), CartTrackLimits(experiment));
       }},
      {"pantograph",
       [](const bps::Experiment& experiment) {
         return std::make_unique<FiveBarDrawing>(
             experiment.plant.As<bps::PantographParameters>());
       }},
      {"ballbot",
       [](const bps::Experiment& experiment) {
         return std::make_unique<BallbotDrawing>(experiment.plant.As<bps::BallbotParameters>());
       }},
  };
  return drawings;
}

}  // namespace

std::unique_ptr<PlantDrawing> MakePlantDrawing(const bps::Experiment& experiment) {
  for (const DrawingEntry& entry : Drawings()) {
    if (experiment.plant.type() == entry.plant_type) return entry.make(experiment);
  }
  return nullptr;
}

}  // namespace bps::widgets
