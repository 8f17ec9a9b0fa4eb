#pragma once
/// Computes the posterior band (posterior_band.h) off the GUI thread: Request hands the
/// experiment and the thetas (a few dozen vectors, cheap to copy) to a thread of its own; one
/// at a time, a request that arrives meanwhile waits as the one pending (a newer replaces it).
/// Ready is emitted on the GUI thread; a failure (an experiment that no longer builds) is
/// emitted as Failed with its message.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <QObject>
#include <QString>

#include "experiment/experiment.h"
#include "posterior_band.h"

class QThread;

namespace bps::workbench {

class PosteriorBandRefresh : public QObject {
  Q_OBJECT

 public:
  explicit PosteriorBandRefresh(QObject* parent = nullptr);
  ~PosteriorBandRefresh() override;  ///< waits for a running computation

  void Request(const bps::Experiment& experiment, std::vector<Eigen::VectorXd> thetas);
  /// Drops the pending request and the result of a running one.
  void Cancel();
  bool busy() const { return thread_ != nullptr || pending_.has_value(); }
  /// Blocks until nothing runs or is pending, emitting Ready (or Failed) for each (export).
  void WaitForIdle();

 signals:
  void Ready(const bps::workbench::TrajectoryBand& band);
  void Failed(const QString& message);

 private:
  struct Job {
    bps::Experiment experiment;
    std::vector<Eigen::VectorXd> thetas;
  };
  struct Result {
    TrajectoryBand band;
    std::string error;
  };
  void StartPending();
  void Finished();

  std::optional<Job> pending_;
  QThread* thread_ = nullptr;
  std::shared_ptr<Result> result_;
  std::uint64_t generation_ = 0;
  std::uint64_t running_generation_ = 0;
  std::uint64_t thread_serial_ = 0;
};

}  // namespace bps::workbench
