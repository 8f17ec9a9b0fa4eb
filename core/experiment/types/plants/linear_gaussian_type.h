#pragma once
/// The linear-Gaussian test plant in an experiment file (SPEC.md 3.4): "plant": {"type":
/// "linear_gaussian", "A", "B", "W", "m0", "S0", "dt"}. It has no physical defaults: A, B, W,
/// m0 and S0 are required (dt defaults to 1), and so are the reward's matrices, weights and box
/// and the proposal covariance. Its states are named "s1", "s2", ...

namespace bps {

class PlantType;
const PlantType& LinearGaussianPlantType();

}  // namespace bps
