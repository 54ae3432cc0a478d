// svs soak's own logic: the fault schedule, the X-Plane datagram surgery (read
// back through the real decoder), the frame-time histogram and the process
// figures. No GL; the end-to-end run is Svs.SoakReportsRealFiguresAndEveryInjectedFault.
#include <cmath>
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "svs/app/soak.h"
#include "svs/datalink/xplane.h"

namespace svs::app {
namespace {

TEST(Soak, EveryFaultFallsOncePerCycleAndWindowsDoNotOverlap) {
  const double cycle = 60.0;
  int pause = 0, nan = 0, off = 0;
  SoakFault last = SoakFault::kNone;
  for (double t = 0.0; t < 3 * cycle; t += 0.01) {
    const SoakFault f = soak_window_fault(t, cycle);
    if (f != last && f == SoakFault::kPause) ++pause;
    if (f != last && f == SoakFault::kNan) ++nan;
    if (f != last && f == SoakFault::kOffDem) ++off;
    last = f;
  }
  EXPECT_EQ(pause, 3);
  EXPECT_EQ(nan, 3);
  EXPECT_EQ(off, 3);
  // The instants fall between the windows, so each effect is seen on its own.
  for (SoakFault instant : {SoakFault::kGarbage, SoakFault::kJump}) {
    const double at = soak_fault_instant(instant, cycle);
    EXPECT_GT(at, 0.0);
    EXPECT_LT(at, cycle);
    EXPECT_EQ(soak_window_fault(at, cycle), SoakFault::kNone) << to_string(instant);
  }
  EXPECT_EQ(soak_window_fault(0.0, cycle), SoakFault::kNone);  // the display starts clean
  EXPECT_EQ(soak_window_fault(cycle - 0.01, cycle), SoakFault::kNone);  // and is back on the DEM before the next cycle
}

std::vector<std::uint8_t> sample_datagram() {
  const std::vector<datalink::XPlaneRecord> records = {
      {3, {120.0f, 0.0f, 125.0f, 118.0f}},
      {17, {2.5f, -10.0f, 87.0f, 87.0f}},
      {20, {46.5f, 8.0f, 5000.0f, 1200.0f}},
  };
  return datalink::xplane_encode(records);
}

TEST(Soak, ShiftedLatitudeAndNanAttitudeDecodeAsInjected) {
  std::vector<std::uint8_t> d = sample_datagram();
  ASSERT_TRUE(xplane_shift_latitude(d, 9.0));
  auto shifted = datalink::xplane_decode(d);
  ASSERT_TRUE(shifted.ok());
  EXPECT_NEAR(*shifted->lat_deg, 55.5, 1e-4);
  EXPECT_NEAR(*shifted->lon_deg, 8.0, 1e-6);  // only the latitude moves
  EXPECT_NEAR(*shifted->heading_true_deg, 87.0, 1e-6);

  ASSERT_TRUE(xplane_nan_attitude(d));
  auto nan = datalink::xplane_decode(d);
  ASSERT_TRUE(nan.ok()) << "one bad field must not reject the datagram";
  EXPECT_TRUE(std::isnan(*nan->pitch_deg));
  EXPECT_TRUE(std::isnan(*nan->roll_deg));
  EXPECT_TRUE(std::isnan(*nan->heading_true_deg));
  EXPECT_EQ(nan->non_finite_fields, 3u);
  EXPECT_NEAR(*nan->ias_kt, 120.0, 1e-6);

  // A datagram without the record, or not X-Plane at all, is left alone.
  std::vector<std::uint8_t> speeds = datalink::xplane_encode(std::vector<datalink::XPlaneRecord>{{3, {100.0f}}});
  const std::vector<std::uint8_t> before = speeds;
  EXPECT_FALSE(xplane_shift_latitude(speeds, 1.0));
  EXPECT_FALSE(xplane_nan_attitude(speeds));
  EXPECT_EQ(speeds, before);
  std::vector<std::uint8_t> other = {0x7e, 0x00, 0x81, 0x7e};
  EXPECT_FALSE(xplane_nan_attitude(other));
}

TEST(Soak, HistogramPercentilesAreWithinOneBin) {
  FrameTimeHistogram h;
  EXPECT_EQ(h.percentile_ms(50.0), 0.0);
  for (int i = 1; i <= 1000; ++i) h.add(i * 0.05);  // 0.05 .. 50 ms
  EXPECT_EQ(h.count(), 1000u);
  EXPECT_NEAR(h.percentile_ms(50.0), 25.0, 0.1 + 1e-9);
  EXPECT_NEAR(h.percentile_ms(99.0), 49.5, 0.1 + 1e-9);
  EXPECT_DOUBLE_EQ(h.max_ms(), 50.0);
  EXPECT_DOUBLE_EQ(h.percentile_ms(100.0), 50.0);
  h.add(5000.0);  // beyond the last bin: the overflow bin reports the true maximum
  EXPECT_DOUBLE_EQ(h.percentile_ms(100.0), 5000.0);
  h.add(std::nan(""));  // never a NaN percentile
  EXPECT_TRUE(std::isfinite(h.percentile_ms(50.0)));
}

TEST(Soak, ProcessFiguresFollowTheProcess) {
  const std::uint64_t rss = resident_set_bytes();
  EXPECT_GT(rss, 1000000u);
  const std::size_t fds = open_file_descriptors();
  EXPECT_GE(fds, 3u);  // stdin, stdout, stderr at least
  const int extra = ::open("/proc/self/status", O_RDONLY | O_CLOEXEC);
  ASSERT_GE(extra, 0);
  EXPECT_EQ(open_file_descriptors(), fds + 1);
  ::close(extra);
  EXPECT_EQ(open_file_descriptors(), fds);
}

}  // namespace
}  // namespace svs::app
