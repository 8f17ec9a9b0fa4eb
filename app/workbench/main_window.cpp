#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QVBoxLayout>

#include "compare_window.h"
#include "duration_text.h"
#include "figure_window.h"
#include "figures/figure_catalog.h"
#include "experiment/presets/presets.h"
#include "experiment_file.h"
#include "forms/experiment_form.h"
#include "hardware_dock.h"
#include "hardware_tuning.h"
#include "link_client_hardware_link.h"
#include "language.h"
#include "recent_files.h"
#include "results_view.h"
#include "run_export.h"
#include "workbench_info.h"

namespace bps::workbench {
namespace {

// Demonstration speeds offered in the tool bar (iterations per second; 0 = full speed).
constexpr double kThrottles[] = {0.0, 1000.0, 100.0, 10.0, 2.0};

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Bayesian Policy Search Workbench"));
  results_ = new ResultsView(this);
  setCentralWidget(results_);
  CreateActions();
  CreateMenus();
  CreateDocks();

  state_label_ = new QLabel(this);
  progress_label_ = new QLabel(this);
  reason_label_ = new QLabel(this);
  reason_label_->setStyleSheet(QStringLiteral("color: #b00020;"));
  progress_bar_ = new QProgressBar(this);
  progress_bar_->setMaximumWidth(220);
  progress_bar_->setTextVisible(true);
  statusBar()->addWidget(state_label_);
  statusBar()->addWidget(reason_label_, 1);
  statusBar()->addPermanentWidget(progress_label_);
  statusBar()->addPermanentWidget(progress_bar_);

  connect(&controller_, &RunController::stateChanged, this, &MainWindow::OnStateChanged);
  connect(&controller_, &RunController::progress, this, &MainWindow::OnProgress);
  connect(&controller_, &RunController::testRunUpdated, this, &MainWindow::OnTestRun);
  connect(&controller_, &RunController::failed, this, [this](const QString& message) {
    reason_label_->setText(tr("Run failed: %1").arg(message));
  });
  refresh_pacing_.Start();

