#pragma once
// A stand-in for a device behind the EpisodeSource interface, for the tests of the layers that
// take one: it runs the simulator but hides it (simulated_model() is null, so callers take the
// device path), and aborts on chosen calls as a lost link or an e-stop would.

#include <set>
#include <utility>

#include "rollout/episode_source.h"
#include "rollout/simulated_episode_source.h"

namespace bps::testing {

class ScriptedDeviceSource final : public EpisodeSource {
 public:
  /// Calls whose 0-based index is in `aborted_calls` abort without drawing from the generator
  /// (a device that stops draws nothing on the host); the others run the simulator.
  explicit ScriptedDeviceSource(const EpisodeModel& model, std::set<int> aborted_calls = {})
      : simulator_(model), aborted_calls_(std::move(aborted_calls)) {}

  double gamma() const override { return simulator_.gamma(); }
  int horizon() const override { return simulator_.horizon(); }
  const Policy& policy() const override { return simulator_.policy(); }
  int calls() const { return calls_; }

 private:
  EpisodeOutcome DoRun(const double* theta, const EpisodeRequest& request, Rng& rng,
                       Trajectory* recording) override {
    const int call = calls_++;
    if (aborted_calls_.count(call) > 0) {
      if (recording != nullptr) *recording = Trajectory{};  // nothing usable was recorded
      return EpisodeOutcome::Aborted(AbortReason::kEmergencyStop);
    }
    return simulator_.Run(theta, request, rng, recording);
  }

  SimulatedEpisodeSource simulator_;
  std::set<int> aborted_calls_;
  int calls_ = 0;
};

}  // namespace bps::testing
