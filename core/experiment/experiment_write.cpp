// ExperimentToJson: every field written out, the top level in the order experiment.h
// documents and each section by its type's descriptor, so that the file is a complete record
// of the run and ParseExperiment reads the same experiment back.
#include "experiment/experiment.h"
#include "experiment/json/json_document.h"
#include "experiment/reference_figure_json.h"
#include "experiment/types/registry.h"

namespace bps {

namespace {

using internal::Json;

// {"type": NAME, ...the descriptor's keys...}
template <class Descriptor, class Spec>
Json SectionToJson(const Descriptor& type, const Spec& spec) {
  Json json = {{"type", spec.type()}};
  type.Write(spec, json);
  return json;
}

}  // namespace

std::string ExperimentToJson(const Experiment& experiment) {
  Json json = Json::object();
  json["name"] = experiment.name;
  json["description"] = experiment.description;
  json["groups"] = experiment.groups;
  if (experiment.reference) json["reference"] = internal::ReferenceToJson(*experiment.reference);
  json["plant"] =
      SectionToJson(internal::FindPlantType(experiment.plant.type()), experiment.plant);
  json["policy"] =
      SectionToJson(internal::FindPolicyType(experiment.policy.type()), experiment.policy);
  json["reward"] =
      SectionToJson(internal::FindRewardType(experiment.reward.type()), experiment.reward);
  json["horizon"] = experiment.horizon;
  json["gamma"] = experiment.gamma;
  json["kappa"] = experiment.kappa;
  json["seed"] = experiment.seed;
  json["algorithm"] = SectionToJson(internal::FindAlgorithmType(experiment.algorithm.type()),
                                    experiment.algorithm);
  return internal::PrettyPrint(json);
}

}  // namespace bps