  resize(1400, 900);
  QSettings settings;
  restoreGeometry(settings.value(kGeometryKey).toByteArray());
  restoreState(settings.value(kWindowStateKey).toByteArray());
  LoadPreset(QString::fromStdString(bps::DefaultPresetName()));
  OnStateChanged(controller_.state());
}

// The dock's bridge removes its handlers from the link: the dock goes first.
MainWindow::~MainWindow() { delete hardware_frame_; }

void MainWindow::CreateActions() {
  auto make = [this](const QString& text, QStyle::StandardPixmap icon, const QKeySequence& keys) {
    auto* action = new QAction(style()->standardIcon(icon), text, this);
    action->setShortcut(keys);
    return action;
  };
  new_ = make(tr("&New"), QStyle::SP_FileIcon, QKeySequence::New);
  new_->setToolTip(tr("A new experiment from the default preset"));
  open_ = make(tr("&Open…"), QStyle::SP_DialogOpenButton, QKeySequence::Open);
  save_ = make(tr("&Save"), QStyle::SP_DialogSaveButton, QKeySequence::Save);
  save_as_ = make(tr("Save &As…"), QStyle::SP_DialogSaveButton, QKeySequence::SaveAs);
  export_ = make(tr("&Export Everything…"), QStyle::SP_DirIcon, QKeySequence(tr("Ctrl+E")));
  export_->setToolTip(tr("Write every plot (PNG, SVG, PDF) and the CSV files of the run into a folder"));
  quit_ = make(tr("&Quit"), QStyle::SP_DialogCloseButton, QKeySequence::Quit);
  start_ = make(tr("&Start"), QStyle::SP_MediaPlay, QKeySequence(tr("F5")));
  pause_ = make(tr("&Pause"), QStyle::SP_MediaPause, QKeySequence(tr("F6")));
  step_ = make(tr("S&tep"), QStyle::SP_MediaSkipForward, QKeySequence(tr("F10")));
  step_->setToolTip(tr("One iteration, then pause (for teaching)"));
  stop_ = make(tr("St&op"), QStyle::SP_MediaStop, QKeySequence(tr("Shift+F5")));
  compare_action_ = make(tr("&Compare Algorithms…"), QStyle::SP_FileDialogDetailedView,
                         QKeySequence(tr("Ctrl+K")));

  connect(new_, &QAction::triggered, this,
          [this] { LoadPreset(QString::fromStdString(bps::DefaultPresetName())); });
  connect(open_, &QAction::triggered, this, &MainWindow::OpenWithDialog);
  connect(save_, &QAction::triggered, this, [this] {
    if (current_file_.isEmpty()) {
      SaveWithDialog();
    } else {
      SaveExperimentFile(current_file_);
    }
  });
  connect(save_as_, &QAction::triggered, this, &MainWindow::SaveWithDialog);
  connect(export_, &QAction::triggered, this, &MainWindow::ExportWithDialog);
  connect(quit_, &QAction::triggered, this, &QWidget::close);
  connect(start_, &QAction::triggered, this, &MainWindow::StartRun);
  connect(pause_, &QAction::triggered, this, [this] {
    if (controller_.state() == RunController::State::kPaused) {
      controller_.Resume();
    } else {
      controller_.Pause();
    }
  });
  connect(step_, &QAction::triggered, this, [this] {
    const RunController::State state = controller_.state();
    if (state == RunController::State::kRunning) return;
    if (state != RunController::State::kPaused) {
      if (!experiment_valid_) return;
      rows_ = RunRows();
      cursor_ = RunCursor();
      if (!controller_.Start(experiment_, /*paused=*/true)) return;
      run_experiment_ = experiment_;
      results_->BeginRun(experiment_, controller_.buffer().info());
      rows_dirty_ = true;
    }
    controller_.StepOnce();
  });
  connect(stop_, &QAction::triggered, this, [this] { controller_.Stop(); });
  connect(compare_action_, &QAction::triggered, this, [this] {
    compare_window()->show();
    compare_window()->raise();
  });

  auto* toolbar = addToolBar(tr("Run"));
  toolbar->setObjectName(QStringLiteral("run_toolbar"));
  toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toolbar->addActions({start_, pause_, step_, stop_});
  toolbar->addSeparator();
  toolbar->addWidget(new QLabel(tr("Speed: "), this));
  throttle_box_ = new QComboBox(this);
  throttle_box_->addItem(tr("Full speed"));
  for (std::size_t i = 1; i < std::size(kThrottles); ++i) {
    throttle_box_->addItem(tr("%1 iterations/s").arg(kThrottles[i]));
  }
  throttle_box_->setToolTip(tr("Slow the run down for a demonstration"));
  connect(throttle_box_, &QComboBox::currentIndexChanged, this, &MainWindow::ChooseThrottle);
  toolbar->addWidget(throttle_box_);
  toolbar->addSeparator();
  toolbar->addAction(compare_action_);
  toolbar->addAction(export_);
}

void MainWindow::CreateMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addActions({new_, open_});
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  file->addActions({save_, save_as_});
  file->addSeparator();
  file->addAction(export_);
  file->addSeparator();
  file->addAction(quit_);
  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addActions({start_, pause_, step_, stop_});
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(compare_action_);
  CreateHardware(view);
  CreateFiguresMenu();
  QMenu* settings = menuBar()->addMenu(tr("&Settings"));
  QMenu* language = settings->addMenu(tr("&Language (applies on restart)"));
  const QString current = ResolveLanguage(QString());
  for (const QString& code : AvailableLanguages()) {
    QAction* action = language->addAction(LanguageDisplayName(code));
    action->setCheckable(true);
    action->setChecked(code == current);
    connect(action, &QAction::triggered, this, [this, code] { ChooseLanguage(code); });
  }
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About"), this, [this] {
    QMessageBox::about(
        this, tr("About the workbench"),
        tr("<b>Bayesian Policy Search Workbench</b> %1<p>Learns the gains of a controller by "
           "sampling them from a posterior with pseudo-marginal Metropolis–Hastings (a particle "
           "filter estimates J(θ) = E[exp(κR)]), beside REINFORCE, GPOMDP and eNAC.")
            .arg(QStringLiteral(BPS_VERSION)));
  });
  UpdateRecentMenu();
}

