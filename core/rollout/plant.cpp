#include "rollout/plant.h"

#include <cmath>
#include <limits>

namespace bps {

namespace {

std::vector<SignalInfo> Zip(const std::vector<std::string>& names,
                            const std::vector<std::string>& units) {
  std::vector<SignalInfo> signals;
  for (std::size_t k = 0; k < names.size(); ++k) {
    signals.push_back({names[k], k < units.size() ? units[k] : std::string()});
  }
  return signals;
}

}  // namespace

bool KeepsBounds(const std::vector<StateBound>& bounds, const double* states, int steps,
                 int state_dim) {
  for (int i = 0; i < steps; ++i) {
    const double* s = states + static_cast<std::size_t>(i) * state_dim;
    for (const StateBound& bound : bounds) {
      // Written so that a NaN state breaks the bound.
      if (!(std::abs(s[bound.state]) <= bound.bound)) return false;
    }
  }
  return true;
}

std::vector<std::string> Plant::state_units() const {
  return std::vector<std::string>(state_dim());
}

std::vector<std::string> Plant::action_units() const {
  return std::vector<std::string>(action_dim());
}

std::vector<SignalInfo> Plant::StateSignals() const { return Zip(state_names(), state_units()); }

std::vector<SignalInfo> Plant::ActionSignals() const {
  return Zip(action_names(), action_units());
}

PlantTask Plant::task() const { return {}; }

void Plant::TestRunInitialState(double* s) const {
  Rng rng(kTestRunStateSeed);
  SampleInitialState(s, rng);
}

std::vector<SignalInfo> Plant::OutputSignals() const { return {}; }

void Plant::Outputs(const double*, const double*, double*) const {}

std::vector<std::string> Plant::action_names() const {
  const int da = action_dim();
  if (da == 1) return {"a"};
  std::vector<std::string> names;
  for (int j = 0; j < da; ++j) names.push_back("a" + std::to_string(j + 1));
  return names;
}

void Plant::StepBatch(const double* s, const double* a, int count, double* s_next,
                      Rng& rng) const {
  const int ds = state_dim();
  const int da = action_dim();
  std::vector<double> one_s(ds), one_a(da), one_next(ds);
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < ds; ++k) one_s[k] = s[k * count + i];
    for (int j = 0; j < da; ++j) one_a[j] = a[j * count + i];
    Step(one_s.data(), one_a.data(), one_next.data(), rng);
    for (int k = 0; k < ds; ++k) s_next[k * count + i] = one_next[k];
  }
}

int Plant::initial_state_normals() const { return -1; }

void Plant::InitialStateFromNormals(const double*, double* s) const {
  // Not for a plant whose initial_state_normals() is -1 (callers check it); NaN makes any
  // estimate from it a failure rather than a silent number. No exception: this file is also
  // built for the device (-fno-exceptions).
  for (int k = 0; k < state_dim(); ++k) s[k] = std::numeric_limits<double>::quiet_NaN();
}

int Plant::process_noise_normals() const { return 0; }

void Plant::StepBatchWithNoise(const double* s, const double* a, int count, const double*,
                               double* s_next) const {
  if (process_noise_normals() > 0) {
    // A stochastic plant that did not override this: NaN (a failure), as above.
    for (int k = 0; k < state_dim() * count; ++k) {
      s_next[k] = std::numeric_limits<double>::quiet_NaN();
    }
    return;
  }
  // A deterministic plant never draws from its generator, so one shared, never-written object
  // serves every thread and saves seeding a Mersenne Twister (2.5 kB of state) on every step.
  static Rng never_read;
  StepBatch(s, a, count, s_next, never_read);
}

void Plant::IsFailureBatch(const double* s, int count, char* failed) const {
  const int ds = state_dim();
  std::vector<double> one_s(ds);
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < ds; ++k) one_s[k] = s[k * count + i];
    failed[i] = IsFailure(one_s.data()) ? 1 : 0;
  }
}

bool Plant::IsFailure(const double* s) const {
  const int ds = state_dim();
  for (int k = 0; k < ds; ++k) {
    if (!std::isfinite(s[k])) return true;
  }
  return false;
}

}  // namespace bps
