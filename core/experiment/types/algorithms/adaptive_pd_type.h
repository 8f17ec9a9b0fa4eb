#pragma once
/// Adaptive PD (thesis Alg. 9, algorithms/adaptive_pd.h) in an experiment file: "algorithm":
/// {"type": "adaptive_pd", "iterations", "eta", "error_unit", "epsilon", "delta", "gain_floor",
/// "initial_theta"}, the parameters AdaptivePdOptions ("iterations" is max_iterations). It
/// adapts a task_space_pd policy. Defaults: at most 200 runs, eta 0.001 per time step with the
/// error in error_unit = 1e-4 m, epsilon 1e-4 (mm^2 s), delta 1e-3 (mm), gain_floor 0,
/// initial theta 0 (each >= gain_floor).

namespace bps {

class AlgorithmType;
const AlgorithmType& AdaptivePdAlgorithmType();

}  // namespace bps
