#include "svs/datalink/transport.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <netinet/in.h>
#include <poll.h>
#include <algorithm>
#include <sys/eventfd.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <cstring>
#include <mutex>
#include <thread>

#include "bounded_queue.h"
#include "svs/datalink/xplane_rref.h"

namespace svs::datalink {

namespace {

std::string errno_text() { return std::strerror(errno); }

struct Fd {
  int fd = -1;
  Fd() = default;
  explicit Fd(int f) : fd(f) {}
  Fd(Fd&& o) noexcept : fd(o.fd) { o.fd = -1; }
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) { reset(); fd = o.fd; o.fd = -1; }
    return *this;
  }
  ~Fd() { reset(); }
  void reset() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

template <typename T>
void set_opt(int fd, int level, int name, T value) {
  (void)::setsockopt(fd, level, name, &value, sizeof value);
}

// Who holds a UDP port, from /proc: "pid 1234 (svs)", or "" when it cannot
// be told (another user's process, or no /proc).
std::string udp_port_holder(std::uint16_t port) {
  std::set<std::string> inodes;
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream f(line);
      std::string slot, local, remote, state, queues, timer, retr, uid, timeout, inode;
      if (!(f >> slot >> local >> remote >> state >> queues >> timer >> retr >> uid >> timeout >> inode)) continue;
      const auto colon = local.rfind(':');
      if (colon == std::string::npos) continue;
      if (std::strtoul(local.c_str() + colon + 1, nullptr, 16) == port && inode != "0") inodes.insert("socket:[" + inode + "]");
    }
  }
  if (inodes.empty()) return "";
  std::error_code ec;
  for (const auto& proc : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::error_code fd_ec;
    for (const auto& fd : std::filesystem::directory_iterator(proc.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      const auto target = std::filesystem::read_symlink(fd.path(), link_ec);
      if (link_ec || !inodes.contains(target.string())) continue;
      std::ifstream comm(proc.path() / "comm");
      std::string name;
      std::getline(comm, name);
      return "pid " + pid + " (" + name + ")";
    }
  }
  return "";
}

// The display's advice when its port is taken.
constexpr const char* kDisplayPortHint =
    "; to record beside a running display, record its traffic with tshark/tcpdump on the port, or stop it and "
    "let `svs record` take the port";

