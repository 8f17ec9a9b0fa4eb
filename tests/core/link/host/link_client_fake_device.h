#pragma once
// A device for the link client's tests: the real DeviceCore on its own thread at 1 kHz, with a
// trivial HAL (the joints rest at the home angles; torques are recorded, not applied), on a
// UDP socket on 127.0.0.1 or on the master side of a real pseudo-terminal. Faults are
// injected between the wire and the core: frames of a given type dropped on the way in, Acks
// of a given command dropped on the way out, every n-th outgoing frame dropped, or total
// silence both ways (a cable pulled).

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include "link/device/device_core.h"
#include "link/protocol/frame.h"
#include "link/protocol/payload_codec.h"
#include "link/transport/link_address.h"
#include "plants/pantograph/pantograph.h"

namespace bps::link::testing {

class FakeDevice : public DeviceHal {
 public:
  enum class Wire { kUdp, kPty };

  explicit FakeDevice(Wire wire = Wire::kUdp, DeviceConfig config = DeviceConfig())
      : wire_(wire), config_(config), socket_(io_), start_(Clock::now()) {
    home_ = PantographPlant(config_.plant).HomeAngles();
    if (wire_ == Wire::kUdp) {
      namespace ip = boost::asio::ip;
      socket_.open(ip::udp::v4());
      socket_.bind(ip::udp::endpoint(ip::make_address("127.0.0.1"), 0));
      socket_.non_blocking(true);
    } else {
      char name[256] = {};
      int slave = -1;
      if (::openpty(&master_, &slave, name, nullptr, nullptr) != 0) qFatal("openpty failed");
      ::close(slave);  // the client opens the slave by its path
      pty_path_ = name;
      ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    }
    core_ = std::make_unique<DeviceCore>(config_, *this);
    thread_ = std::thread([this] { Run(); });
  }

  ~FakeDevice() override {
    stop_ = true;
    thread_.join();
    if (master_ >= 0) ::close(master_);
  }

  LinkAddress address() const {
    LinkAddress address;
    if (wire_ == Wire::kUdp) {
      address.kind = LinkAddress::Kind::kUdp;
      address.host = "127.0.0.1";
      address.port = socket_.local_endpoint().port();
    } else {
      address.kind = LinkAddress::Kind::kSerial;
      address.device = pty_path_;
    }
    return address;
  }

  // ---- Faults (any thread) ----
  void SetSilent(bool silent) { silent_ = silent; }
  void DropIncoming(MessageType type, int count) {
    std::lock_guard lock(mutex_);
    drop_in_[type] += count;
  }
  void DropOutgoingAck(MessageType acked_type, int count) {
    std::lock_guard lock(mutex_);
    drop_ack_[acked_type] += count;
  }
  // Drops every n-th frame the core sends in a session (0: none).
  void DropEveryNthOutgoing(int n) { drop_every_ = n; }
  // The pty's master closes, as when the emulator exits.
  void ClosePty() {
    std::lock_guard lock(mutex_);
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }
  // Sends bytes to the session's host as if the device had (UDP only).
  void InjectToHost(const std::uint8_t* data, std::size_t size) {
    std::lock_guard lock(mutex_);
    const auto it = endpoints_.find(core_->session_peer());
    if (it != endpoints_.end()) socket_.send_to(boost::asio::buffer(data, size), it->second);
  }

  // ---- Observations (any thread) ----
  // `f(const DeviceCore&)` under the device's lock.
  template <typename F>
  auto With(F f) {
    std::lock_guard lock(mutex_);
    return f(static_cast<const DeviceCore&>(*core_));
  }
  DeviceState state() {
    return With([](const DeviceCore& core) { return core.state(); });
  }
  // Frames of `type` that arrived from the host (dropped ones included).
  int arrived(MessageType type) {
    std::lock_guard lock(mutex_);
    return arrived_[type];
  }
  // Ticks with a nonzero torque written since the e-stop Ack went out (must stay 0).
  int torque_ticks_after_estop() {
    std::lock_guard lock(mutex_);
    return torque_after_estop_;
  }

