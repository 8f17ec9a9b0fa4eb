#include "experiment/types/algorithms/filter_fields.h"

#include "experiment/types/number_fields.h"
#include "experiment/types/registry.h"
#include "filters/resampling.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps::internal {

namespace {

using Kind = OptionEditorKind;

enum Row { kParticles, kResampling, kEssThreshold };

}  // namespace

const std::vector<std::string>& ResamplingNames() {
  static const std::vector<std::string> names = {"multinomial", "systematic", "stratified",
                                                 "residual"};
  return names;
}

const std::vector<OptionEntry>& FilterRows() {
  static const std::vector<OptionEntry> rows = {
      {"algorithm.particles", QT_TRANSLATE_NOOP("OptionSchema", "Particles"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "N of Algorithm 7: particles per estimate of J(theta) "
                         "(thesis 5.2: 1)."),
       Kind::kInteger, 1},
      {"algorithm.resampling", QT_TRANSLATE_NOOP("OptionSchema", "Resampling"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The particle filter's resampling scheme (Algorithm 7: multinomial)."),
       Kind::kChoice, kNoLimit, kNoLimit, false, false, &ResamplingNames()},
      {"algorithm.ess_threshold", QT_TRANSLATE_NOOP("OptionSchema", "ESS threshold"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Resample when the effective sample size falls below this fraction of "
                         "N; 1 resamples at every step as Algorithm 7 does."),
       Kind::kNumber, 0, 1, false, true},
  };
  return rows;
}

ParticleFilterOptions ReadFilterFields(const ObjectFields& fields) {
  const auto read = [&fields](const char* key, auto& target, auto reader) {
    if (const Json* value = fields.Find(key)) target = reader(*value, fields.PathOf(key));
  };
  ParticleFilterOptions filter;
  // One particle: the thesis' PMMH setting for the cart-pole (5.2) and the hardware (Alg. 11).
  filter.particles = 1;
  read("particles", filter.particles, ReadInt);
  std::string resampling = ResamplingName(filter.resampling);
  read("resampling", resampling, ReadString);
  CheckKnownName(resampling, ResamplingNames(), "resampling scheme", fields.PathOf("resampling"));
  filter.resampling = *ParseResampling(resampling);
  read("ess_threshold", filter.ess_threshold, ReadNumber);
  return filter;
}

void WriteFilterFields(const ParticleFilterOptions& options, Json& json) {
  json["particles"] = options.particles;
  json["resampling"] = ResamplingName(options.resampling);
  json["ess_threshold"] = options.ess_threshold;
}

void ValidateFilterFields(const ParticleFilterOptions& options) {
  CheckInRange(options.particles, FilterRows()[kParticles], "algorithm.particles");
  CheckInRange(options.ess_threshold, FilterRows()[kEssThreshold], "algorithm.ess_threshold");
}

}  // namespace bps::internal