Result<Fd> open_udp(const UdpEndpoint& ep, int rcvbuf, const char* in_use_hint) {
  in6_addr a6{};
  in_addr a4{};
  const bool v6 = ::inet_pton(AF_INET6, ep.bind_address.c_str(), &a6) == 1;
  if (!v6 && ::inet_pton(AF_INET, ep.bind_address.c_str(), &a4) != 1) {
    return make_error(ErrorCode::kConfig, "udp: bind address '" + ep.bind_address + "' is neither IPv4 nor IPv6");
  }
  Fd s(::socket(v6 ? AF_INET6 : AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (s.fd < 0) return make_error(ErrorCode::kPlatform, "udp: socket: " + errno_text());
  // No SO_REUSEADDR: a second process binding the display's port would take
  // its datagrams (Linux delivers unicast UDP to one of the sockets), so the
  // port is the display's alone and a second bind fails, saying who holds it.
  set_opt(s.fd, SOL_SOCKET, SO_BROADCAST, 1);
  set_opt(s.fd, SOL_SOCKET, SO_RXQ_OVFL, 1);
  set_opt(s.fd, SOL_SOCKET, SO_TIMESTAMP, 1);
  if (rcvbuf > 0) set_opt(s.fd, SOL_SOCKET, SO_RCVBUF, rcvbuf);
  int bound = -1;
  if (v6) {
    set_opt(s.fd, IPPROTO_IPV6, IPV6_V6ONLY, 0);  // "::" also receives IPv4 (mapped)
    set_opt(s.fd, IPPROTO_IPV6, IPV6_RECVPKTINFO, 1);
    set_opt(s.fd, IPPROTO_IP, IP_PKTINFO, 1);
    sockaddr_in6 sa{};
    sa.sin6_family = AF_INET6;
    sa.sin6_port = htons(ep.port);
    sa.sin6_addr = a6;
    bound = ::bind(s.fd, reinterpret_cast<const sockaddr*>(&sa), sizeof sa);
  } else {
    set_opt(s.fd, IPPROTO_IP, IP_PKTINFO, 1);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(ep.port);
    sa.sin_addr = a4;
    bound = ::bind(s.fd, reinterpret_cast<const sockaddr*>(&sa), sizeof sa);
  }
  if (bound != 0) {
    const int err = errno;
    std::string why = "udp: bind " + ep.bind_address + " port " + std::to_string(ep.port) + ": " + errno_text();
    if (err == EADDRINUSE) {
      const std::string holder = udp_port_holder(ep.port);
      why += holder.empty() ? " (another process receives on it)" : " (held by " + holder + ")";
      why += in_use_hint;
    }
    return make_error(ErrorCode::kPlatform, why);
  }
  return s;
}

// The sockaddr bytes of host:port for a socket of this family (0: the host's
// own). A dual-stack IPv6 socket reaches an IPv4 host at its v4-mapped address.
Result<std::vector<std::uint8_t>> socket_address(const std::string& host, std::uint16_t port, int family) {
  sockaddr_in a4{};
  sockaddr_in6 a6{};
  const auto bytes = [](const auto& sa) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&sa);
    return std::vector<std::uint8_t>(p, p + sizeof sa);
  };
  if (::inet_pton(AF_INET, host.c_str(), &a4.sin_addr) == 1) {
    if (family == AF_INET6) {
      a6.sin6_family = AF_INET6;
      a6.sin6_port = htons(port);
      a6.sin6_addr.s6_addr[10] = a6.sin6_addr.s6_addr[11] = 0xFF;
      std::memcpy(&a6.sin6_addr.s6_addr[12], &a4.sin_addr, 4);
      return bytes(a6);
    }
    a4.sin_family = AF_INET;
    a4.sin_port = htons(port);
    return bytes(a4);
  }
  if (::inet_pton(AF_INET6, host.c_str(), &a6.sin6_addr) == 1) {
    if (family == AF_INET) return make_error(ErrorCode::kConfig, "'" + host + "' is IPv6, the socket IPv4 (bind :: to reach it)");
    a6.sin6_family = AF_INET6;
    a6.sin6_port = htons(port);
    return bytes(a6);
  }
  return make_error(ErrorCode::kConfig, "'" + host + "' is not a numeric IPv4/IPv6 address");
}

int socket_family(int fd) {
  sockaddr_storage ss{};
  socklen_t len = sizeof ss;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&ss), &len) != 0) return AF_UNSPEC;
  return ss.ss_family;
}

std::uint16_t bound_port(int fd) {
  sockaddr_storage ss{};
  socklen_t len = sizeof ss;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&ss), &len) != 0) return 0;
  if (ss.ss_family == AF_INET6) return ntohs(reinterpret_cast<const sockaddr_in6*>(&ss)->sin6_port);
  return ntohs(reinterpret_cast<const sockaddr_in*>(&ss)->sin_port);
}

Result<Fd> open_can(const CanEndpoint& ep) {
  Fd s(::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW));
  if (s.fd < 0) {
    return make_error(ErrorCode::kPlatform, "socketcan: " + errno_text() +
                                                (errno == EAFNOSUPPORT ? " (this kernel has no SocketCAN; see scripts/kernel-tests.sh)" : ""));
  }
  if (ep.interface.empty() || ep.interface.size() >= IFNAMSIZ) return make_error(ErrorCode::kConfig, "socketcan: bad interface name");
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, ep.interface.c_str(), ep.interface.size());
  if (::ioctl(s.fd, SIOCGIFINDEX, &ifr) != 0) {
    return make_error(ErrorCode::kPlatform, "socketcan: interface " + ep.interface + ": " + errno_text());
  }
  set_opt(s.fd, SOL_SOCKET, SO_RXQ_OVFL, 1);
  set_opt(s.fd, SOL_SOCKET, SO_TIMESTAMP, 1);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(s.fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    return make_error(ErrorCode::kPlatform, "socketcan: bind " + ep.interface + ": " + errno_text());
  }
  return s;
}

