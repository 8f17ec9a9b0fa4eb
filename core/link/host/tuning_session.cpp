#include "link/host/tuning_session.h"

#include <string>

#include <filesystem>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "link/host/atomic_file.h"

namespace bps::link {

namespace {

constexpr char kFormat[] = "bps-tuning-checkpoint";
constexpr int kVersion = 1;

nlohmann::json ReadCheckpoint(const std::string& path) {
  const std::string text = ReadWholeFile(path);
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error(path + ": not a checkpoint (malformed JSON: " + error.what() + ")");
  }
  if (!json.is_object() || json.value("format", "") != kFormat) {
    throw std::runtime_error(path + ": not a tuning-session checkpoint");
  }
  if (json.value("version", 0) != kVersion) {
    throw std::runtime_error(path + ": checkpoint version " +
                             std::to_string(json.value("version", 0)) + ", this bps reads " +
                             std::to_string(kVersion));
  }
  for (const char* key : {"experiment", "iterations_done", "runner", "episodes"}) {
    if (!json.contains(key)) throw std::runtime_error(path + ": checkpoint without \"" + key + "\"");
  }
  return json;
}

}  // namespace

TuningSession::TuningSession(const ExperimentModel& model, std::string directory, EpisodeLog* log)
    : model_(model),
      directory_(std::move(directory)),
      log_(log),
      runner_(ExperimentRunner::Make(model)) {
  if (runner_->chains() > 1) {
    throw ExperimentError("algorithm.chains", "a tuning session runs one chain on the device, "
                                              "not " + std::to_string(runner_->chains()) +
                                                  ": set \"chains\": 1");
  }
  if (!runner_->can_checkpoint()) {
    throw ExperimentError("algorithm.type", "a tuning session needs an algorithm that can be "
                                            "checkpointed (pmmh), not '" +
                                                model.experiment().algorithm.type() + "'");
  }
}

TuningSession::~TuningSession() = default;

std::string TuningSession::checkpoint_path() const {
  return (std::filesystem::path(directory_) / kCheckpointFile).string();
}

bool TuningSession::HasCheckpoint(const std::string& directory) {
  return std::filesystem::exists(std::filesystem::path(directory) / kCheckpointFile);
}

Experiment TuningSession::CheckpointExperiment(const std::string& directory) {
  const std::string path = (std::filesystem::path(directory) / kCheckpointFile).string();
  const nlohmann::json json = ReadCheckpoint(path);
  try {
    return ParseExperiment(json.at("experiment").dump());
  } catch (const ExperimentError& error) {
    throw std::runtime_error(path + ": the checkpoint's experiment is invalid: " + error.what());
  }
}

void TuningSession::Start() {
  if (log_ != nullptr) {
    log_->Assign({});
    log_->set_iteration(0);
  }
  runner_->Initialize();
  started_ = true;
  WriteCheckpoint();
}

void TuningSession::Resume() {
  const std::string path = checkpoint_path();
  const nlohmann::json json = ReadCheckpoint(path);
  // The same experiment, compared in its canonical form (every default written out).
  // The iteration count may differ: a session can be resumed with more (or fewer) iterations.
  Experiment saved;
  try {
    saved = ParseExperiment(json.at("experiment").dump());
  } catch (const ExperimentError& error) {
    throw std::runtime_error(path + ": the checkpoint's experiment is invalid: " + error.what());
  }
  saved.algorithm.set_iterations(model_.experiment().algorithm.iterations());
  if (ExperimentToJson(saved) != ExperimentToJson(model_.experiment())) {
    throw std::runtime_error(path + ": the checkpoint was made for another experiment (resume "
                                    "with the checkpoint's own experiment)");
  }
  try {
    runner_->RestoreCheckpoint(json.at("runner").dump());
    if (log_ != nullptr) log_->Assign(EpisodeLog::FromJson(json.at("episodes").dump()));
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error(path + ": " + error.what());
  }
  if (runner_->iterations_done() != json.at("iterations_done").get<int>()) {
    throw std::runtime_error(path + ": iterations_done disagrees with the chain it holds");
  }
  started_ = true;
}

const IterationRecord& TuningSession::Step() {
  if (!started_) throw std::logic_error("TuningSession::Step before Start or Resume");
  if (log_ != nullptr) log_->set_iteration(runner_->iterations_done() + 1);
  const IterationRecord& record = runner_->Step();
  WriteCheckpoint();
  return record;
}

bool TuningSession::done() const { return started_ && runner_->done(); }

void TuningSession::WriteCheckpoint() {
  nlohmann::json json = {
      {"format", kFormat},
      {"version", kVersion},
      {"experiment", nlohmann::json::parse(ExperimentToJson(model_.experiment()))},
      {"iterations_done", runner_->iterations_done()},
      {"runner", nlohmann::json::parse(runner_->SaveCheckpoint())},
      {"episodes", nlohmann::json::parse(log_ != nullptr ? log_->ToJson() : "[]")},
  };
  WriteFileAtomically(checkpoint_path(), json.dump() + "\n");
}

}  // namespace bps::link
