#include "animation/plant_drawing_registry.h"

#include "animation/cart_pole_drawing.h"
#include "animation/five_bar_drawing.h"

namespace bps::widgets {
namespace {

TrackLimits CartTrackLimits(const bps::Experiment& experiment) {
  TrackLimits limits;
  for (const BoxBoundSpec& bound : experiment.reward.box) {
    if (bound.state == "p" && bound.upper > bound.lower) {
      limits.lower = bound.lower;
      limits.upper = bound.upper;
    }
  }
  return limits;
}

}  // namespace

std::unique_ptr<PlantDrawing> MakePlantDrawing(const bps::Experiment& experiment) {
  const std::string& type = experiment.plant.type;
  if (type == "cart_pole") {
    return std::make_unique<CartPoleDrawing>(experiment.plant.cart_pole,
                                             CartTrackLimits(experiment));
  }
  if (type == "pantograph") return std::make_unique<FiveBarDrawing>(experiment.plant.pantograph);
  return nullptr;  // linear_gaussian has no physical picture
}

}  // namespace bps::widgets