std::int64_t wall_now_us() {
  timeval tv{};
  ::gettimeofday(&tv, nullptr);
  return static_cast<std::int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
}

}  // namespace


struct Datalink::Impl {
  struct Channel {
    Fd fd;
    bool is_can = false;
    Protocol protocol = Protocol::kGdl90;
    std::string name;
    std::uint16_t port = 0;
    SourceId source = 0;
    std::unique_ptr<Ingest> ingest;
    std::uint32_t last_ovfl = 0;
    std::atomic<std::uint64_t> received{0}, queue_drops{0}, kernel_drops{0}, decoded{0};
    std::vector<std::uint8_t> peer;  // sockaddr of UdpEndpoint::subscribe_to; empty: none
    TimePoint next_request{};
    std::atomic<std::uint64_t> requests_sent{0}, send_errors{0};
  };

  DatalinkConfig config;
  StateStore* store = nullptr;
  std::vector<std::unique_ptr<Channel>> channels;
  Fd wake;  // eventfd: stop
  detail::BoundedQueue<Packet> queue{4096};
  std::thread rx_thread, decode_thread;
  std::atomic<bool> stopping{false};
  std::atomic<std::uint64_t> pushed{0}, finished{0};
  std::once_flag stopped;

  explicit Impl(std::size_t capacity) : queue(capacity) {}

  void note_kernel_drops(Channel& ch, std::uint32_t ovfl) {
    if (ovfl != ch.last_ovfl) {
      const std::uint32_t delta = ovfl - ch.last_ovfl;  // the kernel counter wraps at 2^32
      ch.last_ovfl = ovfl;
      ch.kernel_drops += delta;
      store->count_drops(ch.source, delta);
    }
  }

  void enqueue(Packet&& p) {
    Channel& ch = *channels[p.channel];
    ch.received++;
    pushed++;
    if (auto dropped = queue.push(std::move(p))) {
      Channel& victim = *channels[dropped->channel];
      victim.queue_drops++;
      store->count_drops(victim.source, 1);
      finished++;
    }
  }

