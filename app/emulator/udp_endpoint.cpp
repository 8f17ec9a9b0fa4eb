#include "udp_endpoint.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace bps::emulator {

std::unique_ptr<UdpEndpoint> UdpEndpoint::Open(const std::string& host, int port,
                                               std::string* error) {
  const std::string where = host + ":" + std::to_string(port);
  addrinfo hints = {};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found); rc != 0) {
    *error = "cannot resolve '" + host + "': " + gai_strerror(rc);
    return nullptr;
  }
  sockaddr_in address = *reinterpret_cast<const sockaddr_in*>(found->ai_addr);
  freeaddrinfo(found);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    *error = std::string("cannot create a UDP socket: ") + std::strerror(errno);
    return nullptr;
  }
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    *error = "cannot bind " + where + ": " + std::strerror(errno);
    close(fd);
    return nullptr;
  }
  socklen_t length = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  return std::unique_ptr<UdpEndpoint>(new UdpEndpoint(fd, address));
}

UdpEndpoint::~UdpEndpoint() {
  if (fd_ >= 0) close(fd_);
}

link::PeerId UdpEndpoint::PeerFor(const sockaddr_in& address) {
  for (const Peer& peer : peers_)
    if (peer.address.sin_addr.s_addr == address.sin_addr.s_addr &&
        peer.address.sin_port == address.sin_port)
      return peer.id;
  // A new sender. The table forgets the oldest peer so that a flood of senders cannot grow it
  // (a forgotten session peer gets a new PeerId if it comes back, so the core refuses it).
  if (peers_.size() >= kMaxPeers) peers_.erase(peers_.begin());
  peers_.push_back({address, next_peer_++});
  return peers_.back().id;
}

void UdpEndpoint::Poll(const Receive& receive) {
  std::uint8_t buffer[65536];
  // At most 256 datagrams per tick: a flood is shed by the socket's buffer, not by the loop.
  for (int i = 0; i < 256; ++i) {
    sockaddr_in from = {};
    socklen_t length = sizeof from;
    const ssize_t got = recvfrom(fd_, buffer, sizeof buffer, 0,
                                 reinterpret_cast<sockaddr*>(&from), &length);
    if (got < 0) return;  // EAGAIN (nothing waiting) or a transient error
    receive(PeerFor(from), buffer, static_cast<std::size_t>(got), true);
  }
}

bool UdpEndpoint::Send(link::PeerId peer, const std::uint8_t* data, std::size_t size) {
  for (const Peer& known : peers_) {
    if (known.id != peer) continue;
    const ssize_t sent = sendto(fd_, data, size, 0,
                                reinterpret_cast<const sockaddr*>(&known.address),
                                sizeof known.address);
    return sent == static_cast<ssize_t>(size);
  }
  return false;  // a peer the table has forgotten
}

std::string UdpEndpoint::Describe() const {
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &bound_.sin_addr, text, sizeof text);
  return std::string("udp: ") + text + ":" + std::to_string(ntohs(bound_.sin_port));
}

}  // namespace bps::emulator
