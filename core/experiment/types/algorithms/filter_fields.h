#pragma once
/// Internal to the experiment layer: the particle filter's keys (Alg. 7) of the sections whose
/// estimate of J is a particle filter's, "pmmh" and "smc_tempered":
///   "particles": int >= 1        (default 1: the thesis' 5.2 and the hardware's Alg. 11)
///   "resampling": "multinomial" | "systematic" | "stratified" | "residual" (default
///                                multinomial, as Alg. 7)
///   "ess_threshold": in [0, 1]   (default 1: resample at every step, as Alg. 7)
/// One place for their rows, reading, writing and checks, so the two samplers read a filter
/// alike.

#include <string>
#include <vector>

#include "experiment/json/json_fields.h"
#include "experiment/schema/option_entry.h"
#include "filters/particle_filter.h"

namespace bps::internal {

/// The names "resampling" takes, in the documented order.
const std::vector<std::string>& ResamplingNames();
/// The three rows ("algorithm.particles", "algorithm.resampling", "algorithm.ess_threshold"),
/// in that order.
const std::vector<OptionEntry>& FilterRows();

/// The options from the keys present (each absent key its default); throws ExperimentError
/// naming the key for a value of the wrong JSON type or an unknown resampling scheme.
ParticleFilterOptions ReadFilterFields(const ObjectFields& fields);
/// Writes the three keys.
void WriteFilterFields(const ParticleFilterOptions& options, Json& json);
/// Each value against its row's range: ExperimentError("algorithm.particles", "must be ...").
void ValidateFilterFields(const ParticleFilterOptions& options);

}  // namespace bps::internal
