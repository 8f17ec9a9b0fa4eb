#include "figure_worker.h"

#include <chrono>
#include <exception>
#include <utility>

namespace bps::workbench {
namespace {

// Progress at most this often: a figure's steps range from microseconds (a gradient
// iteration on the cart-pole) to tenths of a second (PMMH with 100 particles), so a count of
// steps would either flood the GUI thread's queue or leave the bar still.
constexpr auto kProgressInterval = std::chrono::milliseconds(50);

}  // namespace

FigureWorker::FigureWorker(QObject* parent) : QObject(parent) {
  qRegisterMetaType<bps::FigureData>();
}

FigureWorker::~FigureWorker() {
  Stop();
  if (thread_.joinable()) thread_.join();
}

bool FigureWorker::Start(const bps::FigureSpec& spec, const bps::FigureOptions& options) {
  if (running_.load()) {
    emit failed(tr("A figure is already being made."));
    return false;
  }
  std::unique_ptr<bps::FigureRun> run;
  try {
    run = std::make_unique<bps::FigureRun>(spec, options);
  } catch (const std::exception& error) {  // std::invalid_argument, ExperimentError
    emit failed(tr("%1: %2").arg(QString::fromStdString(spec.id),
                                 QString::fromStdString(error.what())));
    return false;
  }
  rollouts_planned_ = run->plan().rollouts_planned();
  if (thread_.joinable()) thread_.join();
  stop_ = false;
  running_ = true;
  thread_ = std::thread(&FigureWorker::Work, this, std::move(run));
  return true;
}

void FigureWorker::Stop() { stop_ = true; }

void FigureWorker::Work(std::unique_ptr<bps::FigureRun> run) {
  // Signals cross to the GUI thread queued (this object lives there). The figure is built
  // here too: a histogram over 50,000 samples is not the GUI thread's work.
  const long long planned = rollouts_planned_;
  auto report = [&] {
    const double fraction = run->progress();
    emit progress(fraction, static_cast<long long>(fraction * static_cast<double>(planned) + 0.5),
                  planned);
  };
  enum class End { kFinished, kStopped, kFailed } end = End::kFinished;
  bps::FigureData figure;
  QString message;
  try {
    auto last = std::chrono::steady_clock::now();
    while (!run->done() && !stop_) {
      run->Step();
      const auto now = std::chrono::steady_clock::now();
      if (now - last >= kProgressInterval) {
        last = now;
        report();
      }
    }
    report();
    if (stop_) {
      end = End::kStopped;
    } else {
      figure = run->Build();
    }
  } catch (const std::exception& error) {
    end = End::kFailed;
    message = QString::fromStdString(error.what());
  }
  // running_ is cleared before the signal so that a slot may start the next figure.
  running_ = false;
  switch (end) {
    case End::kFinished:
      emit finished(figure);
      break;
    case End::kStopped:
      emit stopped();
      break;
    case End::kFailed:
      emit failed(message);
      break;
  }
}

}  // namespace bps::workbench
