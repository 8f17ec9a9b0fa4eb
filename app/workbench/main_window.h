#pragma once
/// The workbench's main window: the experiment form on the left (preset picker and the options
/// of plant, policy, reward and algorithm), the live results in the middle (results_view.h), the
/// run controls in the tool bar and the progress in the status bar. One RunController owns the
/// run; the window only shows it. Layout, recent files and language persist in QSettings.

#include <memory>

#include <QMainWindow>
#include <QTimer>

#include "adaptive_refresh.h"
#include "experiment/experiment.h"
#include "run_buffer.h"
#include "run_controller.h"

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;

namespace bps::widgets {
class ExperimentForm;
}

namespace bps::workbench {

class CompareWindow;
class FigureWindow;
class HardwareDock;
class HardwareTuning;
class LinkClientHardwareLink;
class ResultsView;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Loads a preset into the form (the current experiment is kept if the name is unknown).
  bool LoadPreset(const QString& name);
  /// Opens an experiment file; on a malformed file shows the error (a dialog unless
  /// `quiet`), keeps the current experiment and returns false.
  bool OpenExperimentFile(const QString& path, bool quiet = false);
  bool SaveExperimentFile(const QString& path);
  /// Overrides the iteration count of the experiment in the form.
  void SetIterations(int iterations);

  const bps::Experiment& experiment() const { return experiment_; }
  /// The message of the last failed OpenExperimentFile ("" if none).
  const QString& last_open_error() const { return last_open_error_; }
  bool experiment_valid() const { return experiment_valid_; }
  /// Why Start is disabled ("" when it is enabled).
  const QString& invalid_reason() const { return invalid_reason_; }

  RunController& controller() { return controller_; }
  ResultsView* results() const { return results_; }
  bps::widgets::ExperimentForm* form() const { return form_; }
  CompareWindow* compare_window();
  /// The Figures window (made on first use); the Figures menu and the Compare window's
  /// Figures button open it on a figure.
  FigureWindow* figure_window();
  /// Opens the Figures window on the catalogue entry `id` (FindFigure's names).
  void ShowFigure(const QString& id);
  /// The Figures menu: one action per catalogue entry, "Thesis figures…", and a submenu of
  /// the figures that are not made (disabled entries saying why).
  QMenu* figures_menu() const { return figures_menu_; }
  /// The Hardware dock (hardware_dock.h) and its link to the device.
  HardwareDock* hardware() const { return hardware_; }
  QAction* start_action() const { return start_; }
  QAction* pause_action() const { return pause_; }
  QAction* step_action() const { return step_; }
  QAction* stop_action() const { return stop_; }

  /// Starts the experiment in the form (Start's action); false if it could not start (invalid,
  /// already running, or refused by the core: the status bar says why).
  bool StartRun();
  /// Writes every plot (PNG, SVG, PDF), the samples, curves, time response and the experiment
  /// of the current run into `directory` (created if needed).
  bool ExportAll(const QString& directory, QString* error);

  /// Starts the chapter 6 tuning session of the form's experiment on the connected device,
  /// checkpointed into `directory`, or (`resume`) continues the session whose checkpoint is
  /// there (main_window_hardware.cpp). False with the reason in the status bar and *error.
  bool StartHardwareSession(const QString& directory, bool resume, QString* error = nullptr);

  /// Plot refreshes done so far (the benchmark's refresh rate).
  long long refresh_count() const { return refresh_count_; }
  /// The plots' refresh, paced by the redraw's cost (adaptive_refresh.h); the benchmark reads it.
  const AdaptiveRefresh& refresh_pacing() const { return refresh_pacing_; }

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void CreateActions();
  void CreateMenus();
  void CreateDocks();
  void CreateFiguresMenu();
  void SetExperiment(const bps::Experiment& experiment, const QString& source);
  void OnValidity(bool valid, const QString& message);
  void OnStateChanged(RunController::State state);
  void OnProgress(int done, int total, double rate, double seconds_left);
  void RefreshPlots();
  void OnTestRun();
  void UpdateActions();
  void UpdateRecentMenu();
  void ChooseThrottle(int index);
  void OpenWithDialog();
  void SaveWithDialog();
  void ExportWithDialog();
  void ChooseLanguage(const QString& code);
  void CreateHardware(QMenu* view_menu);
  void ChooseHardwareSession(bool resume);
  void CheckOperatorNeeded();

  // The link and the tuning session's device objects outlive the run controller (declared
  // before it): the run's model refers to them until the controller's worker is joined.
  std::unique_ptr<LinkClientHardwareLink> hardware_link_;
  std::unique_ptr<HardwareTuning> tuning_;
  bool tuning_run_ = false;  // the run shown is a hardware session
  QTimer operator_poll_;
  RunController controller_;
  bps::Experiment experiment_;
  bool experiment_valid_ = true;
  QString invalid_reason_;
  QString current_file_;
  QString last_open_error_;
  bps::Experiment run_experiment_;  // the experiment of the run shown (the form may change)
  // The GUI's copy of the run's rows, grown from the buffer on the refresh timer.
  RunRows rows_;
  RunCursor cursor_;
  std::uint64_t test_run_serial_ = 0;
  bool rows_dirty_ = false;
  long long refresh_count_ = 0;
  AdaptiveRefresh refresh_pacing_{[this] { RefreshPlots(); }};

  bps::widgets::ExperimentForm* form_ = nullptr;
  QComboBox* preset_box_ = nullptr;
  ResultsView* results_ = nullptr;
  CompareWindow* compare_ = nullptr;
  FigureWindow* figures_ = nullptr;
  QMenu* figures_menu_ = nullptr;
  HardwareDock* hardware_ = nullptr;
  QDockWidget* hardware_frame_ = nullptr;
  QAction* new_ = nullptr;
  QAction* open_ = nullptr;
  QAction* save_ = nullptr;
  QAction* save_as_ = nullptr;
  QAction* export_ = nullptr;
  QAction* quit_ = nullptr;
  QAction* start_ = nullptr;
  QAction* pause_ = nullptr;
  QAction* step_ = nullptr;
  QAction* stop_ = nullptr;
  QAction* compare_action_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QComboBox* throttle_box_ = nullptr;
  QLabel* state_label_ = nullptr;
  QLabel* progress_label_ = nullptr;
  QLabel* reason_label_ = nullptr;
  QProgressBar* progress_bar_ = nullptr;
};

}  // namespace bps::workbench
