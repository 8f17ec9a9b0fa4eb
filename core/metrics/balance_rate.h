#pragma once
/// How often a learned policy succeeds from many starts (issue 13, "the balance rate of its
/// posterior mean (100 noise-free test runs)"): the share of noise-free test runs
/// (metrics/test_run.h) that succeed (TestRunSucceeded: the cart-pole's pole within 12 deg
/// for the whole horizon) from `starts` initial states drawn from the plant's own initial
/// distribution (the cart-pole's eta: phi and p uniform in their half-widths). One test run
/// from the fixed 10 deg start says whether a gain works there; many random starts say
/// whether it works where the task starts.

#include <cstdint>

#include <Eigen/Core>

namespace bps {

class ExperimentModel;

struct BalanceRate {
  int balanced = 0;  ///< runs that succeeded
  int starts = 0;    ///< runs made
  /// balanced / starts; 0 when no run was made.
  double rate() const { return starts > 0 ? static_cast<double>(balanced) / starts : 0.0; }
};

/// The default number of starts and the starts' generator seed: fixed, so that two policies
/// (two methods, two seeds of one method) are judged from the same starts.
inline constexpr int kBalanceStarts = 100;
inline constexpr std::uint64_t kBalanceStartSeed = 20131;

/// Runs `starts` >= 0 noise-free test runs of `theta` from initial states drawn from
/// `model`'s plant with a generator seeded `seed`. A non-finite theta balances nowhere (0 of
/// starts, no run made); std::invalid_argument when theta's size is not the policy's.
BalanceRate MeasureBalanceRate(const ExperimentModel& model, const Eigen::VectorXd& theta,
                               int starts = kBalanceStarts,
                               std::uint64_t seed = kBalanceStartSeed);

}  // namespace bps
