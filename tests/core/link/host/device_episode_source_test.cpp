// DeviceEpisodeSource against a scripted device (fake_device_link.h): the return is the one the
// host computes from exactly the telemetry the device sent; lost frames are asked for again and
// change nothing; what cannot be recovered, an e-stop, a device fault or a lost link make the
// episode aborted, logged with its cause, and never a return; a watchdog fault is cleared and
// the device re-enabled and homed on its own, an e-stop never.

#include <QTest>

#include <memory>

#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "link/host/device_episode_source.h"
#include "link/host/episode_log.h"
#include "core/link/host/fake_device_link.h"
#include "link/host/telemetry_return.h"
#include "plants/pantograph/pantograph.h"

namespace bps {
namespace {

using link::DeviceEpisodeSource;
using link::DeviceState;
using link::EpisodeLog;
using testing::FakeDeviceLink;

constexpr double kGood[4] = {300.0, 300.0, 3.0, 3.0};
constexpr double kBad[4] = {-400.0, -400.0, 0.0, 0.0};  // pushes off the circle: fails

struct Rig {
  explicit Rig(int horizon = 500, bool clear_device_faults = true) {
    Experiment experiment = ParseExperiment(*PresetJson("pantograph-ch6-pmmh"));
    experiment.horizon = horizon;
    model = std::make_unique<ExperimentModel>(experiment, [&](const ExperimentModel& m) {
      device = std::make_unique<FakeDeviceLink>(m.episode());
      DeviceEpisodeSource::Options options;
      options.connect_timeout_ms = 50;  // a lost link in these tests never comes back
      options.resend_timeout_ms = 20;
      options.end_margin_ms = 200;
      options.clear_device_faults = clear_device_faults;
      options.settle_timeout_ms = 0;  // the fake sends no telemetry between episodes
      auto made = std::make_unique<DeviceEpisodeSource>(m, *device, &log, options);
      source = made.get();
      return made;
    });
  }
  // The return the host must compute: from the device's float32 samples, its own function.
  link::TelemetryReturn Expected() const {
    std::vector<link::EpisodeTick> ticks;
    for (const auto& sample : device->last_samples) ticks.push_back(link::ToTick(sample));
    return link::ReturnFromTelemetry(dynamic_cast<const PantographPlant&>(model->plant()),
                                     model->reward(), model->experiment().gamma,
                                     model->experiment().horizon, ticks);
  }
  EpisodeLog log;
  std::unique_ptr<FakeDeviceLink> device;
  DeviceEpisodeSource* source = nullptr;
  std::unique_ptr<ExperimentModel> model;
};

class DeviceEpisodeSourceTest : public QObject {
  Q_OBJECT

 private slots:
  void CompletedEpisodeFromIdle() {
    Rig rig;
    Rng rng(1);
    const EpisodeOutcome outcome = rig.model->episode_source().Run(kGood, rng);
    QCOMPARE(outcome.status, EpisodeStatus::kCompleted);
    QCOMPARE(rig.device->enables, 1);
    QCOMPARE(rig.device->homes, 1);
    // The host adds nothing of its own: exactly its function of the telemetry.
    QCOMPARE(outcome.discounted_return, rig.Expected().episode.discounted_return);
    // The seed is one draw of the chain's generator.
    Rng replay(1);
    QCOMPARE(rig.device->last_seed, replay());
    const link::EpisodeLogEntry entry = rig.log.entries().at(0);
    QCOMPARE(entry.samples, 500);
    QCOMPARE(entry.resent_samples, 0);
    QCOMPARE(entry.episode_id, 1u);
    QCOMPARE(entry.cause, std::string("none"));
  }

  void LostFramesAreResentAndChangeNothing() {
    Rig clean, lossy;
    lossy.device->dropped_frames = {0, 7, 8, 49};
    Rng a(2), b(2);
    const EpisodeOutcome x = clean.model->episode_source().Run(kGood, a);
    const EpisodeOutcome y = lossy.model->episode_source().Run(kGood, b);
    QCOMPARE(y.status, EpisodeStatus::kCompleted);
    QCOMPARE(y.discounted_return, x.discounted_return);
    QCOMPARE(lossy.log.entries().at(0).resent_samples, 40);
    QCOMPARE(lossy.log.entries().at(0).samples, 500);
  }

  void UnrecoverableLossIsAborted() {
    Rig rig;
    rig.device->dropped_frames = {20};
    rig.device->resends_work = false;
    Rng rng(3);
    const EpisodeOutcome outcome = rig.model->episode_source().Run(kGood, rng);
    QVERIFY(outcome.aborted());
    QCOMPARE(outcome.abort_reason, AbortReason::kDeviceError);
    QCOMPARE(rig.log.entries().at(0).cause, std::string("missing_telemetry"));
    QCOMPARE(rig.log.entries().at(0).samples, 490);
    QVERIFY(rig.device->resend_requests > 0);
  }

