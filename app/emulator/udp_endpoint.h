#pragma once
/// A UDP socket bound to HOST:PORT (port 0: the system picks one; Describe() gives it). Each
/// sender address is a peer; the table holds kMaxPeers, the oldest forgotten first.

#include <netinet/in.h>

#include <memory>
#include <string>
#include <vector>

#include "endpoint.h"

namespace bps::emulator {

class UdpEndpoint final : public Endpoint {
 public:
  /// nullptr with *error ("cannot bind 127.0.0.1:80: Permission denied").
  static std::unique_ptr<UdpEndpoint> Open(const std::string& host, int port,
                                           std::string* error);
  ~UdpEndpoint() override;
  void Poll(const Receive& receive) override;
  bool Send(link::PeerId peer, const std::uint8_t* data, std::size_t size) override;
  std::string Describe() const override;

 private:
  static constexpr std::size_t kMaxPeers = 64;
  struct Peer {
    sockaddr_in address;
    link::PeerId id;
  };
  UdpEndpoint(int fd, sockaddr_in bound) : fd_(fd), bound_(bound) {}
  link::PeerId PeerFor(const sockaddr_in& address);

  int fd_ = -1;
  sockaddr_in bound_;
  std::vector<Peer> peers_;
  link::PeerId next_peer_ = 1;
};

}  // namespace bps::emulator