  // Reads every datagram waiting on a UDP socket.
  void drain_udp(std::size_t index) {
    Channel& ch = *channels[index];
    std::array<std::uint8_t, 65536> buf;
    alignas(cmsghdr) std::array<char, 256> control;
    for (int n = 0; n < 256; ++n) {
      sockaddr_storage from{};
      iovec iov{buf.data(), buf.size()};
      msghdr msg{};
      msg.msg_name = &from;
      msg.msg_namelen = sizeof from;
      msg.msg_iov = &iov;
      msg.msg_iovlen = 1;
      msg.msg_control = control.data();
      msg.msg_controllen = control.size();
      const ssize_t got = ::recvmsg(ch.fd.fd, &msg, MSG_DONTWAIT);
      if (got < 0) return;  // EAGAIN: drained
      Packet p;
      p.channel = index;
      p.receive_time = Clock::now();
      p.wall_time_us = wall_now_us();
      p.bytes.assign(buf.begin(), buf.begin() + got);
      p.dst_port = ch.port;
      for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
        if (take_socket_cmsg(ch, c, p)) continue;
        if (c->cmsg_level == IPPROTO_IP && c->cmsg_type == IP_PKTINFO) {
          in_pktinfo pi{};
          std::memcpy(&pi, CMSG_DATA(c), sizeof pi);
          std::memcpy(p.dst_addr.data(), &pi.ipi_addr, 4);
        } else if (c->cmsg_level == IPPROTO_IPV6 && c->cmsg_type == IPV6_PKTINFO) {
          in6_pktinfo pi{};
          std::memcpy(&pi, CMSG_DATA(c), sizeof pi);
          std::memcpy(p.dst_addr.data(), &pi.ipi6_addr, 16);
          p.ipv6 = true;
        }
      }
      if (from.ss_family == AF_INET6) {
        const auto* sa = reinterpret_cast<const sockaddr_in6*>(&from);
        p.src_port = ntohs(sa->sin6_port);
        if (IN6_IS_ADDR_V4MAPPED(&sa->sin6_addr)) {
          p.ipv6 = false;
          std::memcpy(p.src_addr.data(), &sa->sin6_addr.s6_addr[12], 4);
          in6_addr dst{};
          std::memcpy(&dst, p.dst_addr.data(), sizeof dst);
          if (IN6_IS_ADDR_V4MAPPED(&dst)) std::memmove(p.dst_addr.data(), p.dst_addr.data() + 12, 4);
        } else {
          p.ipv6 = true;
          std::memcpy(p.src_addr.data(), &sa->sin6_addr, 16);
        }
      } else {
        const auto* sa = reinterpret_cast<const sockaddr_in*>(&from);
        p.src_port = ntohs(sa->sin_port);
        p.ipv6 = false;
        std::memcpy(p.src_addr.data(), &sa->sin_addr, 4);
      }
      enqueue(std::move(p));
    }
  }

  // The socket-level ancillary data every channel asks for: kernel drop
  // counter (SO_RXQ_OVFL) and receive timestamp (SO_TIMESTAMP). False when
  // the message is something else, for the caller to handle.
  bool take_socket_cmsg(Channel& ch, cmsghdr* c, Packet& p) {
    if (c->cmsg_level != SOL_SOCKET) return false;
    if (c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t ovfl = 0;
      std::memcpy(&ovfl, CMSG_DATA(c), sizeof ovfl);
      note_kernel_drops(ch, ovfl);
      return true;
    }
    if (c->cmsg_type == SO_TIMESTAMP) {
      timeval tv{};
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      p.wall_time_us = static_cast<std::int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
      return true;
    }
    return false;
  }

  void drain_can(std::size_t index) {
    Channel& ch = *channels[index];
    alignas(cmsghdr) std::array<char, 128> control;
    for (int n = 0; n < 256; ++n) {
      can_frame cf{};
      iovec iov{&cf, sizeof cf};
      msghdr msg{};
      msg.msg_iov = &iov;
      msg.msg_iovlen = 1;
      msg.msg_control = control.data();
      msg.msg_controllen = control.size();
      const ssize_t got = ::recvmsg(ch.fd.fd, &msg, MSG_DONTWAIT);
      if (got < 0) return;
      if (static_cast<std::size_t>(got) != sizeof cf) continue;  // CAN FD frame on a classic socket
      Packet p;
      p.channel = index;
      p.is_can = true;
      p.receive_time = Clock::now();
      p.wall_time_us = wall_now_us();
      for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
        take_socket_cmsg(ch, c, p);
      }
      if (cf.can_id & CAN_ERR_FLAG) continue;  // error frames are not data
      p.frame.extended = (cf.can_id & CAN_EFF_FLAG) != 0;
      p.frame.remote = (cf.can_id & CAN_RTR_FLAG) != 0;
      p.frame.id = cf.can_id & (p.frame.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
      p.frame.dlc = cf.can_dlc > 8 ? 8 : cf.can_dlc;
      std::memcpy(p.frame.data.data(), cf.data, 8);
      enqueue(std::move(p));
    }
  }

  // The subscription (frequency 0: its cancellation), from the channel's own
  // socket so that the replies come back to it.
  void send_requests(Channel& ch, std::int32_t frequency_hz) {
    for (const auto& r : xplane_rref_subscription(frequency_hz)) {
      const ssize_t n = ::sendto(ch.fd.fd, r.data(), r.size(), 0, reinterpret_cast<const sockaddr*>(ch.peer.data()),
                                 static_cast<socklen_t>(ch.peer.size()));
      if (n == static_cast<ssize_t>(r.size())) ch.requests_sent++;
      else ch.send_errors++;
    }
  }

  void send_due_requests() {
    const TimePoint now = Clock::now();
    const auto every = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config.resubscribe_s));
    for (const auto& ch : channels) {
      if (ch->peer.empty() || now < ch->next_request) continue;
      send_requests(*ch, kXPlaneRrefRateHz);
      ch->next_request = now + every;
    }
  }

  void rx_loop() {
    std::vector<pollfd> fds;
    for (const auto& ch : channels) fds.push_back(pollfd{ch->fd.fd, POLLIN, 0});
    fds.push_back(pollfd{wake.fd, POLLIN, 0});
    // Wake at least as often as a subscription falls due.
    const int poll_ms = std::clamp(static_cast<int>(config.resubscribe_s * 1000.0), 1, 200);
    while (!stopping.load()) {
      send_due_requests();
      const int r = ::poll(fds.data(), fds.size(), poll_ms);
      if (r < 0 && errno != EINTR) break;
      if (fds.back().revents & POLLIN) break;
      for (std::size_t i = 0; i + 1 < fds.size(); ++i) {
        if (!(fds[i].revents & POLLIN)) continue;
        if (channels[i]->is_can) drain_can(i);
        else drain_udp(i);
      }
    }
    queue.close();
  }

  void decode_loop() {
    while (true) {
      auto p = queue.pop(std::chrono::milliseconds(100));
      if (!p) {
        if (queue.closed() && queue.size() == 0) return;
        continue;
      }
      Channel& ch = *channels[p->channel];
      if (config.tap) config.tap(*p);
      if (config.decode) {
        if (p->is_can) ch.ingest->can_frame(p->frame, p->receive_time);
        else ch.ingest->datagram(p->bytes, p->receive_time);
      }
      ch.decoded++;
      finished++;
    }
  }
};

