#pragma once
/// The ballbot plant in an experiment file (thesis 5.4, SPEC.md 3.3): "plant": {"type":
/// "ballbot", ...BallbotParameters by field name...}, every key with its default. Its task
/// defaults are thesis 5.4's: Q = diag(1000, 50, 100, 50, 20, 10, 20, 10, 20, 10) on the state
/// in the plant's order, C = 0.001 I, the region |phi_x|, |phi_y| <= 20 deg (eq. 5.19), and a
/// Sigma_q for the 3 x 10 linear gain (see DefaultProposalCov in the .cpp).

namespace bps {

class PlantType;
const PlantType& BallbotPlantType();

}  // namespace bps