  void HostFailureIsAValidFailedReturn() {
    Rig rig(3000);
    Rng rng(4);
    const EpisodeOutcome outcome = rig.model->episode_source().Run(kBad, rng);
    QCOMPARE(outcome.status, EpisodeStatus::kFailed);
    const link::TelemetryReturn expected = rig.Expected();
    QVERIFY(expected.episode.failed_at > 1);
    QCOMPARE(outcome.failed_at, expected.episode.failed_at);
    QCOMPARE(outcome.discounted_return, expected.episode.discounted_return);
    QCOMPARE(rig.log.entries().at(0).failed_step, expected.episode.failed_at);
  }

  void EmergencyStopAbortsAndIsNeverCleared() {
    Rig rig;
    rig.device->estop_at_tick = 250;
    Rng rng(5);
    const EpisodeOutcome outcome = rig.model->episode_source().Run(kGood, rng);
    QVERIFY(outcome.aborted());
    QCOMPARE(outcome.abort_reason, AbortReason::kEmergencyStop);
    QVERIFY(rig.source->operator_needed());
    // The next episode finds the latch and does not touch it: no clear, no start, no draw.
    const Rng before = rng;
    const EpisodeOutcome again = rig.model->episode_source().Run(kGood, rng);
    QVERIFY(again.aborted());
    QCOMPARE(again.abort_reason, AbortReason::kEmergencyStop);
    QCOMPARE(rig.device->clears, 0);
    QCOMPARE(rig.device->starts, 1);
    QVERIFY(rng == before);
    QCOMPARE(rig.log.entries().at(1).cause, std::string("emergency_stop"));
    QCOMPARE(rig.log.entries().at(1).episode_id, 0u);  // never started
    // The operator clears and enables: the session goes on.
    rig.device->SetState(DeviceState::kIdle);
    QCOMPARE(rig.model->episode_source().Run(kGood, rng).status, EpisodeStatus::kCompleted);
    QVERIFY(!rig.source->operator_needed());
  }

  void WatchdogFaultIsClearedAndReEnabled() {
    Rig rig;
    rig.device->SetState(DeviceState::kFaulted, link::FaultCause::kWatchdog);
    Rng rng(6);
    QCOMPARE(rig.model->episode_source().Run(kGood, rng).status, EpisodeStatus::kCompleted);
    QCOMPARE(rig.device->clears, 1);
    QCOMPARE(rig.device->enables, 1);
  }

  void LimitFaultsAreClearedWithinALimit() {
    Rig rig;
    rig.device->SetState(DeviceState::kFaulted, link::FaultCause::kWorkspace);
    rig.device->fault_on_home = 2;  // homing from where it stopped trips the box twice more
    Rng rng(9);
    QCOMPARE(rig.model->episode_source().Run(kGood, rng).status, EpisodeStatus::kCompleted);
    QCOMPARE(rig.device->clears, 3);
    // A device that keeps faulting is left to the operator after max_fault_clears in a row.
    rig.device->SetState(DeviceState::kFaulted, link::FaultCause::kWorkspace);
    rig.device->fault_on_home = 100;
    const EpisodeOutcome outcome = rig.model->episode_source().Run(kGood, rng);
    QVERIFY(outcome.aborted());
    QCOMPARE(rig.device->clears, 3 + 3);
    QVERIFY(rig.source->operator_needed());
  }

  void OtherFaultsWaitForTheOperatorWhenAsked() {
    Rig rig(500, false);
    rig.device->SetState(DeviceState::kFaulted, link::FaultCause::kWorkspace);
    Rng rng(7);
    const EpisodeOutcome outcome = rig.model->episode_source().Run(kGood, rng);
    QVERIFY(outcome.aborted());
    QCOMPARE(rig.device->clears, 0);
    QVERIFY(rig.source->operator_needed());
    QCOMPARE(rig.log.entries().at(0).cause, std::string("workspace"));
  }

  void LinkLossMidEpisodeIsAborted() {
    Rig rig;
    rig.device->link_lost_at_tick = 120;
    Rng rng(8);
    const EpisodeOutcome outcome = rig.model->episode_source().Run(kGood, rng);
    QVERIFY(outcome.aborted());
    QCOMPARE(outcome.abort_reason, AbortReason::kLinkLost);
    QCOMPARE(rig.log.entries().at(0).cause, std::string("link_lost"));
    // Back: the device's watchdog fault is ours to clear.
    rig.device->SetConnected(true);
    QCOMPARE(rig.model->episode_source().Run(kGood, rng).status, EpisodeStatus::kCompleted);
    QCOMPARE(rig.device->clears, 1);
    // Episode ids never repeat.
    QCOMPARE(rig.log.entries().at(1).episode_id, 2u);
  }

  void RefusesAnotherPlant() {
    const ExperimentModel model(DefaultExperiment());  // the cart-pole
    FakeDeviceLink device(model.episode());
    QVERIFY_THROWS_EXCEPTION(ExperimentError, DeviceEpisodeSource(model, device, nullptr));
  }
};

}  // namespace
}  // namespace bps

QTEST_APPLESS_MAIN(bps::DeviceEpisodeSourceTest)
#include "device_episode_source_test.moc"
