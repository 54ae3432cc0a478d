// X-Plane RREF dataref subscription: the request and reply layouts byte for
// byte (X-Plane 11/12: "RREF\0" + int32 frequency + int32 index + char[400];
// "RREF" + one byte + n x (int32 index, float32 value), little-endian), the
// reply through the real Ingest and StateStore with per-field validity, and
// the subscription over real loopback sockets: the Datalink asks, a socket
// standing in for X-Plane answers what was asked for, the state decodes.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "svs/datalink/ingest.h"
#include "svs/datalink/snapshot_json.h"
#include "svs/datalink/transport.h"
#include "svs/datalink/xplane_rref.h"

using namespace svs;
using namespace svs::datalink;
using namespace std::chrono_literals;

namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

void put_le(std::vector<std::uint8_t>& o, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) o.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// A reply as X-Plane 11 sends it, built from the layout, not from our encoder.
std::vector<std::uint8_t> reply(const std::vector<std::pair<std::int32_t, float>>& pairs) {
  std::vector<std::uint8_t> o{'R', 'R', 'E', 'F', ','};
  for (const auto& [index, value] : pairs) {
    put_le(o, static_cast<std::uint32_t>(index));
    put_le(o, std::bit_cast<std::uint32_t>(value));
  }
  return o;
}

std::int32_t index_of_path(std::string_view path) {
  const auto refs = xplane_rref_datarefs();
  for (std::size_t i = 0; i < refs.size(); ++i) {
    if (refs[i].path == path) return static_cast<std::int32_t>(i);
  }
  ADD_FAILURE() << path << " is not subscribed";
  return -1;
}

// A state in X-Plane's own units (deg, m, m/s, kt, fpm, inHg), by dataref.
const std::map<std::string_view, float> kXPlaneState = {
    {"sim/flightmodel/position/latitude", 22.1f},
    {"sim/flightmodel/position/longitude", -159.6f},
    {"sim/flightmodel/position/elevation", 1828.8f},  // 6000 ft
    {"sim/flightmodel/position/y_agl", 457.2f},       // 1500 ft
    {"sim/flightmodel/position/psi", 91.0f},
    {"sim/flightmodel/position/theta", 2.5f},
    {"sim/flightmodel/position/phi", -10.0f},
    {"sim/flightmodel/position/indicated_airspeed", 110.0f},
    {"sim/flightmodel/position/true_airspeed", 61.733f},  // 120 kt
    {"sim/flightmodel/position/vh_ind_fpm", -500.0f},
    {"sim/flightmodel/position/groundspeed", 64.3055f},   // 125 kt
    {"sim/flightmodel/position/hpath", 93.0f},
    {"sim/flightmodel/position/alpha", 4.0f},
    {"sim/flightmodel/position/beta", 0.5f},
    {"sim/cockpit2/gauges/actuators/barometer_setting_in_hg_pilot", 29.92f},  // 1013.2 hPa
};

std::vector<std::pair<std::int32_t, float>> full_reply_pairs() {
  std::vector<std::pair<std::int32_t, float>> pairs;
  for (const auto& [path, value] : kXPlaneState) pairs.emplace_back(index_of_path(path), value);
  return pairs;
}

std::uint64_t errors_of(const StateSnapshot& s, SourceId id, DecodeError kind) {
  return s.sources[id].counters.errors_by_kind[static_cast<std::size_t>(kind)];
}

}  // namespace

TEST(XPlaneRref, RequestIsTheDocumented413ByteLayout) {
  const auto bytes = xplane_rref_request({20, 3, "sim/flightmodel/position/y_agl"});
  ASSERT_EQ(bytes.size(), 413u);
  const std::uint8_t head[] = {'R', 'R', 'E', 'F', 0, 20, 0, 0, 0, 3, 0, 0, 0};
  EXPECT_TRUE(std::equal(std::begin(head), std::end(head), bytes.begin()));
  const std::string path = "sim/flightmodel/position/y_agl";
  EXPECT_EQ(std::string(bytes.begin() + 13, bytes.begin() + 13 + static_cast<long>(path.size())), path);
  EXPECT_TRUE(std::all_of(bytes.begin() + 13 + static_cast<long>(path.size()), bytes.end(), [](std::uint8_t b) { return b == 0; }));

  auto back = xplane_rref_request_decode(bytes);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->frequency_hz, 20);
  EXPECT_EQ(back->index, 3);
  EXPECT_EQ(back->path, path);
}

