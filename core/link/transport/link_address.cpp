#include "link/transport/link_address.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <string_view>

namespace bps::link {
namespace {

// The termios rates that boost::asio::serial_port_base::baud_rate maps on Linux (Boost 1.74
// has no 1500000); a USB serial adapter or a microcontroller's CDC port takes any of them.
constexpr std::array<int, 18> kStandardBaudRates = {
    1200,   2400,   4800,   9600,    19200,   38400,   57600,   115200,  230400,
    460800, 500000, 576000, 921600, 1000000, 1152000, 2000000, 3000000, 4000000};

std::string BaudRateList() {
  std::string list;
  for (int rate : kStandardBaudRates) {
    if (!list.empty()) list += ", ";
    list += std::to_string(rate);
  }
  return list;
}

bool Fail(std::string* error, const std::string& text, const std::string& what) {
  if (error) *error = (text.empty() ? std::string("(empty)") : text) + ": " + what;
  return false;
}

// A whole decimal number in [min, max]; false for anything else (sign, spaces, overflow).
bool ParseInt(std::string_view digits, int min, int max, int* value) {
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(),
                                     [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  long long parsed = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), parsed);
  if (ec != std::errc() || end != digits.data() + digits.size()) return false;
  if (parsed < min || parsed > max) return false;
  *value = static_cast<int>(parsed);
  return true;
}

bool ValidHostName(std::string_view host) {
  if (host.empty()) return false;
  return std::all_of(host.begin(), host.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
  });
}

// Hex digits, ':' and '.' (an embedded IPv4), then optionally %ZONE (an interface name).
bool ValidIpv6Literal(std::string_view host) {
  const std::size_t percent = host.find('%');
  const std::string_view address = host.substr(0, percent);
  if (address.empty() || address.find(':') == std::string_view::npos) return false;
  const bool address_ok = std::all_of(address.begin(), address.end(), [](char c) {
    return std::isxdigit(static_cast<unsigned char>(c)) || c == ':' || c == '.';
  });
  if (percent == std::string_view::npos) return address_ok;
  return address_ok && ValidHostName(host.substr(percent + 1));
}

// "HOST:PORT" or "[V6]:PORT" into host and port. `allow_empty_host` for bind=:PORT, and
// `min_port` 0 for a bind (0 = ephemeral). `what` names the part in messages ("bind").
bool ParseHostPort(std::string_view text, const std::string& whole, const char* what,
                   bool allow_empty_host, int min_port, std::string* host, int* port,
                   std::string* error) {
  std::string_view host_part, port_part;
  if (!text.empty() && text.front() == '[') {
    const std::size_t close = text.find(']');
    if (close == std::string_view::npos)
      return Fail(error, whole, std::string(what) + ": '[' without a closing ']'");
    host_part = text.substr(1, close - 1);
    if (!ValidIpv6Literal(host_part))
      return Fail(error, whole,
                  std::string(what) + ": '" + std::string(host_part) + "' is not an IPv6 address");
    if (close + 1 >= text.size() || text[close + 1] != ':')
      return Fail(error, whole, std::string(what) + ": missing :PORT after the address");
    port_part = text.substr(close + 2);
  } else {
    const std::size_t colon = text.rfind(':');
    if (colon == std::string_view::npos)
      return Fail(error, whole, std::string(what) + ": missing :PORT");
    host_part = text.substr(0, colon);
    port_part = text.substr(colon + 1);
    if (host_part.find(':') != std::string_view::npos)
      return Fail(error, whole,
                  std::string(what) + ": an IPv6 address must be written in brackets, [::1]:PORT");
    if (host_part.empty() && !allow_empty_host)
      return Fail(error, whole, std::string(what) + ": missing the host before :PORT");
    if (!host_part.empty() && !ValidHostName(host_part))
      return Fail(error, whole,
                  std::string(what) + ": '" + std::string(host_part) +
                      "' is not a host name or address");
  }
  if (port_part.empty()) return Fail(error, whole, std::string(what) + ": missing the port");
  if (!ParseInt(port_part, min_port, 65535, port))
    return Fail(error, whole,
                std::string(what) + ": port must be " + std::to_string(min_port) +
                    "..65535, not '" + std::string(port_part) + "'");
  *host = std::string(host_part);
  return true;
}