Datalink::Datalink(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Datalink::~Datalink() { stop(); }

Result<std::unique_ptr<Datalink>> Datalink::start(DatalinkConfig config, StateStore& store) {
  auto impl = std::make_unique<Impl>(config.queue_capacity == 0 ? 1 : config.queue_capacity);
  impl->store = &store;
  for (const UdpEndpoint& ep : config.udp) {
    if (is_can(ep.protocol)) return make_error(ErrorCode::kConfig, std::string("udp: ") + to_string(ep.protocol) + " is a CAN protocol");
    auto fd = open_udp(ep, config.socket_receive_buffer_bytes, kDisplayPortHint);
    if (!fd) return fd.error();
    auto ch = std::make_unique<Impl::Channel>();
    ch->fd = std::move(fd).value();
    ch->protocol = ep.protocol;
    ch->port = bound_port(ch->fd.fd);
    ch->name = std::string(to_string(ep.protocol)) + ":" + std::to_string(ch->port);
    ch->source = store.add_source({ch->name, ep.priority.value_or(default_priority(ep.protocol)),
                                   default_expected_period_s(ep.protocol), ep.protocol});
    ch->ingest = std::make_unique<Ingest>(store, ep.protocol, ch->source);
    if (ep.subscribe_to) {
      if (ep.protocol != Protocol::kXPlaneRref) {
        return make_error(ErrorCode::kConfig, std::string("udp: ") + to_string(ep.protocol) + " is not subscribed to (only xplane-rref is)");
      }
      auto peer = socket_address(ep.subscribe_to->host, ep.subscribe_to->port, socket_family(ch->fd.fd));
      if (!peer) return make_error(peer.error().code, "udp: " + ch->name + " subscribes at " + peer.error().message);
      ch->peer = std::move(peer).value();
    }
    impl->channels.push_back(std::move(ch));
  }
  for (const CanEndpoint& ep : config.can) {
    if (!is_can(ep.protocol)) return make_error(ErrorCode::kConfig, std::string("can: ") + to_string(ep.protocol) + " is not a CAN protocol");
    auto fd = open_can(ep);
    if (!fd) return fd.error();
    auto ch = std::make_unique<Impl::Channel>();
    ch->fd = std::move(fd).value();
    ch->is_can = true;
    ch->protocol = ep.protocol;
    ch->name = std::string(to_string(ep.protocol)) + ":" + ep.interface;
    ch->source = store.add_source({ch->name, ep.priority.value_or(default_priority(ep.protocol)), 0.0,  // values' own periods
                                   ep.protocol});
    ch->ingest = std::make_unique<Ingest>(store, ep.protocol, ch->source);
    impl->channels.push_back(std::move(ch));
  }
  impl->wake = Fd(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK));
  if (impl->wake.fd < 0) return make_error(ErrorCode::kPlatform, "datalink: eventfd: " + errno_text());
  impl->config = std::move(config);
  Impl* raw = impl.get();
  impl->decode_thread = std::thread([raw] { raw->decode_loop(); });
  impl->rx_thread = std::thread([raw] { raw->rx_loop(); });
  return std::unique_ptr<Datalink>(new Datalink(std::move(impl)));
}

