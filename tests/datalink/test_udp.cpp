// UDP end to end on loopback: real sockets, the datalink's own threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "svs/datalink/gdl90.h"
#include "svs/datalink/transport.h"
#include "svs/datalink/xplane.h"

using namespace svs;
using namespace svs::datalink;
using namespace std::chrono_literals;

namespace {

std::vector<std::uint8_t> xplane_attitude(float pitch, float roll, float heading) {
  const XPlaneRecord r[] = {{17, {pitch, roll, heading, -999.0f, -999.0f, -999.0f, -999.0f, -999.0f}}};
  return xplane_encode(r);
}

std::unique_ptr<Datalink> start_or_fail(DatalinkConfig cfg, StateStore& store) {
  auto dl = Datalink::start(std::move(cfg), store);
  EXPECT_TRUE(dl.ok()) << (dl ? "" : dl.error().message);
  return dl ? std::move(dl).value() : nullptr;
}

}  // namespace

TEST(Udp, DeliversGdl90AndXPlaneOnTwoPortsAtOnce) {
  StateStore store;
  DatalinkConfig cfg;
  cfg.udp = {{Protocol::kGdl90, 0, "127.0.0.1", {}, {}}, {Protocol::kXPlane, 0, "127.0.0.1", {}, {}}};
  auto dl = start_or_fail(cfg, store);
  ASSERT_TRUE(dl);
  const auto ports = dl->udp_ports();
  ASSERT_EQ(ports.size(), 2u);
  auto gdl = UdpSender::open("127.0.0.1", ports[0]);
  auto xp = UdpSender::open("127.0.0.1", ports[1]);
  ASSERT_TRUE(gdl.ok() && xp.ok());
  Gdl90Traffic own;
  own.ownship = true;
  own.lat_deg = 47.5;
  own.lon_deg = 8.5;
  own.nic = 9;
  own.pressure_altitude_ft = 4500;
  ASSERT_TRUE(gdl->send(gdl90_frame(gdl90_encode_traffic(own))).ok());
  ASSERT_TRUE(xp->send(xplane_attitude(3.0f, -7.0f, 181.0f)).ok());
  ASSERT_TRUE(dl->wait_until_drained(2s));
  std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(dl->wait_until_drained(2s));
  const auto s = store.snapshot(Clock::now());
  EXPECT_NEAR(s.position.value.lat_deg, 47.5, 1e-4);
  EXPECT_DOUBLE_EQ(s.attitude.value.roll_deg, -7.0);
  EXPECT_EQ(s.sources[dl->sources()[0]].name, "gdl90:" + std::to_string(ports[0]));
  EXPECT_EQ(s.sources[dl->sources()[1]].counters.messages, 1u);
  EXPECT_EQ(s[ValueId::kRoll].source, dl->sources()[1]);
}

TEST(Udp, ReceivesIpv6AndIpv4OnADualStackSocket) {
  StateStore store;
  DatalinkConfig cfg;
  cfg.udp = {{Protocol::kXPlane, 0, "::", {}, {}}};
  auto dl = start_or_fail(cfg, store);
  ASSERT_TRUE(dl);
  const std::uint16_t port = dl->udp_ports()[0];
  std::vector<Packet> seen;
  auto v6 = UdpSender::open("::1", port);
  auto v4 = UdpSender::open("127.0.0.1", port);
  ASSERT_TRUE(v6.ok() && v4.ok());
  ASSERT_TRUE(v6->send(xplane_attitude(1, 2, 3)).ok());
  std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(v4->send(xplane_attitude(4, 5, 6)).ok());
  std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(dl->wait_until_drained(2s));
  const auto st = dl->stats();
  EXPECT_EQ(st[0].decoded, 2u);
  EXPECT_DOUBLE_EQ(store.snapshot(Clock::now()).attitude.value.pitch_deg, 4.0);
}

TEST(Udp, TapSeesAddressesAndKernelTimestamps) {
  StateStore store;
  std::mutex m;
  std::vector<Packet> seen;
  DatalinkConfig cfg;
  cfg.udp = {{Protocol::kGdl90, 0, "127.0.0.1", {}, {}}};
  cfg.tap = [&](const Packet& p) { std::lock_guard lock(m); seen.push_back(p); };
  auto dl = start_or_fail(cfg, store);
  ASSERT_TRUE(dl);
  auto tx = UdpSender::open("127.0.0.1", dl->udp_ports()[0]);
  ASSERT_TRUE(tx->send(gdl90_frame(gdl90_encode_heartbeat({}))).ok());
  std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(dl->wait_until_drained(2s));
  dl->stop();
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_FALSE(seen[0].ipv6);
  EXPECT_EQ(seen[0].src_addr[0], 127);
  EXPECT_EQ(seen[0].dst_addr[0], 127);
  EXPECT_EQ(seen[0].dst_port, dl->udp_ports()[0]);
  EXPECT_GT(seen[0].wall_time_us, 1600000000LL * 1000000);
}

TEST(Udp, RejectsBadBindAddressAndCanProtocolOnUdp) {
  StateStore store;
  DatalinkConfig bad;
  bad.udp = {{Protocol::kGdl90, 0, "not-an-address", {}, {}}};
  EXPECT_FALSE(Datalink::start(bad, store).ok());
  DatalinkConfig can_on_udp;
  can_on_udp.udp = {{Protocol::kCanFix, 0, "127.0.0.1", {}, {}}};
  EXPECT_FALSE(Datalink::start(can_on_udp, store).ok());
}

