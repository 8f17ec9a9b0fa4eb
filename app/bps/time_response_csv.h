#pragma once
/// The time response of one episode as CSV, one row per step: t (s, = (step - 1) dt; omitted
/// when the plant's state carries its own "t", as the pantograph's does), each state and action
/// by name in SI units, the reward r, then the plant's output signals (the pantograph's joint
/// torques tau1, tau2 in N m after saturation and its path x, y, x_ref, y_ref in m). What
/// `bps simulate --out` writes, and `bps hw tune`'s test_run.csv.

#include <cstdio>

#include "rollout/episode.h"
#include "rollout/plant.h"

namespace bps::cli {

/// Writes the header and every step of `trajectory` (recorded from `plant`) to `file`.
void WriteTimeResponseCsv(std::FILE* file, const Trajectory& trajectory, const Plant& plant);

}  // namespace bps::cli
