// bps hw tune: the chapter 6 tuning session on the device (link/host/tuning_session.h over
// link/host/device_episode_source.h). Outputs as `bps run` (samples.csv, summary.json,
// experiment.json, written when the session completes) plus episodes.csv (every episode and its
// outcome) and checkpoint.json, both rewritten atomically after every iteration: a crash or
// kill -9 loses at most the running episode, and --resume DIR continues exactly there.
//
// Ctrl-C and an e-stop stop the session between iterations with the checkpoint kept; the
// message says how to resume. A lost link is waited for (the client reconnects on its own); the
// episode it cut short is an aborted iteration, never a sample.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "experiment/experiment.h"
#include "experiment_run.h"
#include "experiment_source.h"
#include "hw_link.h"
#include "interrupt.h"
#include "link/host/atomic_file.h"
#include "link/host/device_episode_source.h"
#include "link/host/device_link.h"
#include "link/host/episode_log.h"
#include "link/host/tuning_session.h"
#include "output_directory.h"
#include "progress_reporter.h"
#include "run_outputs.h"

namespace bps::cli {

const char kHwTuneUsage[] =
    "Usage: bps hw tune EXPERIMENT.json|--preset NAME --link LINK --out DIR [--iterations N]\n"
    "                   [--quiet]\n"
    "       bps hw tune --resume DIR --link LINK [--iterations N] [--quiet]\n"
    "\n"
    "Runs the experiment's PMMH tuning session (thesis chapter 6, Alg. 10/11: one episode per\n"
    "iteration) on the device at LINK (udp://HOST:PORT or serial:PATH?baud=B): before each\n"
    "episode the device is enabled and homed to cw, the gains are sent, the episode runs on\n"
    "the device at 1 kHz, and the return is computed here from its telemetry with the\n"
    "experiment's reward. Writes into DIR (created if missing):\n"
    "  checkpoint.json  after every iteration: the chain, its generator, every record and the\n"
    "                   episode log (--resume reads it)\n"
    "  episodes.csv     after every iteration: iteration,episode_id,theta_1..theta_d,outcome\n"
    "                   (completed|failed|aborted),cause,return,failed_step,samples,\n"
    "                   resent_samples,start_time,duration\n"
    "and, when the session completes, as 'bps run': samples.csv, summary.json,\n"
    "experiment.json. An aborted episode (link lost, e-stop, device fault, telemetry missing\n"
    "after resends) is an iteration marked aborted whose state is the previous one.\n"
    "\n"
    "Options:\n"
    "  --link LINK       the device (required)\n"
    "  --out DIR         output and checkpoint directory (required unless --resume)\n"
    "  --resume DIR      continue the session checkpointed in DIR (its own experiment)\n"
    "  --preset NAME     a preset instead of a file (e.g. pantograph-ch6-pmmh)\n"
    "  --iterations N    override algorithm.iterations (also when resuming: N >= done)\n"
    "  --quiet           no progress on stderr\n"
    "  -h, --help        this text\n"
    "\n"
    "Ctrl-C or an e-stop stops between iterations, keeping the checkpoint (exit status 130 or\n"
    "1); resume with 'bps hw tune --resume DIR --link LINK' once the device is cleared.\n";

namespace {

void WriteEpisodes(const std::string& directory, const link::EpisodeLog& log, int dimension) {
  link::WriteFileAtomically((std::filesystem::path(directory) / "episodes.csv").string(),
                            log.ToCsv(dimension));
}

}  // namespace

int HwTuneCommand(const Arguments& arguments) {
  const CommandLineArgs args(arguments,
                             {{"--link", true},
                              {"--out", true},
                              {"--resume", true},
                              {"--preset", true},
                              {"--iterations", true},
                              {"--quiet", false}},
                             1);
  if (args.help()) {
    std::fputs(kHwTuneUsage, stdout);
    return kExitSuccess;
  }
  const link::LinkAddress address = LinkOption(args);
  const bool resume = args.Has("--resume");
  Experiment experiment;
  std::string out;
  std::string source;
  if (resume) {
    out = *args.Value("--resume");
    if (args.Has("--out") && *args.Value("--out") != out) {
      throw UsageError("--out", "a resumed session writes into its own directory (--resume " +
                                    out + "); leave --out out");
    }
    if (!args.positional().empty() || args.Has("--preset")) {
      throw UsageError("--resume", "takes the experiment from the checkpoint; give no "
                                   "EXPERIMENT.json or --preset");
    }
    if (!link::TuningSession::HasCheckpoint(out)) {
      throw UsageError("--resume", "'" + out + "' holds no " + link::kCheckpointFile);
    }
    experiment = link::TuningSession::CheckpointExperiment(out);
    source = "checkpoint " + out;
  } else {
    out = args.RequiredValue("--out");
    experiment = LoadExperimentSource(args);
    source = args.Has("--preset") ? "preset " + *args.Value("--preset") : args.positional().front();
    if (link::TuningSession::HasCheckpoint(out)) {
      throw UsageError("--out", "'" + out + "' holds a session's checkpoint: continue it with "
                                "--resume " + out + ", or choose another directory");
    }
  }
  if (const auto iterations = args.PositiveInt("--iterations")) {
    SetIterations(experiment, *iterations);
  }
  ValidateExperiment(experiment);
  if (experiment.algorithm.type() != "pmmh") {
    throw ExperimentError("algorithm.type", "bps hw tune runs pmmh sessions, not '" +
                                                experiment.algorithm.type() + "'");
  }

  OutputDirectory directory(out);
  const bool show = !args.Has("--quiet");
  ProgressReporter progress("bps hw tune", PlannedIterations(experiment), "it", show);

  link::LinkClient client;
  ConnectOrThrow(client, address);
  progress.Note("connected to " + address.ToString() + ": " + LinkSummary(client.health()));
  const std::unique_ptr<link::DeviceLink> device = link::WrapLinkClient(client);
  link::EpisodeLog log;
  link::DeviceEpisodeSource* device_source = nullptr;
  const ExperimentModel model(experiment, [&](const ExperimentModel& m) {
    auto made = std::make_unique<link::DeviceEpisodeSource>(m, *device, &log);
    device_source = made.get();
    return made;
  });
  const int dimension = ParameterDim(experiment);
  link::TuningSession session(model, directory.path(), &log);
  directory.Keep();  // from here on the directory holds the checkpoint
  InstallInterruptHandler();
  const auto start = std::chrono::steady_clock::now();
  if (resume) {
    session.Resume();
    progress.Note("resumed after iteration " + std::to_string(session.iterations_done()) +
                  " of " + std::to_string(session.iterations_total()));
  } else {
    session.Start();
  }
  WriteEpisodes(directory.path(), log, dimension);

  const std::string resume_hint =
      "resume with: bps hw tune --resume " + directory.path() + " --link " + address.ToString();
  int aborted = 0;
  for (const link::EpisodeLogEntry& entry : log.entries()) aborted += entry.status == EpisodeStatus::kAborted;
  while (!session.done() && !InterruptRequested()) {
    if (device_source->operator_needed()) {
      progress.Finish(session.iterations_done(), session.runner().acceptance());
      std::fprintf(stderr, "bps: %s\nbps: session stopped after iteration %d of %d; the "
                           "checkpoint is kept; once the robot is safe: bps hw clear --link %s; "
                           "then %s\n",
                   device_source->operator_message().c_str(), session.iterations_done(),
                   session.iterations_total(), address.ToString().c_str(), resume_hint.c_str());
      return kExitRuntimeError;
    }
    // A lost link: wait for the client to reconnect (it retries on its own).
    if (client.health().link != link::LinkState::kConnected) {
      progress.Note("link lost (" + client.health().last_error + "); waiting for it");
      while (client.health().link != link::LinkState::kConnected && !InterruptRequested()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      if (InterruptRequested()) break;
      progress.Note("link back: " + LinkSummary(client.health()));
    }
    session.Step();
    const link::EpisodeLogEntry last = device_source->last_entry();
    if (last.status == EpisodeStatus::kAborted) {
      ++aborted;
      progress.Note("iteration " + std::to_string(session.iterations_done()) +
                    ": episode aborted (" + last.cause + "); the chain keeps its state");
    }
    WriteEpisodes(directory.path(), log, dimension);
    char detail[160];
    std::snprintf(detail, sizeof detail, "acceptance %.1f%%  aborted %d  %s",
                  100.0 * session.runner().acceptance(), aborted,
                  link::DeviceStateName(client.health().device_state));
    progress.Update(session.iterations_done(), std::string(detail));
  }
  progress.Finish(session.iterations_done(), session.runner().acceptance());
  if (!session.done()) {
    std::fprintf(stderr, "bps: interrupted after iteration %d of %d; the checkpoint is kept; %s\n",
                 session.iterations_done(), session.iterations_total(), resume_hint.c_str());
    return kExitInterrupted;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string table = DescribeAlgorithm(experiment).table_name;
  RunOutputs outputs(directory.path(), table);
  outputs.Write(session.runner(), experiment, source, seconds);
  std::fputs(session.runner().Report(seconds).c_str(), stdout);
  std::printf("%d of %zu episodes aborted (no sample)\n", aborted, log.size());
  std::printf("wrote %s/{%s,summary.json,experiment.json,episodes.csv,checkpoint.json}\n",
              directory.path().c_str(), table.c_str());
  return kExitSuccess;
}

}  // namespace bps::cli