TEST(XPlaneRref, RequestDecoderRejectsWrongSizeMagicUnterminatedPathAndNegativeRate) {
  auto ok = xplane_rref_request({20, 0, "sim/flightmodel/position/psi"});
  EXPECT_EQ(xplane_rref_request_decode(std::span(ok).first(412)).error().kind, DecodeError::kBadLength);
  auto magic = ok;
  magic[0] = 'D';
  EXPECT_EQ(xplane_rref_request_decode(magic).error().kind, DecodeError::kBadMagic);
  auto unterminated = ok;
  std::fill(unterminated.begin() + 13, unterminated.end(), 'x');
  EXPECT_EQ(xplane_rref_request_decode(unterminated).error().kind, DecodeError::kBadText);
  EXPECT_EQ(xplane_rref_request_decode(xplane_rref_request({-1, 0, "sim/x"})).error().kind, DecodeError::kOutOfRange);
}

TEST(XPlaneRref, SubscriptionAsksForEveryDatarefByItsTableIndexAndCancelsWithZero) {
  const auto refs = xplane_rref_datarefs();
  ASSERT_EQ(refs.size(), kXPlaneState.size());  // every dataref the display reads has a value in the test state
  const auto on = xplane_rref_subscription(kXPlaneRrefRateHz);
  const auto off = xplane_rref_subscription(0);
  ASSERT_EQ(on.size(), refs.size());
  ASSERT_EQ(off.size(), refs.size());
  for (std::size_t i = 0; i < refs.size(); ++i) {
    auto r = xplane_rref_request_decode(on[i]);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->index, static_cast<std::int32_t>(i));
    EXPECT_EQ(r->frequency_hz, kXPlaneRrefRateHz);
    EXPECT_EQ(r->path, refs[i].path);
    EXPECT_TRUE(kXPlaneState.contains(r->path)) << r->path;
    EXPECT_EQ(xplane_rref_request_decode(off[i])->frequency_hz, 0);
  }
}

TEST(XPlaneRref, ReplyDecodesIntoOurUnitsAndEncodesToTheSameBytes) {
  const std::int32_t elev = index_of_path("sim/flightmodel/position/elevation");
  const std::int32_t gs = index_of_path("sim/flightmodel/position/groundspeed");
  const std::int32_t baro = index_of_path("sim/cockpit2/gauges/actuators/barometer_setting_in_hg_pilot");
  const auto bytes = reply({{elev, 1828.8f}, {gs, 64.3055f}, {baro, 29.92f}});
  auto x = xplane_rref_decode(bytes);
  ASSERT_TRUE(x.ok());
  EXPECT_EQ(x->pairs, 3u);
  EXPECT_EQ(x->unknown_indices, 0u);
  EXPECT_NEAR(*x->values[index_of(ValueId::kAltitudeMsl)], 6000.0, 0.01);
  EXPECT_NEAR(*x->values[index_of(ValueId::kGroundSpeed)], 125.0, 0.01);
  EXPECT_NEAR(*x->values[index_of(ValueId::kBaroSetting)], 1013.2, 0.1);
  EXPECT_FALSE(x->values[index_of(ValueId::kLatitude)].has_value());  // not in this datagram

  const XPlaneRrefValue v[] = {{elev, 1828.8f}, {gs, 64.3055f}, {baro, 29.92f}};
  EXPECT_EQ(xplane_rref_encode(v), bytes);
  auto zero_byte = bytes;
  zero_byte[4] = 0;  // X-Plane 12 may send '\0' where 11 sends ','
  EXPECT_TRUE(xplane_rref_decode(zero_byte).ok());
}

TEST(XPlaneRref, ReplyDecoderRejectsStructureOnly) {
  const std::vector<std::uint8_t> header_only{'R', 'R', 'E', 'F', ','};
  EXPECT_EQ(xplane_rref_decode(std::span(header_only).first(4)).error().kind, DecodeError::kTooShort);
  EXPECT_EQ(xplane_rref_decode(header_only).error().kind, DecodeError::kTooShort);
  auto bytes = reply({{0, 22.1f}});
  EXPECT_EQ(xplane_rref_decode(std::span(bytes).first(12)).error().kind, DecodeError::kBadLength);
  bytes[0] = 'D';
  EXPECT_EQ(xplane_rref_decode(bytes).error().kind, DecodeError::kBadMagic);
}

