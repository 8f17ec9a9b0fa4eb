#pragma once
/// The policy-gradient methods in an experiment file (Alg. 1-3): "algorithm": {"type":
/// "reinforce" | "gpomdp" | "enac", "iterations", "episodes", "learning_rate" or "eps",
/// "baseline", "initial_theta"}; the parameters are PolicyGradientOptions, whose method the type
/// sets. Defaults: thesis 5.2's 500 iterations x 100 episodes, the optimal baseline (eNAC
/// accepts and ignores it: its v plays the baseline's role), initial theta 0, and the step:
/// "learning_rate" gives the fixed step theta += alpha g, "eps" the normalised step alpha =
/// sqrt(eps / g^T g); give at most one; with neither the step is normalised with eps = 0.1.

namespace bps {

class AlgorithmType;
const AlgorithmType& ReinforceAlgorithmType();
const AlgorithmType& GpomdpAlgorithmType();
const AlgorithmType& EnacAlgorithmType();

}  // namespace bps
