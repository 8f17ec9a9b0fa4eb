// ListSerialPorts (byte_transport.h): the workbench's port list.

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "link/transport/byte_transport.h"

namespace bps::link {
namespace {

bool StartsWith(const std::string& name, const char* prefix) {
  return name.rfind(prefix, 0) == 0;
}

// Linux creates /dev/ttyS0..31 whether or not a UART sits behind them; opening one without
// hardware fails (EIO), so those that open and answer tcgetattr are real. USB and ACM devices
// exist only when plugged in and are not opened here: opening a CDC port toggles DTR, which
// resets many microcontroller boards.
bool OnBoardPortAnswers(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  termios settings{};
  const bool answers = ::tcgetattr(fd, &settings) == 0;
  ::close(fd);
  return answers;
}

}  // namespace

std::vector<std::string> ListSerialPorts() {
  namespace fs = std::filesystem;
  std::vector<std::string> ports;
  std::error_code ec;
  for (fs::directory_iterator it("/dev", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (StartsWith(name, "ttyUSB") || StartsWith(name, "ttyACM") || StartsWith(name, "ttyAMA"))
      ports.push_back(it->path().string());
    else if (StartsWith(name, "ttyS") && OnBoardPortAnswers(it->path().string()))
      ports.push_back(it->path().string());
  }
  // The stable names of USB adapters (they survive re-plugging in another socket).
  ec.clear();
  for (fs::directory_iterator it("/dev/serial/by-id", ec), end; !ec && it != end;
       it.increment(ec))
    ports.push_back(it->path().string());
  std::sort(ports.begin(), ports.end());
  ports.erase(std::unique(ports.begin(), ports.end()), ports.end());
  return ports;
}

}  // namespace bps::link