TEST(XPlaneRref, IngestPublishesEveryValueInOurUnits) {
  StateStore store;
  const SourceId src = store.add_source({"xplane-rref", 20, 0.05, Protocol::kXPlaneRref});
  Ingest in(store, Protocol::kXPlaneRref, src);
  const TimePoint t = Clock::now();
  in.datagram(reply(full_reply_pairs()), t);
  const auto s = store.snapshot(t);
  EXPECT_NEAR(s[ValueId::kLatitude].value, 22.1, 1e-5);
  EXPECT_NEAR(s[ValueId::kLongitude].value, -159.6, 1e-5);
  EXPECT_NEAR(s[ValueId::kAltitudeMsl].value, 6000.0, 0.01);
  EXPECT_NEAR(s[ValueId::kRadioHeight].value, 1500.0, 0.01);
  EXPECT_NEAR(s[ValueId::kHeading].value, 91.0, 1e-5);
  EXPECT_NEAR(s[ValueId::kPitch].value, 2.5, 1e-5);
  EXPECT_NEAR(s[ValueId::kRoll].value, -10.0, 1e-5);
  EXPECT_NEAR(s[ValueId::kIndicatedAirspeed].value, 110.0, 1e-4);
  EXPECT_NEAR(s[ValueId::kTrueAirspeed].value, 120.0, 0.01);
  EXPECT_NEAR(s[ValueId::kVerticalSpeed].value, -500.0, 1e-4);
  EXPECT_NEAR(s[ValueId::kGroundSpeed].value, 125.0, 0.01);
  EXPECT_NEAR(s[ValueId::kTrack].value, 93.0, 1e-5);
  EXPECT_NEAR(s[ValueId::kAngleOfAttack].value, 4.0, 1e-5);
  EXPECT_NEAR(s[ValueId::kSideslip].value, 0.5, 1e-5);
  EXPECT_NEAR(s[ValueId::kBaroSetting].value, 1013.2, 0.1);
  for (std::size_t i = 0; i < kValueCount; ++i) {
    const ValueId id = value_at(i);
    const bool sent = id != ValueId::kPressureAltitude && id != ValueId::kHeightEllipsoid;
    EXPECT_EQ(s[id].quality, sent ? Quality::kValid : Quality::kNeverReceived) << value_info(id).name;
  }
  EXPECT_EQ(s.sources[src].counters.messages, 1u);
  EXPECT_EQ(s.sources[src].counters.decode_errors, 0u);
}

TEST(XPlaneRref, OneNanOrOutOfRangeValueInvalidatesOnlyItself) {
  StateStore store;
  const SourceId src = store.add_source({"xplane-rref", 20, 0.05, Protocol::kXPlaneRref});
  Ingest in(store, Protocol::kXPlaneRref, src);
  auto pairs = full_reply_pairs();
  for (auto& [index, value] : pairs) {
    const auto path = xplane_rref_datarefs()[static_cast<std::size_t>(index)].path;
    if (path == "sim/flightmodel/position/theta") value = kNan;
    if (path == "sim/flightmodel/position/psi") value = 720.0f;
    if (path == "sim/flightmodel/position/y_agl") value = 6000.0f;  // 19,685 ft: above the radio altimeter's range
  }
  const TimePoint t = Clock::now();
  in.datagram(reply(pairs), t);
  const auto s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kPitch].quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kPitch].value, 0.0);  // the store never holds a NaN
  EXPECT_EQ(s[ValueId::kHeading].quality, Quality::kInvalid);
  EXPECT_EQ(s[ValueId::kRadioHeight].quality, Quality::kInvalid);  // no computed data, not an error
  EXPECT_EQ(s[ValueId::kRoll].quality, Quality::kValid);
  EXPECT_EQ(s.position.quality, Quality::kValid);
  EXPECT_EQ(s.sources[src].counters.range_errors, 2u);  // pitch and heading
  EXPECT_EQ(errors_of(s, src, DecodeError::kNonFinite), 1u);
  EXPECT_EQ(errors_of(s, src, DecodeError::kOutOfRange), 1u);
  EXPECT_EQ(s.sources[src].counters.messages, 1u);
}

