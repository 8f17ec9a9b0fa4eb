// PmmhRunner's checkpoint: the chain's state (samplers/metropolis_hastings.h) as JSON. Doubles
// are written by nlohmann's shortest round-trip form, so they read back bit for bit; JSON has
// no infinities, so a -inf estimate (an aborted or failed initial state) is the string "-inf".

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/run/pmmh_run.h"
#include "experiment/run/pmmh_runner.h"

namespace bps {

namespace {

nlohmann::json Number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return value;
}

double ReadNumber(const nlohmann::json& json, const std::string& what) {
  if (json.is_number()) return json.get<double>();
  if (json.is_string()) {
    const std::string text = json.get<std::string>();
    if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (text == "inf") return std::numeric_limits<double>::infinity();
    if (text == "-inf") return -std::numeric_limits<double>::infinity();
  }
  throw std::invalid_argument("checkpoint: " + what + ": expected a number");
}

const nlohmann::json& Field(const nlohmann::json& object, const char* key,
                            const std::string& where) {
  if (!object.is_object() || !object.contains(key)) {
    throw std::invalid_argument("checkpoint: " + where + "missing \"" + key + "\"");
  }
  return object.at(key);
}

}  // namespace

std::string PmmhRunner::SaveCheckpoint() const {
  if (!initialized_) throw std::logic_error("PmmhRunner::SaveCheckpoint before Initialize");
  if (chains() != 1) {
    throw std::logic_error("PmmhRunner::SaveCheckpoint: a checkpoint holds one chain, this run "
                           "has " + std::to_string(chains()));
  }
  const MetropolisHastingsState state = samplers_[0]->SaveState();
  nlohmann::json samples = nlohmann::json::array();
  for (const ChainSample& sample : state.samples) {
    nlohmann::json theta = nlohmann::json::array();
    for (Eigen::Index k = 0; k < sample.theta.size(); ++k) theta.push_back(sample.theta[k]);
    samples.push_back({{"iteration", sample.iteration},
                       {"theta", theta},
                       {"log_j_hat", Number(sample.log_j_hat)},
                       {"log_prior", Number(sample.log_prior)},
                       {"accepted", sample.accepted},
                       {"aborted", sample.aborted},
                       {"chain", sample.chain}});
  }
  nlohmann::json json = {{"samples", samples},
                         {"accepted", state.accepted},
                         {"nan_count", state.nan_count},
                         {"aborted_count", state.aborted_count},
                         {"rng", state.rng},
                         {"proposal", state.proposal}};
  // An adaptive run's scale column: what each row's proposal was drawn with cannot be
  // recomputed from the chain, so the checkpoint carries it (the last column of each record).
  if (adaptive_proposal() != nullptr) {
    nlohmann::json scales = nlohmann::json::array();
    for (const IterationRecord& record : records_) scales.push_back(Number(record.values.back()));
    json["scales"] = scales;
  }
  return json.dump();
}

void PmmhRunner::RestoreCheckpoint(const std::string& checkpoint) {
  if (chains() != 1) {
    throw std::invalid_argument("checkpoint: a checkpoint holds one chain, but this experiment "
                                "runs " + std::to_string(chains()) + " (algorithm.chains)");
  }
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(checkpoint);
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(std::string("checkpoint: malformed JSON: ") + error.what());
  }
  MetropolisHastingsState state;
  std::vector<double> scales;
  try {
    const nlohmann::json& samples = Field(json, "samples", "");
    if (!samples.is_array()) throw std::invalid_argument("checkpoint: samples: expected an array");
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const std::string where = "samples[" + std::to_string(i) + "]: ";
      const nlohmann::json& row = samples[i];
      ChainSample sample;
      sample.iteration = Field(row, "iteration", where).get<int>();
      const nlohmann::json& theta = Field(row, "theta", where);
      sample.theta.resize(static_cast<Eigen::Index>(theta.size()));
      for (std::size_t k = 0; k < theta.size(); ++k) {
        sample.theta[static_cast<Eigen::Index>(k)] = ReadNumber(theta[k], where + "theta");
      }
      sample.log_j_hat = ReadNumber(Field(row, "log_j_hat", where), where + "log_j_hat");
      sample.log_prior = ReadNumber(Field(row, "log_prior", where), where + "log_prior");
      sample.accepted = Field(row, "accepted", where).get<bool>();
      sample.aborted = Field(row, "aborted", where).get<bool>();
      sample.chain = Field(row, "chain", where).get<int>();
      state.samples.push_back(std::move(sample));
    }
    state.accepted = Field(json, "accepted", "").get<int>();
    state.nan_count = Field(json, "nan_count", "").get<int>();
    state.aborted_count = Field(json, "aborted_count", "").get<int>();
    state.rng = Field(json, "rng", "").get<std::string>();
    state.proposal = Field(json, "proposal", "").get<std::string>();
    if (json.contains("scales")) {
      const nlohmann::json& list = json.at("scales");
      if (!list.is_array()) throw std::invalid_argument("checkpoint: scales: expected an array");
      for (std::size_t i = 0; i < list.size(); ++i) {
        scales.push_back(ReadNumber(list[i], "scales[" + std::to_string(i) + "]"));
      }
    }
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(std::string("checkpoint: wrong type: ") + error.what());
  }
  Rebuild();
  pool_.reset();
  const bool adaptive = adaptive_proposal() != nullptr;
  if (adaptive && scales.size() != state.samples.size()) {
    throw std::invalid_argument("checkpoint: an adaptive run needs \"scales\", one per sample (" +
                                std::to_string(state.samples.size()) + "), got " +
                                std::to_string(scales.size()));
  }
  if (!adaptive && !scales.empty()) {
    throw std::invalid_argument("checkpoint: \"scales\" of an adaptive run, but this run is "
                                "plain PMMH");
  }
  samplers_[0]->Restore(state);
  diagnostics_.reset();  // they were of the chain before the restore
  records_.clear();
  records_.reserve(static_cast<std::size_t>(iterations_total()) + 1);
  const std::vector<ChainSample>& restored = samplers_[0]->samples();
  for (std::size_t i = 0; i < restored.size(); ++i) {
    records_.push_back(ToRecord(restored[i], adaptive ? scales[i] : 0.0));
  }
  queued_.assign(1, {});
  queue_next_ = 0;
  queue_size_ = 0;
  initialized_ = true;
}

}  // namespace bps