void MainWindow::CreateDocks() {
  auto* panel = new QWidget(this);
  auto* layout = new QVBoxLayout(panel);
  preset_box_ = new QComboBox(panel);
  for (const bps::PresetInfo& preset : bps::ListPresets()) {
    preset_box_->addItem(QString::fromStdString(preset.name));
    preset_box_->setItemData(preset_box_->count() - 1, QString::fromStdString(preset.description),
                             Qt::ToolTipRole);
  }
  preset_box_->setToolTip(tr("Load one of the thesis' experiments or the default"));
  connect(preset_box_, &QComboBox::activated, this,
          [this](int index) { LoadPreset(preset_box_->itemText(index)); });
  layout->addWidget(new QLabel(tr("Preset:"), panel));
  layout->addWidget(preset_box_);
  form_ = new bps::widgets::ExperimentForm(panel);  // scrolls itself
  layout->addWidget(form_, 1);
  connect(form_, &bps::widgets::ExperimentForm::experimentChanged, this,
          [this](const bps::Experiment& experiment) { experiment_ = experiment; });
  connect(form_, &bps::widgets::ExperimentForm::validityChanged, this, &MainWindow::OnValidity);

  auto* dock = new QDockWidget(tr("Experiment"), this);
  dock->setObjectName(QStringLiteral("experiment_dock"));
  dock->setWidget(panel);
  dock->setMinimumWidth(360);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
}

CompareWindow* MainWindow::compare_window() {
  if (compare_ == nullptr) {
    compare_ = new CompareWindow(this);
    compare_->setWindowFlag(Qt::Window);
    connect(compare_, &CompareWindow::figureRequested, this,
            [this](const QString& id, int runs, double fraction) {
              ShowFigure(id);
              figure_window()->SetRuns(runs);
              figure_window()->SetFraction(fraction);
            });
  }
  return compare_;
}

void MainWindow::CreateFiguresMenu() {
  figures_menu_ = menuBar()->addMenu(tr("F&igures"));
  figures_menu_->setToolTipsVisible(true);
  QAction* all = figures_menu_->addAction(tr("&Thesis figures…"));
  all->setToolTip(tr("Make any of the thesis' figures from its presets, and export it"));
  connect(all, &QAction::triggered, this, [this] {
    figure_window()->show();
    figure_window()->raise();
  });
  figures_menu_->addSeparator();
  for (const bps::FigureSpec& spec : bps::FigureCatalog()) {
    const QString id = QString::fromStdString(spec.id);
    QAction* action = figures_menu_->addAction(FigureWindow::EntryText(spec));
    action->setData(id);
    connect(action, &QAction::triggered, this, [this, id] { ShowFigure(id); });
  }
  figures_menu_->addSeparator();
  // Readable but not clickable: a disabled submenu would not even open.
  QMenu* unmade = figures_menu_->addMenu(tr("Not made (drawings and photographs)"));
  for (const QString& line : FigureWindow::UnmadeLines()) unmade->addAction(line)->setEnabled(false);
}

FigureWindow* MainWindow::figure_window() {
  if (figures_ == nullptr) {
    figures_ = new FigureWindow(this);
    figures_->setWindowFlag(Qt::Window);
  }
  return figures_;
}

void MainWindow::ShowFigure(const QString& id) {
  FigureWindow* window = figure_window();
  if (!window->running()) window->SelectFigure(id);
  window->show();
  window->raise();
}