TEST(XPlaneRref, UnknownIndicesAreCountedAndTheRestPublished) {
  StateStore store;
  const SourceId src = store.add_source({"xplane-rref", 20, 0.05, Protocol::kXPlaneRref});
  Ingest in(store, Protocol::kXPlaneRref, src);
  const std::int32_t phi = index_of_path("sim/flightmodel/position/phi");
  const TimePoint t = Clock::now();
  in.datagram(reply({{99, 1.0f}, {-1, 2.0f}, {phi, 12.0f}}), t);
  in.datagram(reply({{1000, 1.0f}}), t);  // nothing of ours at all
  const auto cut = reply({{phi, 3.0f}});
  in.datagram(std::span(cut).first(9), t);
  const auto s = store.snapshot(t);
  EXPECT_EQ(s[ValueId::kRoll].quality, Quality::kValid);
  EXPECT_DOUBLE_EQ(s[ValueId::kRoll].value, 12.0);
  EXPECT_EQ(errors_of(s, src, DecodeError::kUnknownId), 2u);  // once per datagram
  EXPECT_EQ(errors_of(s, src, DecodeError::kBadLength), 1u);
  EXPECT_EQ(s.sources[src].counters.messages, 1u);
  EXPECT_EQ(s.sources[src].counters.unknown_items, 3u);  // each index: 99, -1, 1000
  EXPECT_EQ(s.sources[src].counters.values, 1u);         // roll

  // svs monitor's "rref" block says the same (the channel part comes with a Datalink's stats).
  ChannelStats ch;
  ch.name = "xplane-rref:49010";
  ch.received = 3;
  ch.decoded = 3;
  ch.requests_sent = 30;
  ch.source = src;
  ch.protocol = Protocol::kXPlaneRref;
  const std::string json = snapshot_to_json(s, 1.0, std::span(&ch, 1));
  EXPECT_NE(json.find("\"rref\":{\"replies_decoded\":1,\"values_decoded\":1,\"unknown_indices\":3,\"bad_packets\":1,"
                      "\"subscriptions_sent\":30,\"subscription_errors\":0,\"replies_received\":3}"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"channel\":{\"name\":\"xplane-rref:49010\",\"received\":3,"), std::string::npos) << json;
  EXPECT_EQ(snapshot_to_json(s, 1.0).find("\"channel\""), std::string::npos);  // no Datalink: no channel part
}

namespace {

// A UDP socket standing in for X-Plane's receive port: real loopback traffic.
struct FakeXPlane {
  int fd = -1;
  std::uint16_t port = 0;
  FakeXPlane() {
    fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a), 0);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
  }
  ~FakeXPlane() { ::close(fd); }
  FakeXPlane(const FakeXPlane&) = delete;
  FakeXPlane& operator=(const FakeXPlane&) = delete;

  struct Request {
    XPlaneRrefRequest request;
    std::string path;
    sockaddr_in from{};
  };
  // The next request within the timeout, decoded as X-Plane would.
  std::optional<Request> receive(std::chrono::milliseconds timeout) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) != 1) return std::nullopt;
    std::array<std::uint8_t, 2048> buf{};
    Request r;
    socklen_t len = sizeof r.from;
    const ssize_t n = ::recvfrom(fd, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&r.from), &len);
    auto decoded = xplane_rref_request_decode(std::span(buf).first(n > 0 ? static_cast<std::size_t>(n) : 0));
    EXPECT_TRUE(decoded.ok()) << (decoded ? "" : decoded.error().detail);
    if (!decoded) return std::nullopt;
    r.request = *decoded;
    r.path = std::string(decoded->path);
    return r;
  }
  void send_to(const sockaddr_in& to, const std::vector<std::uint8_t>& bytes) {
    EXPECT_EQ(::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to),
              static_cast<ssize_t>(bytes.size()));
  }
};

}  // namespace