void Datalink::stop() {
  if (!impl_) return;
  std::call_once(impl_->stopped, [this] {
    impl_->stopping = true;
    const std::uint64_t one = 1;
    (void)!::write(impl_->wake.fd, &one, sizeof one);
    if (impl_->rx_thread.joinable()) impl_->rx_thread.join();
    if (impl_->decode_thread.joinable()) impl_->decode_thread.join();
    // A clean shutdown leaves X-Plane sending to no one.
    for (const auto& ch : impl_->channels) {
      if (!ch->peer.empty()) impl_->send_requests(*ch, 0);
    }
  });
}

bool Datalink::wait_until_drained(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (impl_->finished.load() == impl_->pushed.load()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return impl_->finished.load() == impl_->pushed.load();
}

std::vector<std::uint16_t> Datalink::udp_ports() const {
  std::vector<std::uint16_t> ports;
  for (const auto& ch : impl_->channels) {
    if (!ch->is_can) ports.push_back(ch->port);
  }
  return ports;
}

std::vector<ChannelStats> Datalink::stats() const {
  std::vector<ChannelStats> out;
  for (const auto& ch : impl_->channels) {
    out.push_back(ChannelStats{ch->name, ch->received.load(), ch->queue_drops.load(), ch->kernel_drops.load(), ch->decoded.load(),
                               ch->requests_sent.load(), ch->send_errors.load(), ch->source, ch->protocol});
  }
  return out;
}

std::vector<SourceId> Datalink::sources() const {
  std::vector<SourceId> out;
  for (const auto& ch : impl_->channels) out.push_back(ch->source);
  return out;
}

Result<UdpSender> UdpSender::open(const std::string& host, std::uint16_t port, bool broadcast) {
  auto addr = socket_address(host, port, AF_UNSPEC);
  if (!addr) return make_error(addr.error().code, "udp sender: " + addr.error().message);
  const int family = addr->size() == sizeof(sockaddr_in6) ? AF_INET6 : AF_INET;
  const int fd = ::socket(family, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return make_error(ErrorCode::kPlatform, "udp sender: socket: " + errno_text());
  if (broadcast) set_opt(fd, SOL_SOCKET, SO_BROADCAST, 1);
  return UdpSender(fd, std::move(addr).value());
}

UdpSender::UdpSender(UdpSender&& o) noexcept : fd_(o.fd_), addr_(std::move(o.addr_)) { o.fd_ = -1; }
UdpSender& UdpSender::operator=(UdpSender&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    addr_ = std::move(o.addr_);
    o.fd_ = -1;
  }
  return *this;
}
UdpSender::~UdpSender() {
  if (fd_ >= 0) ::close(fd_);
}

Status UdpSender::send(std::span<const std::uint8_t> bytes) {
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(addr_.data()),
                             static_cast<socklen_t>(addr_.size()));
  if (n < 0 || static_cast<std::size_t>(n) != bytes.size()) return make_error(ErrorCode::kIo, "udp sender: sendto: " + errno_text());
  return {};
}