bool MainWindow::LoadPreset(const QString& name) {
  const std::optional<std::string> json = bps::PresetJson(name.toStdString());
  if (!json) return false;
  SetExperiment(bps::ParseExperiment(*json), tr("preset %1").arg(name));
  current_file_.clear();
  preset_box_->setCurrentText(name);
  return true;
}

bool MainWindow::OpenExperimentFile(const QString& path, bool quiet) {
  const LoadedExperiment loaded = LoadExperiment(path);
  if (!loaded.experiment) {
    const QString message = tr("Could not open %1:\n%2").arg(path, loaded.error);
    last_open_error_ = message;
    reason_label_->setText(message);
    if (!quiet) QMessageBox::warning(this, tr("Open experiment"), message);
    return false;
  }
  SetExperiment(*loaded.experiment, path);
  current_file_ = path;
  AddRecentFile(path);
  UpdateRecentMenu();
  return true;
}

bool MainWindow::SaveExperimentFile(const QString& path) {
  QString error;
  if (!SaveExperiment(experiment_, path, &error)) {
    QMessageBox::warning(this, tr("Save experiment"), tr("Could not save %1:\n%2").arg(path, error));
    return false;
  }
  current_file_ = path;
  AddRecentFile(path);
  UpdateRecentMenu();
  statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
  return true;
}

void MainWindow::SetIterations(int iterations) {
  bps::Experiment experiment = experiment_;
  experiment.algorithm.set_iterations(iterations);
  form_->SetExperiment(experiment);
  experiment_ = experiment;
}

void MainWindow::SetExperiment(const bps::Experiment& experiment, const QString& source) {
  experiment_ = experiment;
  form_->SetExperiment(experiment);
  setWindowTitle(tr("%1 — Bayesian Policy Search Workbench").arg(source));
  OnValidity(true, QString());
}

void MainWindow::OnValidity(bool valid, const QString& message) {
  experiment_valid_ = valid;
  invalid_reason_ = valid ? QString() : message;
  reason_label_->setText(valid ? QString() : tr("Cannot start: %1").arg(message));
  UpdateActions();
}

bool MainWindow::StartRun() {
  if (!experiment_valid_) return false;
  const RunController::State state = controller_.state();
  if (state == RunController::State::kRunning || state == RunController::State::kPaused) {
    return false;
  }
  rows_ = RunRows();
  cursor_ = RunCursor();
  reason_label_->clear();
  if (!controller_.Start(experiment_)) return false;
  tuning_run_ = false;
  run_experiment_ = experiment_;
  results_->BeginRun(experiment_, controller_.buffer().info());
  rows_dirty_ = true;  // redraw from the rows read before BeginRun
  UpdateActions();
  return true;
}

void MainWindow::OnStateChanged(RunController::State state) {
  static const char* const kNames[] = {
      QT_TR_NOOP("Ready"),   QT_TR_NOOP("Running"), QT_TR_NOOP("Paused"),
      QT_TR_NOOP("Finished"), QT_TR_NOOP("Stopped"), QT_TR_NOOP("Failed")};
  state_label_->setText(tr(kNames[static_cast<int>(state)]));
  pause_->setText(state == RunController::State::kPaused ? tr("&Resume") : tr("&Pause"));
  pause_->setIcon(style()->standardIcon(state == RunController::State::kPaused
                                            ? QStyle::SP_MediaPlay
                                            : QStyle::SP_MediaPause));
  results_->SetLive(state == RunController::State::kRunning);
  if (state != RunController::State::kRunning) RefreshPlots();  // show the last rows at once
  UpdateActions();
}

void MainWindow::OnProgress(int done, int total, double rate, double seconds_left) {
  progress_bar_->setRange(0, total);
  progress_bar_->setValue(done);
  progress_label_->setText(tr("%1 / %2 iterations · %3 it/s · %4 left")
                               .arg(done)
                               .arg(total)
                               .arg(rate, 0, 'f', rate < 10 ? 1 : 0)
                               .arg(FormatDuration(seconds_left)));
}

