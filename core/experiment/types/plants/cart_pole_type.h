#pragma once
/// The cart-pole plant in an experiment file (thesis 5.2.1, SPEC.md 3.1): "plant": {"type":
/// "cart_pole", ...CartPoleParameters by field name...}, every key with its default. Its task
/// defaults are thesis 5.2's: Q = diag(12, 1.25, 2, 0.25), C = [[0.01]], the region |phi| <= 12
/// deg and |p| <= 1.5 m, absolute weights (3, 0.85, 0, 0) and (0.1), Sigma_q = diag(10, 1, 1, 1)
/// for the linear policy and diag(1, 0.1) for the fuzzy controller's (k_e, k_d).

namespace bps {

class PlantType;
const PlantType& CartPolePlantType();

}  // namespace bps