Result<UdpSocket> UdpSocket::bind(const std::string& bind_address, std::uint16_t port) {
  UdpEndpoint ep;
  ep.bind_address = bind_address;
  ep.port = port;
  auto fd = open_udp(ep, 0, "");
  if (!fd) return fd.error();
  const int raw = fd->fd;
  fd->fd = -1;
  return UdpSocket(raw);
}

UdpSocket::UdpSocket(UdpSocket&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}
UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<UdpSocket::Datagram> UdpSocket::receive() {
  std::array<std::uint8_t, 65536> buf;
  sockaddr_storage from{};
  socklen_t len = sizeof from;
  const ssize_t got = ::recvfrom(fd_, buf.data(), buf.size(), MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &len);
  if (got < 0) return std::nullopt;  // EAGAIN: nothing waiting (an ICMP error for an earlier send is dropped too)
  Datagram d;
  d.bytes.assign(buf.begin(), buf.begin() + got);
  char text[INET6_ADDRSTRLEN] = {};
  if (from.ss_family == AF_INET6) {
    const auto* sa = reinterpret_cast<const sockaddr_in6*>(&from);
    d.from.port = ntohs(sa->sin6_port);
    if (IN6_IS_ADDR_V4MAPPED(&sa->sin6_addr)) ::inet_ntop(AF_INET, &sa->sin6_addr.s6_addr[12], text, sizeof text);
    else ::inet_ntop(AF_INET6, &sa->sin6_addr, text, sizeof text);
  } else {
    const auto* sa = reinterpret_cast<const sockaddr_in*>(&from);
    d.from.port = ntohs(sa->sin_port);
    ::inet_ntop(AF_INET, &sa->sin_addr, text, sizeof text);
  }
  d.from.host = text;
  return d;
}

Status UdpSocket::send_to(const UdpPeer& to, std::span<const std::uint8_t> bytes) {
  auto addr = socket_address(to.host, to.port, socket_family(fd_));
  if (!addr) return make_error(addr.error().code, "udp: send to " + addr.error().message);
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(addr->data()),
                             static_cast<socklen_t>(addr->size()));
  if (n < 0 || static_cast<std::size_t>(n) != bytes.size()) {
    return make_error(ErrorCode::kIo, "udp: sendto " + to.host + ":" + std::to_string(to.port) + ": " + errno_text());
  }
  return {};
}

std::uint16_t UdpSocket::port() const { return bound_port(fd_); }


Result<CanSender> CanSender::open(const std::string& interface) {
  CanEndpoint ep;
  ep.interface = interface;
  auto fd = open_can(ep);
  if (!fd) return fd.error();
  const int raw = fd->fd;
  fd->fd = -1;
  return CanSender(raw);
}

CanSender::CanSender(CanSender&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
CanSender& CanSender::operator=(CanSender&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}
CanSender::~CanSender() {
  if (fd_ >= 0) ::close(fd_);
}

Status CanSender::send(const CanFrame& frame) {
  ::can_frame f{};
  f.can_id = frame.extended ? (frame.id & CAN_EFF_MASK) | CAN_EFF_FLAG : frame.id & CAN_SFF_MASK;
  if (frame.remote) f.can_id |= CAN_RTR_FLAG;
  f.len = std::min<std::uint8_t>(frame.dlc, 8);
  std::memcpy(f.data, frame.data.data(), 8);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const ssize_t n = ::write(fd_, &f, sizeof f);
    if (n == static_cast<ssize_t>(sizeof f)) return {};
    if (n < 0 && errno != EAGAIN && errno != ENOBUFS) break;
    ::pollfd p{fd_, POLLOUT, 0};
    ::poll(&p, 1, 1);  // the interface queue is full: wait for room
  }
  return make_error(ErrorCode::kIo, "can sender: write: " + errno_text());
}

}  // namespace svs::datalink