TEST(XPlaneRref, DatalinkSubscribesGetsRepliesOnItsPortResubscribesAndCancelsOnStop) {
  FakeXPlane xplane;
  StateStore store;
  DatalinkConfig cfg;
  cfg.resubscribe_s = 0.2;
  cfg.udp = {{Protocol::kXPlaneRref, 0, "127.0.0.1", {}, UdpPeer{"127.0.0.1", xplane.port}}};
  auto dl = Datalink::start(std::move(cfg), store);
  ASSERT_TRUE(dl.ok()) << dl.error().message;
  const std::size_t n = xplane_rref_datarefs().size();

  // The first round: every dataref once, from the endpoint's own port.
  std::map<std::int32_t, std::string> subscribed;
  sockaddr_in display{};
  for (std::size_t i = 0; i < n; ++i) {
    auto r = xplane.receive(2s);
    ASSERT_TRUE(r) << "request " << i << " of " << n;
    EXPECT_EQ(r->request.frequency_hz, kXPlaneRrefRateHz);
    subscribed[r->request.index] = r->path;
    display = r->from;
  }
  ASSERT_EQ(subscribed.size(), n);
  EXPECT_EQ(ntohs(display.sin_port), (*dl)->udp_ports()[0]);

  // X-Plane answers what was asked, by the subscriber's indices, in two datagrams.
  std::vector<std::pair<std::int32_t, float>> first, second;
  for (const auto& [index, path] : subscribed) (first.size() < n / 2 ? first : second).emplace_back(index, kXPlaneState.at(path));
  xplane.send_to(display, reply(first));
  xplane.send_to(display, reply(second));

  // Resubscription: the whole table again within a few periods.
  std::size_t again = 0;
  while (again < n) {
    auto r = xplane.receive(2s);
    ASSERT_TRUE(r) << "resubscription " << again;
    EXPECT_EQ(r->request.frequency_hz, kXPlaneRrefRateHz);
    ++again;
  }
  ASSERT_TRUE((*dl)->wait_until_drained(2s));
  const auto s = store.snapshot(Clock::now());
  EXPECT_NEAR(s.position.value.lat_deg, 22.1, 1e-5);
  EXPECT_NEAR(s.position.value.lon_deg, -159.6, 1e-5);
  EXPECT_NEAR(s[ValueId::kAltitudeMsl].value, 6000.0, 0.01);
  EXPECT_NEAR(s.attitude.value.roll_deg, -10.0, 1e-5);
  EXPECT_NEAR(s[ValueId::kBaroSetting].value, 1013.2, 0.1);
  EXPECT_EQ(s.sources[(*dl)->sources()[0]].counters.messages, 2u);
  EXPECT_EQ(s.sources[(*dl)->sources()[0]].counters.decode_errors, 0u);

  // A clean stop cancels every subscription (frequency 0); drain what was in flight first.
  (*dl)->stop();
  std::map<std::int32_t, std::int32_t> last_frequency;
  while (auto r = xplane.receive(300ms)) last_frequency[r->request.index] = r->request.frequency_hz;
  ASSERT_EQ(last_frequency.size(), n);
  for (const auto& [index, frequency] : last_frequency) EXPECT_EQ(frequency, 0) << subscribed[index];
  const auto st = (*dl)->stats()[0];
  EXPECT_GE(st.requests_sent, 3 * n);  // two rounds and the cancellation at least
  EXPECT_EQ(st.send_errors, 0u);
}

TEST(XPlaneRref, OnlyXPlaneRrefEndpointsSubscribeAndTheAddressMustBeNumeric) {
  StateStore store;
  DatalinkConfig wrong_protocol;
  wrong_protocol.udp = {{Protocol::kXPlane, 0, "127.0.0.1", {}, UdpPeer{"127.0.0.1", 49000}}};
  EXPECT_FALSE(Datalink::start(std::move(wrong_protocol), store).ok());
  DatalinkConfig name;
  name.udp = {{Protocol::kXPlaneRref, 0, "127.0.0.1", {}, UdpPeer{"xplane.local", 49000}}};
  auto r = Datalink::start(std::move(name), store);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("not a numeric"), std::string::npos) << r.error().message;
  DatalinkConfig v6_on_v4;
  v6_on_v4.udp = {{Protocol::kXPlaneRref, 0, "127.0.0.1", {}, UdpPeer{"::1", 49000}}};
  EXPECT_FALSE(Datalink::start(std::move(v6_on_v4), store).ok());
}