// Nominal: an X-Plane DATA feed at 100 Hz (its fastest useful setting). The
// flood sends 10x that — 1000 datagrams/s for 3 s — while the "frame" samples
// the store every millisecond. Every datagram must be accounted for
// (decoded, or dropped and counted) and the state must stay current.
TEST(Udp, FloodAtTenTimesNominalRateDropsNothingSilentlyAndStaysCurrent) {
  StateStore store;
  DatalinkConfig cfg;
  cfg.udp = {{Protocol::kXPlane, 0, "127.0.0.1", {}, {}}};
  auto dl = start_or_fail(cfg, store);
  ASSERT_TRUE(dl);
  auto tx = UdpSender::open("127.0.0.1", dl->udp_ports()[0]);
  ASSERT_TRUE(tx.ok());

  std::atomic<bool> sampling{true};
  std::vector<double> ages;
  std::thread frame([&] {
    while (sampling.load()) {
      const auto s = store.snapshot(Clock::now());
      if (s[ValueId::kPitch].quality != Quality::kNeverReceived) ages.push_back(s[ValueId::kPitch].age_s);
      std::this_thread::sleep_for(1ms);
    }
  });
  constexpr int kRate = 1000, kSeconds = 3;
  const auto t0 = Clock::now();
  std::uint64_t sent = 0;
  for (int i = 0; i < kRate * kSeconds; ++i) {
    std::this_thread::sleep_until(t0 + std::chrono::microseconds(i * 1000000LL / kRate));
    if (tx->send(xplane_attitude(static_cast<float>(i % 90), 0.0f, 0.0f)).ok()) ++sent;
  }
  const int last = kRate * kSeconds - 1;
  std::this_thread::sleep_for(2ms);
  sampling = false;  // the flood is over; what follows is bookkeeping
  frame.join();
  // Kernel drops are reported with the next datagram: send a short fence after a pause.
  std::this_thread::sleep_for(50ms);
  for (int i = 0; i < 3; ++i) {
    if (tx->send(xplane_attitude(static_cast<float>(last % 90), 0.0f, 0.0f)).ok()) ++sent;
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_TRUE(dl->wait_until_drained(5s));
  const auto st = dl->stats()[0];
  const auto snap = store.snapshot(Clock::now());
  const auto& c = snap.sources[dl->sources()[0]].counters;
  std::sort(ages.begin(), ages.end());
  const double p99 = ages.empty() ? 0.0 : ages[ages.size() * 99 / 100];
  std::printf("flood: sent %llu, received %llu, decoded %llu, queue drops %llu, kernel drops %llu, "
              "state age p99 %.2f ms over %zu samples\n",
              static_cast<unsigned long long>(sent), static_cast<unsigned long long>(st.received),
              static_cast<unsigned long long>(st.decoded), static_cast<unsigned long long>(st.queue_drops),
              static_cast<unsigned long long>(st.kernel_drops), p99 * 1000.0, ages.size());
  RecordProperty("sent", static_cast<int>(sent));
  RecordProperty("decoded", static_cast<int>(st.decoded));
  RecordProperty("dropped", static_cast<int>(st.queue_drops + st.kernel_drops));
  RecordProperty("age_p99_us", static_cast<int>(p99 * 1e6));
  EXPECT_EQ(sent, st.decoded + st.queue_drops + st.kernel_drops);  // nothing lost silently
  EXPECT_EQ(c.drops, st.queue_drops + st.kernel_drops);            // and the store knows
  EXPECT_EQ(c.messages, st.decoded);
  EXPECT_DOUBLE_EQ(snap[ValueId::kPitch].value, static_cast<double>(last % 90));  // current
  // 1 ms message period; on 2 shared cores scheduling adds a few ms. Bound: one 30 Hz frame.
  EXPECT_LT(p99, 1.0 / 30.0);
}

// Overload beyond what the decoder can take: a tiny queue and an unpaced burst.
// Losses happen, and every one is counted.
TEST(Udp, OverloadWithTinyQueueCountsEveryDrop) {
  StateStore store;
  DatalinkConfig cfg;
  cfg.udp = {{Protocol::kGdl90, 0, "127.0.0.1", {}, {}}};
  cfg.queue_capacity = 4;
  cfg.socket_receive_buffer_bytes = 4096;
  auto dl = start_or_fail(cfg, store);
  ASSERT_TRUE(dl);
  auto tx = UdpSender::open("127.0.0.1", dl->udp_ports()[0]);
  Gdl90Uplink big;  // 436-byte messages: the uplink is the heaviest GDL90 traffic
  const auto dgram = gdl90_frame(gdl90_encode_uplink(big));
  std::uint64_t sent = 0;
  for (int i = 0; i < 20000; ++i) {
    if (tx->send(dgram).ok()) ++sent;
  }
  std::this_thread::sleep_for(50ms);
  for (int i = 0; i < 3; ++i) {
    if (tx->send(dgram).ok()) ++sent;
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_TRUE(dl->wait_until_drained(10s));
  const auto st = dl->stats()[0];
  std::printf("overload: sent %llu, decoded %llu, queue drops %llu, kernel drops %llu\n",
              static_cast<unsigned long long>(sent), static_cast<unsigned long long>(st.decoded),
              static_cast<unsigned long long>(st.queue_drops), static_cast<unsigned long long>(st.kernel_drops));
  EXPECT_EQ(sent, st.decoded + st.queue_drops + st.kernel_drops);
  EXPECT_EQ(store.snapshot(Clock::now()).sources[dl->sources()[0]].counters.drops, st.queue_drops + st.kernel_drops);
}
