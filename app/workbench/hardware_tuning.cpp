#include "hardware_tuning.h"

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "link/host/device_episode_source.h"
#include "link/host/tuning_session.h"

namespace bps::workbench {
namespace {

// An ExperimentRunner that is a TuningSession: Initialize starts or resumes it, Step steps it
// (and so checkpoints), everything else is the session's runner.
class SessionRunner final : public bps::ExperimentRunner {
 public:
  SessionRunner(const bps::ExperimentModel& model, const std::string& directory,
                bps::link::EpisodeLog* log, bps::link::DeviceEpisodeSource* source, bool resume,
                std::shared_ptr<HardwareTuning::Status> status)
      : session_(model, directory, log), source_(source), resume_(resume),
        status_(std::move(status)) {
    if (resume_) session_.Resume();  // here, so that a bad checkpoint is refused at once
    parameter_names_ = session_.runner().parameter_names();
  }

  void Initialize() override {
    if (!resume_) session_.Start();
    Update();
  }
  const bps::IterationRecord& Step() override {
    if (Needed()) std::this_thread::sleep_for(std::chrono::milliseconds(250));
    const bps::IterationRecord& record = session_.Step();
    Update();
    return record;
  }
  bool done() const override { return session_.done(); }
  bool can_checkpoint() const override { return true; }
  std::string SaveCheckpoint() const override { return inner().SaveCheckpoint(); }
  void RestoreCheckpoint(const std::string&) override {
    throw std::logic_error("a tuning session resumes from its directory");
  }
  int iterations_done() const override { return inner().iterations_done(); }
  int iterations_total() const override { return inner().iterations_total(); }
  const std::vector<bps::IterationRecord>& records() const override { return inner().records(); }
  bps::RunObjective objective() const override { return inner().objective(); }
  double acceptance() const override { return inner().acceptance(); }
  Eigen::VectorXd PointEstimate() const override { return inner().PointEstimate(); }
  int rollouts_per_iteration() const override { return inner().rollouts_per_iteration(); }
  std::vector<std::string> theta_columns() const override { return inner().theta_columns(); }
  std::vector<std::string> value_columns() const override { return inner().value_columns(); }
  std::string SummaryFields(double seconds) const override {
    return inner().SummaryFields(seconds);
  }
  std::string Report(double seconds) const override { return inner().Report(seconds); }
  std::string ProgressDetail() const override { return inner().ProgressDetail(); }

 private:
  const bps::ExperimentRunner& inner() const { return session_.runner(); }
  bool Needed() const {
    std::lock_guard<std::mutex> lock(status_->mutex);
    return status_->operator_needed;
  }
  void Update() {
    std::lock_guard<std::mutex> lock(status_->mutex);
    status_->operator_needed = source_->operator_needed();
    status_->message = source_->operator_message();
  }

  bps::link::TuningSession session_;
  bps::link::DeviceEpisodeSource* source_;
  bool resume_;
  std::shared_ptr<HardwareTuning::Status> status_;
};

}  // namespace

HardwareTuning::HardwareTuning(bps::link::LinkClient& client)
    : device_(bps::link::WrapLinkClient(client)) {}
HardwareTuning::~HardwareTuning() = default;

HardwareTuning::Run HardwareTuning::Make(const bps::Experiment& experiment,
                                         const std::string& directory, bool resume) {
  Run run;
  if (resume) {
    run.experiment = bps::link::TuningSession::CheckpointExperiment(directory);  // throws
  } else {
    if (bps::link::TuningSession::HasCheckpoint(directory)) {
      throw std::runtime_error(directory + " already holds a tuning session: resume it, or "
                                           "choose an empty folder for a new one");
    }
    std::filesystem::create_directories(directory);
    run.experiment = experiment;
  }
  logs_.push_back(std::make_unique<bps::link::EpisodeLog>());
  bps::link::EpisodeLog* log = logs_.back().get();
  bps::link::DeviceEpisodeSource* source = nullptr;
  auto model = std::make_unique<const bps::ExperimentModel>(
      run.experiment, [&](const bps::ExperimentModel& m) {
        auto made = std::make_unique<bps::link::DeviceEpisodeSource>(m, *device_, log);
        source = made.get();
        return made;
      });
  {
    std::lock_guard<std::mutex> lock(status_->mutex);
    status_->operator_needed = false;
    status_->message.clear();
  }
  auto runner = std::make_unique<SessionRunner>(*model, directory, log, source, resume, status_);
  run.iterations_done = runner->iterations_done();
  run.model = std::move(model);
  run.runner = std::move(runner);
  return run;
}

bool HardwareTuning::operator_needed() const {
  std::lock_guard<std::mutex> lock(status_->mutex);
  return status_->operator_needed;
}

std::string HardwareTuning::operator_message() const {
  std::lock_guard<std::mutex> lock(status_->mutex);
  return status_->message;
}

}  // namespace bps::workbench