  // ---- DeviceHal (the device thread, under mutex_) ----
  EncoderReading ReadEncoders() override {
    EncoderReading reading;
    reading.q1 = home_.x();
    reading.q2 = home_.y();
    return reading;
  }
  void WriteTorques(double tau1, double tau2) override {
    if (estop_acked_ && (tau1 != 0.0 || tau2 != 0.0)) ++torque_after_estop_;
  }
  std::uint64_t NowMicroseconds() override {
    return 1 + static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                              Clock::now() - start_)
                                              .count());
  }
  bool SendBytes(PeerId peer, const std::uint8_t* data, std::size_t size) override {
    if (silent_) return true;  // lost on the wire
    if (DropOutgoing(data, size)) return true;
    if (wire_ == Wire::kUdp) {
      const auto it = endpoints_.find(peer);
      if (it == endpoints_.end()) return false;
      boost::system::error_code ec;
      socket_.send_to(boost::asio::buffer(data, size), it->second, 0, ec);
      return !ec;
    }
    if (master_ < 0) return false;
    return ::write(master_, data, size) == static_cast<ssize_t>(size);
  }

 private:
  using Clock = std::chrono::steady_clock;

  void Run() {
    auto next = Clock::now();
    while (!stop_) {
      next += std::chrono::milliseconds(1);
      std::this_thread::sleep_until(next);
      if (Clock::now() - next > std::chrono::milliseconds(50)) next = Clock::now();  // stalled
      std::lock_guard lock(mutex_);
      if (wire_ == Wire::kUdp) ReceiveUdp(); else ReceivePty();
      core_->Tick();
    }
  }

  void ReceiveUdp() {
    for (;;) {
      boost::asio::ip::udp::endpoint from;
      boost::system::error_code ec;
      const std::size_t size = socket_.receive_from(boost::asio::buffer(rx_), from, 0, ec);
      if (ec) return;  // would block: nothing more this tick
      if (silent_) continue;
      PeerId peer = 0;
      for (const auto& [id, endpoint] : endpoints_)
        if (endpoint == from) peer = id;
      if (peer == 0) {
        peer = next_peer_++;
        endpoints_[peer] = from;
      }
      if (DropIncoming(rx_.data(), size)) continue;
      core_->OnBytes(peer, rx_.data(), size);
      core_->OnDatagramEnd(peer);
    }
  }

  void ReceivePty() {
    if (master_ < 0) return;
    for (;;) {
      const ssize_t n = ::read(master_, rx_.data(), rx_.size());
      if (n <= 0) return;
      if (silent_) continue;
      // A stream: drops are decided per whole frame by reframing here.
      in_decoder_.Feed(rx_.data(), static_cast<std::size_t>(n));
      Frame frame;
      while (in_decoder_.Next(&frame)) {
        std::uint8_t bytes[kMaxFrameSize];
        const std::size_t size = EncodeFrame(frame.header, frame.payload,
                                             frame.header.payload_size, bytes, sizeof bytes);
        if (DropIncoming(bytes, size)) continue;
        core_->OnBytes(1, bytes, size);
      }
    }
  }

  // Counts the frame and says whether to drop it (one frame per datagram from the client).
  bool DropIncoming(const std::uint8_t* data, std::size_t size) {
    if (size < kHeaderSize) return false;
    const auto type = static_cast<MessageType>(data[3]);
    ++arrived_[type];
    int& pending = drop_in_[type];
    if (pending > 0) {
      --pending;
      return true;
    }
    return false;
  }

  bool DropOutgoing(const std::uint8_t* data, std::size_t size) {
    StreamDecoder decoder;
    decoder.Feed(data, size);
    Frame frame;
    if (!decoder.Next(&frame)) return false;
    if (frame.header.session_id != 0 && drop_every_ > 0 && ++sent_in_session_ % drop_every_ == 0)
      return true;
    Ack ack;
    if (!DecodeMessage(frame, &ack)) return false;
    int& pending = drop_ack_[ack.acked_type];
    if (pending > 0) {
      --pending;
      return true;
    }
    if (ack.acked_type == MessageType::kEmergencyStop) estop_acked_ = true;
    return false;
  }

  Wire wire_;
  DeviceConfig config_;
  boost::asio::io_context io_;
  boost::asio::ip::udp::socket socket_;
  int master_ = -1;
  std::string pty_path_;
  StreamDecoder in_decoder_;
  Clock::time_point start_;
  Eigen::Vector2d home_;
  std::array<std::uint8_t, 65536> rx_{};
  std::map<PeerId, boost::asio::ip::udp::endpoint> endpoints_;
  PeerId next_peer_ = 1;
  std::map<MessageType, int> drop_in_, drop_ack_, arrived_;
  std::atomic<bool> silent_{false}, stop_{false};
  std::atomic<int> drop_every_{0};
  std::uint64_t sent_in_session_ = 0;
  bool estop_acked_ = false;
  int torque_after_estop_ = 0;
  std::mutex mutex_;
  std::unique_ptr<DeviceCore> core_;
  std::thread thread_;
};

}  // namespace bps::link::testing
