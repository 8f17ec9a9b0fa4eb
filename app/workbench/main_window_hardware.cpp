// MainWindow's hardware side: the Hardware dock, the tuning session over the link, and the
// pause when the device needs the operator (kept out of main_window.cpp, which stays the
// simulated workbench).
#include <QFileDialog>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>

#include "forms/experiment_form.h"
#include "hardware_dock.h"
#include "hardware_tuning.h"
#include "link_client_hardware_link.h"
#include "main_window.h"
#include "results_view.h"

namespace bps::workbench {

void MainWindow::CreateHardware(QMenu* view_menu) {
  hardware_link_ = std::make_unique<LinkClientHardwareLink>();
  tuning_ = std::make_unique<HardwareTuning>(hardware_link_->client());
  hardware_ = new HardwareDock(*hardware_link_, this);
  hardware_frame_ = AddHardwareDock(*this, hardware_, view_menu);
  connect(hardware_, &HardwareDock::tuningRequested, this, &MainWindow::ChooseHardwareSession);
  operator_poll_.setInterval(100);
  connect(&operator_poll_, &QTimer::timeout, this, &MainWindow::CheckOperatorNeeded);
  operator_poll_.start();
}

void MainWindow::ChooseHardwareSession(bool resume) {
  const QString directory = QFileDialog::getExistingDirectory(
      this, resume ? tr("Resume the tuning session in a folder")
                   : tr("A folder for the tuning session's checkpoint"));
  if (directory.isEmpty()) return;
  QString error;
  if (!StartHardwareSession(directory, resume, &error)) {
    QMessageBox::warning(this, tr("Tuning session"), error);
  }
}

bool MainWindow::StartHardwareSession(const QString& directory, bool resume, QString* error) {
  QString message;
  const RunController::State state = controller_.state();
  if (state == RunController::State::kRunning || state == RunController::State::kPaused) {
    message = tr("a run is in progress: stop it first");
  } else if (!resume && !experiment_valid_) {
    message = tr("the experiment is not valid: %1").arg(invalid_reason_);
  } else if (!hardware_->connected()) {
    message = tr("no device connected: connect in the Hardware dock first");
  }
  HardwareTuning::Run run;
  if (message.isEmpty()) {
    try {
      run = tuning_->Make(experiment_, directory.toStdString(), resume);
    } catch (const std::exception& e) {
      message = QString::fromStdString(e.what());
    }
  }
  if (message.isEmpty()) {
    const bps::Experiment experiment = run.experiment;
    rows_ = RunRows();
    cursor_ = RunCursor();
    reason_label_->clear();
    if (!controller_.StartRunner(std::move(run.model), std::move(run.runner))) {
      message = tr("the session did not start");
    } else {
      run_experiment_ = experiment;
      if (resume) form_->SetExperiment(experiment);
      results_->BeginRun(experiment, controller_.buffer().info());
      rows_dirty_ = true;
      tuning_run_ = true;
      hardware_->SetSessionStatus(
          resume ? tr("Resumed from %1 after iteration %2.").arg(directory).arg(run.iterations_done)
                 : tr("Tuning on the device; checkpoint in %1.").arg(directory),
          false);
      UpdateActions();
      return true;
    }
  }
  const QString text = tr("Cannot start the tuning session: %1").arg(message);
  reason_label_->setText(text);
  if (error != nullptr) *error = text;
  return false;
}

void MainWindow::CheckOperatorNeeded() {
  if (!tuning_run_) return;
  if (controller_.state() != RunController::State::kRunning) return;
  if (!tuning_->operator_needed()) return;
  controller_.Pause();
  hardware_->SetSessionStatus(
      tr("Paused for the operator: %1\n(Resume in the tool bar continues the session.)")
          .arg(QString::fromStdString(tuning_->operator_message())),
      true);
}

}  // namespace bps::workbench
