#include "rollout/episode_source.h"

namespace bps {

EpisodeOutcome EpisodeOutcome::FromReturn(double discounted_return, int failed_at) {
  EpisodeOutcome outcome;
  outcome.status = failed_at > 0 ? EpisodeStatus::kFailed : EpisodeStatus::kCompleted;
  outcome.discounted_return = discounted_return;
  outcome.failed_at = failed_at;
  return outcome;
}

EpisodeOutcome EpisodeOutcome::Aborted(AbortReason reason) {
  EpisodeOutcome outcome;
  outcome.status = EpisodeStatus::kAborted;
  outcome.abort_reason = reason;
  return outcome;
}

}  // namespace bps
