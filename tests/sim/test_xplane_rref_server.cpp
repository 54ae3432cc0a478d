// The simulator acting as X-Plane for RREF subscriptions: subscriptions kept
// per client and index, answered at each requested rate, cancelled with
// frequency 0; bad requests counted; failed sensors left out; and end to end
// over loopback: the display's own RREF client (datalink::Datalink with an
// xplane-rref endpoint) subscribes to the server `svs sim --rref` runs, and
// its StateStore holds the simulated flight's truth.
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <thread>

#include <gtest/gtest.h>

#include "svs/core/units.h"
#include "svs/datalink/state_store.h"
#include "svs/datalink/transport.h"
#include "svs/datalink/xplane_rref.h"
#include "svs/sim/scenario.h"
#include "svs/sim/simulator.h"
#include "svs/sim/xplane_rref_server.h"

namespace svs::sim {
namespace {

using datalink::UdpPeer;
using datalink::ValueId;
using datalink::XPlaneRrefRequest;
using namespace std::chrono_literals;

std::unique_ptr<Simulator> default_simulator(const std::string& failures = "") {
  auto sc = parse_scenario(std::string(default_scenario_toml()) + failures, {}, "rref.toml");
  EXPECT_TRUE(sc) << sc.error().message;
  auto sim = Simulator::create(*sc);
  EXPECT_TRUE(sim) << sim.error().message;
  return std::move(*sim);
}

const UdpPeer kDisplay{"127.0.0.1", 49010};
const UdpPeer kOtherDisplay{"192.0.2.7", 49010};

void subscribe(XPlaneRrefServer& server, const UdpPeer& from, std::int32_t hz, std::int32_t index, std::string_view path,
               double now_s) {
  const auto bytes = datalink::xplane_rref_request({hz, index, path});
  ASSERT_TRUE(server.request(bytes, from, now_s).ok());
}

// Every (index, value) pair of the replies, per client, decoded by our own reading of the layout.
std::map<std::int32_t, std::vector<float>> pairs_of(const std::vector<RrefReply>& replies, const UdpPeer& to) {
  std::map<std::int32_t, std::vector<float>> out;
  for (const RrefReply& r : replies) {
    if (r.to.host != to.host || r.to.port != to.port) continue;
    EXPECT_EQ((r.bytes.size() - 5) % 8, 0u);
    EXPECT_EQ(std::string(r.bytes.begin(), r.bytes.begin() + 4), "RREF");
    for (std::size_t off = 5; off + 8 <= r.bytes.size(); off += 8) {
      std::int32_t index = 0;
      float value = 0;
      std::memcpy(&index, &r.bytes[off], 4);  // little-endian, as this machine
      std::memcpy(&value, &r.bytes[off + 4], 4);
      out[index].push_back(value);
    }
  }
  return out;
}

}  // namespace

TEST(XPlaneRrefServer, AnswersEachSubscriptionAtItsRateUntilFrequencyZeroCancelsIt) {
  auto sim = default_simulator();
  XPlaneRrefServer server;
  subscribe(server, kDisplay, 20, 7, "sim/flightmodel/position/theta", 0.0);
  subscribe(server, kDisplay, 5, 3, "sim/flightmodel/position/latitude", 0.0);
  std::map<std::int32_t, std::vector<float>> got;
  for (int step = 0; step <= 100; ++step) {  // 1 s in 10 ms ticks
    const double t = 0.01 * step;
    sim->advance_to(t);
    for (auto& [index, values] : pairs_of(server.replies_due(t, *sim), kDisplay)) {
      got[index].insert(got[index].end(), values.begin(), values.end());
      const float truth = static_cast<float>(index == 7 ? sim->state().pitch_deg : sim->state().position.lat_deg);
      EXPECT_FLOAT_EQ(values.back(), truth) << "index " << index;
    }
  }
  EXPECT_EQ(got[7].size(), 21u);  // t = 0, 0.05, ... 1.0
  EXPECT_EQ(got[3].size(), 6u);   // t = 0, 0.2, ... 1.0
  EXPECT_EQ(got.size(), 2u);

  subscribe(server, kDisplay, 0, 7, "sim/flightmodel/position/theta", 1.0);
  EXPECT_EQ(server.subscriptions().size(), 1u);
  EXPECT_EQ(server.counters().cancellations, 1u);
  sim->advance_to(1.5);
  const auto after = pairs_of(server.replies_due(1.5, *sim), kDisplay);
  EXPECT_FALSE(after.contains(7));
  EXPECT_TRUE(after.contains(3));
  EXPECT_EQ(server.counters().requests, 3u);
  EXPECT_EQ(server.counters().values, 28u);
}

TEST(XPlaneRrefServer, KeepsClientsApartARepeatKeepsItsScheduleANewRateReplacesIt) {
  auto sim = default_simulator();
  XPlaneRrefServer server;
  subscribe(server, kDisplay, 10, 0, "sim/flightmodel/position/psi", 0.0);
  subscribe(server, kOtherDisplay, 10, 0, "sim/flightmodel/position/phi", 0.0);  // same index, another client
  ASSERT_EQ(server.subscriptions().size(), 2u);
  auto first = server.replies_due(0.0, *sim);
  ASSERT_EQ(first.size(), 2u);  // one datagram per client
  EXPECT_FLOAT_EQ(pairs_of(first, kDisplay)[0].at(0), static_cast<float>(wrap_360(sim->state().heading_deg)));
  EXPECT_FLOAT_EQ(pairs_of(first, kOtherDisplay)[0].at(0), static_cast<float>(sim->state().roll_deg));

  // The display resubscribes every few seconds: the same request keeps the schedule (no extra value).
  subscribe(server, kDisplay, 10, 0, "sim/flightmodel/position/psi", 0.05);
  EXPECT_TRUE(pairs_of(server.replies_due(0.05, *sim), kDisplay).empty());
  EXPECT_EQ(pairs_of(server.replies_due(0.1, *sim), kDisplay)[0].size(), 1u);
  // Another rate or dataref for the index replaces the subscription, due at once.
  subscribe(server, kDisplay, 50, 0, "sim/flightmodel/position/theta", 0.12);
  ASSERT_EQ(server.subscriptions().size(), 2u);
  EXPECT_FLOAT_EQ(pairs_of(server.replies_due(0.12, *sim), kDisplay)[0].at(0), static_cast<float>(sim->state().pitch_deg));
  EXPECT_EQ(pairs_of(server.replies_due(0.14, *sim), kDisplay)[0].size(), 1u);  // 50 Hz now
  // A cancellation from one client leaves the other's subscription alone.
  subscribe(server, kOtherDisplay, 0, 0, "sim/flightmodel/position/phi", 0.2);
  ASSERT_EQ(server.subscriptions().size(), 1u);
  EXPECT_EQ(server.subscriptions()[0].client.host, kDisplay.host);
}

TEST(XPlaneRrefServer, CountsBadRequestsAnswersUnknownDatarefsWithZeroAndWithholdsFailedSensors) {
  auto sim = default_simulator("[[failures]]\nkind = \"attitude\"\nat_s = 1\nduration_s = 1\n");
  XPlaneRrefServer server;
  const std::vector<std::uint8_t> garbage{'R', 'R', 'E', 'F', 0, 1, 2};
  auto bad = server.request(garbage, kDisplay, 0.0);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind, datalink::DecodeError::kBadLength);
  auto negative = server.request(datalink::xplane_rref_request({-5, 1, "sim/flightmodel/position/phi"}), kDisplay, 0.0);
  EXPECT_FALSE(negative.ok());
  EXPECT_EQ(server.counters().bad_requests, 2u);
  EXPECT_EQ(server.counters().bad_by_kind[static_cast<std::size_t>(datalink::DecodeError::kOutOfRange)], 1u);
  EXPECT_TRUE(server.subscriptions().empty());