void MainWindow::RefreshPlots() {
  const RunRows fresh = controller_.buffer().ReadNew(&cursor_);
  if (fresh.restarted) rows_ = RunRows();
  if (fresh.size() > 0) {
    rows_.Append(fresh);
    rows_dirty_ = true;
  }
  if (!rows_dirty_) {
    if (results_->RefreshPending()) ++refresh_count_;  // a trace plot catching up
    return;
  }
  rows_dirty_ = false;
  results_->RefreshRows(rows_);
  ++refresh_count_;
}

void MainWindow::OnTestRun() {
  if (std::optional<TestRun> test_run = controller_.buffer().NewTestRun(&test_run_serial_)) {
    results_->ShowTestRun(*test_run);
  }
}

void MainWindow::UpdateActions() {
  const RunController::State state = controller_.state();
  const bool active =
      state == RunController::State::kRunning || state == RunController::State::kPaused;
  start_->setEnabled(!active && experiment_valid_);
  start_->setToolTip(experiment_valid_ ? tr("Start learning")
                                       : tr("Cannot start: %1").arg(invalid_reason_));
  pause_->setEnabled(active);
  step_->setEnabled(state != RunController::State::kRunning && (active || experiment_valid_));
  stop_->setEnabled(active);
  // A running run's rows keep growing: export when it has ended or is paused.
  export_->setEnabled(state != RunController::State::kRunning &&
                      controller_.buffer().info().run > 0);
  form_->setEnabled(!active);
  preset_box_->setEnabled(!active);
  for (QAction* action : {new_, open_}) action->setEnabled(!active);
  recent_menu_->setEnabled(!active);
  if (hardware_ != nullptr) hardware_->SetTuningAllowed(!active);
}

void MainWindow::UpdateRecentMenu() {
  recent_menu_->clear();
  const QStringList files = RecentFiles();
  for (const QString& path : files) {
    recent_menu_->addAction(path, this, [this, path] { OpenExperimentFile(path); });
  }
  if (files.isEmpty()) recent_menu_->addAction(tr("(none)"))->setEnabled(false);
}

void MainWindow::ChooseThrottle(int index) {
  controller_.SetThrottle(kThrottles[std::clamp(index, 0, static_cast<int>(std::size(kThrottles)) - 1)]);
}

void MainWindow::OpenWithDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open experiment"), QString(),
                                                    tr("Experiment files (*.json);;All files (*)"));
  if (!path.isEmpty()) OpenExperimentFile(path);
}

void MainWindow::SaveWithDialog() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save experiment"), current_file_,
                                              tr("Experiment files (*.json)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QLatin1String(".json"))) path += QLatin1String(".json");
  SaveExperimentFile(path);
}

bool MainWindow::ExportAll(const QString& directory, QString* error) {
  if (controller_.buffer().info().run == 0) {
    *error = tr("there is no run to export yet: start one first");
    return false;
  }
  RefreshPlots();
  results_->RefreshAllPages();
  OnTestRun();
  results_->RefreshBandNow();  // the band of the rows and test run just shown
  return ExportRun(*results_, run_experiment_, controller_.buffer(), directory, error);
}

void MainWindow::ExportWithDialog() {
  const QString directory = QFileDialog::getExistingDirectory(this, tr("Export everything to a folder"));
  if (directory.isEmpty()) return;
  QString error;
  if (!ExportAll(directory, &error)) {
    QMessageBox::warning(this, tr("Export"), tr("Export failed: %1").arg(error));
  } else {
    statusBar()->showMessage(tr("Exported to %1").arg(directory), 6000);
  }
}

void MainWindow::ChooseLanguage(const QString& code) {
  StoreLanguage(code);
  QMessageBox::information(this, tr("Language"),
                           tr("The language will change when the workbench is restarted."));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings;
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kWindowStateKey, saveState());
  if (compare_ != nullptr) compare_->StopComparison();
  controller_.Stop();  // the controller's destructor joins the worker
  event->accept();
}

}  // namespace bps::workbench
