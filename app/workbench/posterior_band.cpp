#include "posterior_band.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "chain_rows.h"

namespace bps::workbench {

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1.0) * std::clamp(q, 0.0, 1.0);
  const auto below = static_cast<std::size_t>(std::floor(h));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (h - static_cast<double>(below)) * (values[above] - values[below]);
}

TrajectoryBand BandOfTrajectories(const std::vector<Trajectory>& runs, double lower,
                                  double upper) {
  TrajectoryBand band;
  if (runs.empty()) return band;
  const Trajectory& first = runs.front();
  for (const Trajectory& run : runs) {
    if (run.state_dim != first.state_dim || run.action_dim != first.action_dim ||
        run.dt != first.dt) {
      throw std::invalid_argument("posterior band: the trajectories differ in dimensions or dt");
    }
    band.steps = std::max(band.steps, run.steps());
  }
  band.signal_count = first.state_dim + first.action_dim + 1;
  band.dt = first.dt;
  band.draws = static_cast<int>(runs.size());
  const auto size = static_cast<std::size_t>(band.steps) * band.signal_count;
  band.median.assign(size, 0.0);
  band.low.assign(size, 0.0);
  band.high.assign(size, 0.0);
  std::vector<double> values;
  values.reserve(runs.size());
  for (int i = 0; i < band.steps; ++i) {
    for (int s = 0; s < band.signal_count; ++s) {
      values.clear();
      for (const Trajectory& run : runs) {
        if (i >= run.steps()) continue;
        const auto step = static_cast<std::size_t>(i);
        const double value =
            s < run.state_dim ? run.states[step * run.state_dim + s]
            : s < run.state_dim + run.action_dim
                ? run.actions[step * run.action_dim + (s - run.state_dim)]
                : run.rewards[step];
        if (std::isfinite(value)) values.push_back(value);
      }
      const auto at = static_cast<std::size_t>(i) * band.signal_count + s;
      band.median[at] = Quantile(values, 0.5);
      band.low[at] = Quantile(values, lower);
      band.high[at] = Quantile(values, upper);
    }
  }
  return band;
}

std::vector<Eigen::VectorXd> PosteriorDraws(const RunRows& rows, int burn_in_percent,
                                            int count) {
  std::vector<Eigen::VectorXd> draws;
  if (rows.size() == 0 || count <= 0) return draws;
  const int burn_in = BurnInIteration(rows, burn_in_percent);
  std::vector<int> kept;
  for (int r = 0; r < rows.size(); ++r) {
    if (rows.iteration[r] >= burn_in) kept.push_back(r);
  }
  const auto n = kept.size();
  const auto m = std::min(n, static_cast<std::size_t>(count));
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t position = ((2 * j + 1) * n) / (2 * m);  // floor((j + 1/2) n / m)
    const int r = kept[position];
    Eigen::VectorXd theta(static_cast<Eigen::Index>(rows.theta.size()));
    for (std::size_t k = 0; k < rows.theta.size(); ++k) {
      theta[static_cast<Eigen::Index>(k)] = rows.theta[k][static_cast<std::size_t>(r)];
    }
    draws.push_back(std::move(theta));
  }
  return draws;
}

TrajectoryBand ComputePosteriorBand(const ExperimentModel& model,
                                    const std::vector<Eigen::VectorXd>& thetas,
                                    std::uint64_t seed) {
  std::vector<Trajectory> runs;
  runs.reserve(thetas.size());
  for (const Eigen::VectorXd& theta : thetas) runs.push_back(SimulateTestRun(model, theta, seed));
  return BandOfTrajectories(runs);
}

}  // namespace bps::workbench