// Splits "a=1&b=2" into key/value pairs; false with a message on "a" or "=1".
template <typename Visit>
bool ForEachOption(std::string_view query, const std::string& whole, std::string* error,
                   Visit visit) {
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view item = query.substr(0, amp);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0)
      return Fail(error, whole,
                  "option '" + std::string(item) + "' must be written NAME=VALUE");
    if (!visit(item.substr(0, eq), item.substr(eq + 1))) return false;
    if (amp == std::string_view::npos) break;
    query.remove_prefix(amp + 1);
    if (query.empty()) return Fail(error, whole, "a trailing '&' with no option after it");
  }
  return true;
}

std::string HostForUri(const std::string& host) {
  return host.find(':') != std::string::npos ? "[" + host + "]" : host;
}

bool ParseUdp(std::string_view rest, const std::string& whole, LinkAddress* address,
              std::string* error) {
  address->kind = LinkAddress::Kind::kUdp;
  const std::size_t question = rest.find('?');
  const std::string_view peer = rest.substr(0, question);
  if (peer.empty()) return Fail(error, whole, "missing HOST:PORT after udp://");
  if (!ParseHostPort(peer, whole, "device", false, 1, &address->host, &address->port, error))
    return false;
  if (question == std::string_view::npos) return true;
  bool seen_bind = false;
  return ForEachOption(rest.substr(question + 1), whole, error,
                       [&](std::string_view key, std::string_view value) {
                         if (key != "bind")
                           return Fail(error, whole,
                                       "unknown option '" + std::string(key) +
                                           "' (udp:// takes bind=HOST:PORT)");
                         if (seen_bind) return Fail(error, whole, "bind given twice");
                         seen_bind = true;
                         return ParseHostPort(value, whole, "bind", true, 0, &address->bind_host,
                                              &address->bind_port, error);
                       });
}

bool ParseSerial(std::string_view rest, const std::string& whole, LinkAddress* address,
                 std::string* error) {
  address->kind = LinkAddress::Kind::kSerial;
  const std::size_t question = rest.find('?');
  address->device = std::string(rest.substr(0, question));
  if (address->device.empty())
    return Fail(error, whole, "missing the device path after serial: (serial:/dev/ttyUSB0)");
  if (question == std::string_view::npos) return true;
  bool seen_baud = false;
  return ForEachOption(
      rest.substr(question + 1), whole, error, [&](std::string_view key, std::string_view value) {
        if (key != "baud")
          return Fail(error, whole,
                      "unknown option '" + std::string(key) + "' (serial: takes baud=RATE)");
        if (seen_baud) return Fail(error, whole, "baud given twice");
        seen_baud = true;
        int rate = 0;
        if (!ParseInt(value, 1, 100000000, &rate))
          return Fail(error, whole, "baud must be a whole number, not '" + std::string(value) + "'");
        if (std::find(kStandardBaudRates.begin(), kStandardBaudRates.end(), rate) ==
            kStandardBaudRates.end())
          return Fail(error, whole,
                      std::to_string(rate) + " is not a standard baud rate (" + BaudRateList() +
                          ")");
        address->baud = rate;
        return true;
      });
}

}  // namespace

std::string LinkAddress::ToString() const {
  if (kind == Kind::kSerial) return "serial:" + device + "?baud=" + std::to_string(baud);
  std::string text = "udp://" + HostForUri(host) + ":" + std::to_string(port);
  if (!bind_host.empty() || bind_port != 0)
    text += "?bind=" + HostForUri(bind_host) + ":" + std::to_string(bind_port);
  return text;
}

std::optional<LinkAddress> ParseLinkAddress(const std::string& text, std::string* error) {
  if (text.empty()) {
    Fail(error, text, "no link given (udp://HOST:PORT or serial:/dev/ttyUSB0?baud=921600)");
    return std::nullopt;
  }
  if (std::any_of(text.begin(), text.end(),
                  [](char c) { return std::isspace(static_cast<unsigned char>(c)); })) {
    Fail(error, text, "a link address contains no spaces");
    return std::nullopt;
  }
  const std::string_view view(text);
  LinkAddress address;
  bool ok = false;
  if (view.starts_with("udp://")) {
    ok = ParseUdp(view.substr(6), text, &address, error);
  } else if (view.starts_with("serial:")) {
    ok = ParseSerial(view.substr(7), text, &address, error);
  } else {
    Fail(error, text,
         "unknown kind of link (write udp://HOST:PORT or serial:/dev/ttyUSB0?baud=921600)");
  }
  if (!ok) return std::nullopt;
  return address;
}

}  // namespace bps::link
