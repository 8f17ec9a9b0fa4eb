#include "link/protocol/messages.h"

namespace bps::link {

bool IsKnownMessageType(std::uint8_t type) {
  switch (static_cast<MessageType>(type)) {
    case MessageType::kHello:
    case MessageType::kHelloReply:
    case MessageType::kHeartbeat:
    case MessageType::kSetGains:
    case MessageType::kStartEpisode:
    case MessageType::kStopEpisode:
    case MessageType::kEmergencyStop:
    case MessageType::kClearFault:
    case MessageType::kEnable:
    case MessageType::kHome:
    case MessageType::kStatusRequest:
    case MessageType::kResendTelemetry:
    case MessageType::kDisable:
    case MessageType::kTelemetry:
    case MessageType::kEpisodeEnd:
    case MessageType::kStatus:
    case MessageType::kAck:
    case MessageType::kError:
      return true;
  }
  return false;
}

const char* MessageTypeName(MessageType type) {
  switch (type) {
    case MessageType::kHello: return "hello";
    case MessageType::kHelloReply: return "hello_reply";
    case MessageType::kHeartbeat: return "heartbeat";
    case MessageType::kSetGains: return "set_gains";
    case MessageType::kStartEpisode: return "start_episode";
    case MessageType::kStopEpisode: return "stop_episode";
    case MessageType::kEmergencyStop: return "emergency_stop";
    case MessageType::kClearFault: return "clear_fault";
    case MessageType::kEnable: return "enable";
    case MessageType::kHome: return "home";
    case MessageType::kStatusRequest: return "status_request";
    case MessageType::kResendTelemetry: return "resend_telemetry";
    case MessageType::kDisable: return "disable";
    case MessageType::kTelemetry: return "telemetry";
    case MessageType::kEpisodeEnd: return "episode_end";
    case MessageType::kStatus: return "status";
    case MessageType::kAck: return "ack";
    case MessageType::kError: return "error";
  }
  return "unknown";
}

const char* DeviceStateName(DeviceState state) {
  switch (state) {
    case DeviceState::kIdle: return "idle";
    case DeviceState::kHoming: return "homing";
    case DeviceState::kReady: return "ready";
    case DeviceState::kRunning: return "running";
    case DeviceState::kFaulted: return "faulted";
    case DeviceState::kEStopped: return "e_stopped";
  }
  return "unknown";
}

const char* FaultCauseName(FaultCause cause) {
  switch (cause) {
    case FaultCause::kNone: return "none";
    case FaultCause::kWatchdog: return "watchdog";
    case FaultCause::kEmergencyStop: return "emergency_stop";
    case FaultCause::kWorkspace: return "workspace";
    case FaultCause::kSingularity: return "singularity";
    case FaultCause::kSensor: return "sensor";
    case FaultCause::kHostStop: return "host_stop";
    case FaultCause::kDisabled: return "disabled";
  }
  return "unknown";
}

const char* EpisodeResultName(EpisodeResult result) {
  switch (result) {
    case EpisodeResult::kCompleted: return "completed";
    case EpisodeResult::kFailed: return "failed";
    case EpisodeResult::kStopped: return "stopped";
    case EpisodeResult::kAborted: return "aborted";
  }
  return "unknown";
}

const char* AckResultName(AckResult result) {
  switch (result) {
    case AckResult::kOk: return "ok";
    case AckResult::kWrongState: return "wrong_state";
    case AckResult::kBadArgument: return "bad_argument";
    case AckResult::kUnsupported: return "unsupported";
  }
  return "unknown";
}

const char* ErrorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kBusy: return "busy";
    case ErrorCode::kNoSession: return "no_session";
    case ErrorCode::kBadVersion: return "bad_version";
    case ErrorCode::kMalformed: return "malformed";
  }
  return "unknown";
}

}  // namespace bps::link
