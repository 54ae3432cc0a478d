// svs/datalink/transport.h — the datalink's receivers: UDP (IPv4/IPv6,
// unicast and broadcast, several ports) and SocketCAN raw sockets (classic
// CAN, 11/29-bit ids), on their own threads. A receive thread timestamps each
// datagram/frame and pushes it into a bounded queue; a decode thread drains
// the queue through Ingest into the StateStore. Nothing here blocks the
// frame: a full queue drops its oldest entry, and every loss — queue
// overflow or the kernel's own socket-buffer drops (SO_RXQ_OVFL) — is
// counted per source. No socket type appears in this header.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "svs/core/result.h"
#include "svs/datalink/can_frame.h"
#include "svs/datalink/ingest.h"
#include "svs/datalink/state_store.h"

namespace svs::datalink {

// A sender that must be asked for its data, and where it listens.
struct UdpPeer {
  std::string host;                   // numeric IPv4/IPv6 address
  std::uint16_t port = 0;
};

struct UdpEndpoint {
  Protocol protocol = Protocol::kGdl90;
  std::uint16_t port = 0;             // 0: an ephemeral port (tests); see Datalink::udp_ports()
  std::string bind_address = "::";    // "::" = every IPv6 and IPv4 address; or "0.0.0.0", "127.0.0.1", "::1"
  std::optional<int> priority;        // default per protocol (default_priority)
  // xplane-rref only: X-Plane's receive address (port 49000). The endpoint's
  // own socket sends the subscription there (X-Plane answers to the port a
  // request came from), again every DatalinkConfig::resubscribe_s since
  // X-Plane forgets its subscribers when it restarts, and cancels it
  // (frequency 0) when the datalink stops.
  std::optional<UdpPeer> subscribe_to;
};

struct CanEndpoint {
  Protocol protocol = Protocol::kCanAerospace;
  std::string interface = "can0";
  std::optional<int> priority;
};

// default_priority() and default_expected_period_s() are the protocol table's (svs/datalink/protocol.h).

// One received datagram or frame, as the receive thread saw it.
struct Packet {
  std::size_t channel = 0;           // index: UDP endpoints first, then CAN endpoints
  bool is_can = false;
  TimePoint receive_time{};          // our monotonic clock
  std::int64_t wall_time_us = 0;     // kernel receive timestamp (SO_TIMESTAMP), Unix epoch
  std::vector<std::uint8_t> bytes;   // UDP payload
  CanFrame frame;                    // CAN frame
  // UDP addressing, for the recorder.
  bool ipv6 = false;
  std::array<std::uint8_t, 16> src_addr{}, dst_addr{};
  std::uint16_t src_port = 0, dst_port = 0;
};

struct ChannelStats {
  std::string name;             // "gdl90:4000", "canaerospace:vcan0"
  std::uint64_t received = 0;   // packets taken off the socket
  std::uint64_t queue_drops = 0;
  std::uint64_t kernel_drops = 0;
  std::uint64_t decoded = 0;    // packets handed to the decoder
  std::uint64_t requests_sent = 0;  // subscription datagrams sent (UdpEndpoint::subscribe_to)
  std::uint64_t send_errors = 0;    // ... that the kernel refused (no route, peer's port closed)
  SourceId source = 0;              // its source in the StateStore
  Protocol protocol = Protocol::kGdl90;
};

struct DatalinkConfig {
  std::vector<UdpEndpoint> udp;
  std::vector<CanEndpoint> can;
  std::size_t queue_capacity = 4096;
  int socket_receive_buffer_bytes = 0;       // 0: kernel default
  bool decode = true;                        // false: receive and tap only (svs record)
  double resubscribe_s = 5.0;                // period of the subscription requests (subscribe_to)
  std::function<void(const Packet&)> tap;    // every packet, on the decode thread
};

class Datalink {
 public:
  // Opens every endpoint and starts the threads; any endpoint failing -> error, nothing runs.
  static Result<std::unique_ptr<Datalink>> start(DatalinkConfig config, StateStore& store);
  ~Datalink();
  Datalink(const Datalink&) = delete;
  Datalink& operator=(const Datalink&) = delete;

  // Stops receiving, decodes what is queued, joins the threads. Idempotent.
  void stop();
  // Waits until everything received so far has been decoded (tests, shutdown).
  bool wait_until_drained(std::chrono::milliseconds timeout);

  std::vector<std::uint16_t> udp_ports() const;     // as bound
  std::vector<ChannelStats> stats() const;
  std::vector<SourceId> sources() const;            // per channel, in the store

  struct Impl;

 private:
  explicit Datalink(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// A plain UDP sender (tests, the simulator's transmitters, tools).
class UdpSender {
 public:
  static Result<UdpSender> open(const std::string& host, std::uint16_t port, bool broadcast = false);
  UdpSender(UdpSender&& other) noexcept;
  UdpSender& operator=(UdpSender&& other) noexcept;
  ~UdpSender();
  Status send(std::span<const std::uint8_t> bytes);

 private:
  UdpSender(int fd, std::vector<std::uint8_t> addr) : fd_(fd), addr_(std::move(addr)) {}
  int fd_ = -1;
  std::vector<std::uint8_t> addr_;  // sockaddr bytes
};

// A bound UDP socket that receives datagrams and answers their senders: the
// simulator's stand-in for X-Plane's receive port (49000), which takes RREF
// subscriptions and sends the replies back to the port each came from.
class UdpSocket {
 public:
  // bind_address "::" (every IPv6 and IPv4 address), "0.0.0.0", "127.0.0.1", ...; port 0: ephemeral.
  static Result<UdpSocket> bind(const std::string& bind_address, std::uint16_t port);
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  ~UdpSocket();

  struct Datagram {
    std::vector<std::uint8_t> bytes;
    UdpPeer from;  // numeric; an IPv4 sender on a dual-stack socket as IPv4
  };
  // The next waiting datagram, without blocking; nullopt when none is waiting.
  std::optional<Datagram> receive();
  Status send_to(const UdpPeer& to, std::span<const std::uint8_t> bytes);
  std::uint16_t port() const;  // as bound

 private:
  explicit UdpSocket(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// A SocketCAN raw sender (the simulator's CAN transmitters). Other sockets on
// the same host see what it sends (the kernel's CAN loopback is on by default).
class CanSender {
 public:
  static Result<CanSender> open(const std::string& interface);
  CanSender(CanSender&& other) noexcept;
  CanSender& operator=(CanSender&& other) noexcept;
  ~CanSender();
  // Waits up to 100 ms for room in the interface's queue; then an error.
  Status send(const CanFrame& frame);

 private:
  explicit CanSender(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace svs::datalink
