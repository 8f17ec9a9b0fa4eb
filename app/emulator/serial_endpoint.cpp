#include "serial_endpoint.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace bps::emulator {

namespace {

speed_t SpeedOf(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 576000: return B576000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    default: return B0;
  }
}

// Raw 8N1, no flow control, no echo, no line editing: bytes pass unchanged.
bool MakeRaw(int fd, speed_t speed, std::string* error) {
  termios tio = {};
  if (tcgetattr(fd, &tio) != 0) {
    *error = std::string("tcgetattr: ") + std::strerror(errno);
    return false;
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (speed != B0) {
    cfsetispeed(&tio, speed);
    cfsetospeed(&tio, speed);
  }
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    *error = std::string("tcsetattr: ") + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace

bool IsStandardBaud(int baud) { return SpeedOf(baud) != B0; }

std::unique_ptr<SerialEndpoint> SerialEndpoint::OpenPty(std::string* error) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) {
    *error = std::string("cannot create a pseudo-terminal: ") + std::strerror(errno);
    if (master >= 0) close(master);
    return nullptr;
  }
  const char* name = ptsname(master);
  const std::string path = name ? name : "";
  const int slave = path.empty() ? -1 : open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave < 0 || !MakeRaw(slave, B0, error)) {
    if (slave < 0) *error = "cannot open the pseudo-terminal's slave " + path;
    close(master);
    if (slave >= 0) close(slave);
    return nullptr;
  }
  return std::unique_ptr<SerialEndpoint>(new SerialEndpoint(master, slave, "pty: " + path));
}

std::unique_ptr<SerialEndpoint> SerialEndpoint::OpenSerial(const std::string& path, int baud,
                                                           std::string* error) {
  if (!IsStandardBaud(baud)) {
    *error = std::to_string(baud) +
             " is not a standard baud rate (9600, 19200, 38400, 57600, 115200, 230400, "
             "460800, 500000, 576000, 921600, 1000000)";
    return nullptr;
  }
  const int fd = open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *error = "cannot open " + path + ": " + std::strerror(errno);
    return nullptr;
  }
  std::string problem;
  if (!MakeRaw(fd, SpeedOf(baud), &problem)) {
    *error = path + ": " + problem;
    close(fd);
    return nullptr;
  }
  return std::unique_ptr<SerialEndpoint>(
      new SerialEndpoint(fd, -1, "serial: " + path + " at " + std::to_string(baud) + " baud"));
}

SerialEndpoint::~SerialEndpoint() {
  if (fd_ >= 0) close(fd_);
  if (slave_fd_ >= 0) close(slave_fd_);
}

void SerialEndpoint::Poll(const Receive& receive) {
  FlushQueue();
  std::uint8_t buffer[4096];
  for (int i = 0; i < 16; ++i) {
    const ssize_t got = read(fd_, buffer, sizeof buffer);
    if (got <= 0) return;  // EAGAIN: nothing waiting
    receive(kSerialPeer, buffer, static_cast<std::size_t>(got), false);
  }
}

void SerialEndpoint::FlushQueue() {
  while (!queue_.empty()) {
    const ssize_t written = write(fd_, queue_.data(), queue_.size());
    if (written <= 0) return;  // the line is full (no reader, or the baud rate)
    queue_.erase(queue_.begin(), queue_.begin() + written);
  }
}

bool SerialEndpoint::Send(link::PeerId peer, const std::uint8_t* data, std::size_t size) {
  if (peer != kSerialPeer) return false;
  FlushQueue();
  if (queue_.empty()) {
    const ssize_t written = write(fd_, data, size);
    if (written == static_cast<ssize_t>(size)) return true;
    const std::size_t done = written > 0 ? static_cast<std::size_t>(written) : 0;
    // The rest of a frame already begun must follow, or the host sees a truncated frame.
    queue_.insert(queue_.end(), data + done, data + size);
    return true;
  }
  if (queue_.size() + size > kMaxQueued) return false;
  queue_.insert(queue_.end(), data, data + size);
  return true;
}

std::string SerialEndpoint::Describe() const { return description_; }

}  // namespace bps::emulator