  subscribe(server, kDisplay, 10, 1, "sim/flightmodel/position/phi", 0.0);
  subscribe(server, kDisplay, 10, 2, "sim/no/such/dataref", 0.0);
  subscribe(server, kDisplay, 10, 3, "sim/flightmodel/position/indicated_airspeed", 0.0);
  EXPECT_EQ(server.counters().unknown_datarefs, 1u);
  auto ok = pairs_of(server.replies_due(0.0, *sim), kDisplay);
  EXPECT_EQ(ok[2].at(0), 0.0f);  // as X-Plane answers a dataref it does not know
  EXPECT_EQ(ok.size(), 3u);
  sim->advance_to(1.5);  // attitude failed: roll left out (it goes stale), airspeed still sent
  auto failed = pairs_of(server.replies_due(1.5, *sim), kDisplay);
  EXPECT_FALSE(failed.contains(1));
  EXPECT_TRUE(failed.contains(3));
  EXPECT_EQ(server.counters().withheld, 1u);
}

TEST(XPlaneRrefServer, TheDisplaysRrefClientDecodesTheSimulatedFlightOverLoopback) {
  auto sim = default_simulator();
  auto socket = datalink::UdpSocket::bind("127.0.0.1", 0);
  ASSERT_TRUE(socket) << socket.error().message;
  XPlaneRrefServer server;
  datalink::StateStore store;
  datalink::DatalinkConfig cfg;
  cfg.udp = {{datalink::Protocol::kXPlaneRref, 0, "127.0.0.1", {}, UdpPeer{"127.0.0.1", socket->port()}}};
  auto link = datalink::Datalink::start(std::move(cfg), store);
  ASSERT_TRUE(link) << link.error().message;
  const std::size_t n = datalink::xplane_rref_datarefs().size();

  // The display's first round of requests, as they arrive.
  const auto until = Clock::now() + 3s;
  while (server.subscriptions().size() < n && Clock::now() < until) {
    server.service(*socket, 0.0, *sim);
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_EQ(server.subscriptions().size(), n);
  EXPECT_EQ(server.counters().unknown_datarefs, 0u);  // the simulator models every dataref the display asks for
  EXPECT_EQ(server.subscriptions()[0].frequency_hz, datalink::kXPlaneRrefRateHz);

  // 20 s of the approach on the server's clock; after each reply, the store against the truth.
  double worst_position_m = 0.0, worst_attitude_deg = 0.0;
  int compared = 0;
  for (int step = 1; step <= 400; ++step) {  // the first values went out as each subscription arrived
    const double t = 0.05 * step;
    sim->advance_to(t);
    const std::uint64_t before = server.counters().replies;
    server.service(*socket, t, *sim);
    ASSERT_GT(server.counters().replies, before) << "every dataref is due at 20 Hz";
    const auto wait_until = Clock::now() + 2s;
    while ((*link)->stats()[0].decoded < server.counters().replies && Clock::now() < wait_until) std::this_thread::sleep_for(100us);
    ASSERT_EQ((*link)->stats()[0].decoded, server.counters().replies);
    const datalink::StateSnapshot s = store.snapshot(Clock::now());
    const AircraftState& truth = sim->state();
    ASSERT_EQ(s.position.quality, datalink::Quality::kValid);
    ASSERT_EQ(s.attitude.quality, datalink::Quality::kValid);
    const double north_m = (s.position.value.lat_deg - truth.position.lat_deg) * 111'320.0;
    const double east_m = (s.position.value.lon_deg - truth.position.lon_deg) * 111'320.0 * std::cos(truth.position.lat_deg * M_PI / 180.0);
    worst_position_m = std::max(worst_position_m, std::hypot(north_m, east_m));
    EXPECT_NEAR(s[ValueId::kAltitudeMsl].value, truth.position.altitude_ft_msl, 0.01);
    worst_attitude_deg = std::max({worst_attitude_deg, std::abs(s.attitude.value.pitch_deg - truth.pitch_deg),
                                   std::abs(s.attitude.value.roll_deg - truth.roll_deg),
                                   std::abs(std::remainder(s[ValueId::kHeading].value - truth.heading_deg, 360.0))});
    EXPECT_NEAR(s[ValueId::kTrueAirspeed].value, truth.tas_kt, 0.01);
    EXPECT_NEAR(s[ValueId::kGroundSpeed].value, truth.ground_speed_kt, 0.01);
    EXPECT_NEAR(s[ValueId::kVerticalSpeed].value, truth.vs_fpm, 0.01);
    EXPECT_NEAR(s[ValueId::kBaroSetting].value, truth.baro_hpa, 0.01);
    ++compared;
  }
  EXPECT_EQ(compared, 400);
  EXPECT_LT(worst_position_m, 1.0) << "float32 latitude/longitude: about 1 m at most (docs/protocols/xplane.md)";
  EXPECT_LT(worst_attitude_deg, 1e-4);
  const datalink::StateSnapshot snap = store.snapshot(Clock::now());  // kept: src refers into it
  const auto& src = snap.sources[(*link)->sources()[0]].counters;
  EXPECT_EQ(src.decode_errors, 0u);
  EXPECT_EQ(src.messages, server.counters().replies);

  // A clean stop of the display cancels every subscription.
  (*link)->stop();
  const auto drain_until = Clock::now() + 2s;
  while (!server.subscriptions().empty() && Clock::now() < drain_until) {
    server.service(*socket, 20.0, *sim);
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_TRUE(server.subscriptions().empty());
  EXPECT_EQ(server.counters().cancellations, n);
  EXPECT_EQ(server.counters().bad_requests, 0u);
  EXPECT_EQ(server.counters().send_errors, 0u);
}

}  // namespace svs::sim
