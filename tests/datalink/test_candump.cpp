#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "svs/datalink/candump.h"

using namespace svs::datalink;

TEST(Candump, ParsesTheCanUtilsFormat) {
  auto r = candump_parse_line("(1436509052.249713) vcan0 123#DEADBEEF\n");
  ASSERT_TRUE(r.ok()) << r.error().detail;
  EXPECT_EQ(r->time_us, 1436509052249713LL);
  EXPECT_EQ(r->interface, "vcan0");
  EXPECT_EQ(r->frame.id, 0x123u);
  EXPECT_FALSE(r->frame.extended);
  EXPECT_EQ(r->frame.dlc, 4);
  EXPECT_EQ(r->frame.data[0], 0xDE);
  EXPECT_EQ(r->frame.data[3], 0xEF);
}

TEST(Candump, ParsesExtendedEmptyAndRemoteFrames) {
  auto ext = candump_parse_line("(0.000001) can1 1ABCDEF0#0102");
  ASSERT_TRUE(ext.ok());
  EXPECT_TRUE(ext->frame.extended);
  EXPECT_EQ(ext->frame.id, 0x1ABCDEF0u);
  auto empty = candump_parse_line("(1.000000) can0 7FF#");
  ASSERT_TRUE(empty.ok());
  EXPECT_EQ(empty->frame.dlc, 0);
  auto rtr = candump_parse_line("(1.000000) can0 100#R");
  ASSERT_TRUE(rtr.ok());
  EXPECT_TRUE(rtr->frame.remote);
}

TEST(Candump, FormatsWhatItParses) {
  for (const char* line : {"(1436509052.249713) vcan0 123#DEADBEEF", "(0.000001) can1 1ABCDEF0#0102",
                           "(5.000000) can0 7FF#", "(1.000000) can0 100#R"}) {
    auto r = candump_parse_line(line);
    ASSERT_TRUE(r.ok()) << line;
    EXPECT_EQ(candump_format_line(*r), line);
  }
}

TEST(Candump, RejectsMalformedLines) {
  for (const char* line : {"", "1436509052.249713 vcan0 123#00", "(1436509052.2497) vcan0 123#00",
                           "(1436509052.249713)vcan0 123#00", "(1436509052.249713) vcan0 123", "(1.000000) vcan0 12#00",
                           "(1.000000) vcan0 800#00", "(1.000000) vcan0 123#0", "(1.000000) vcan0 123#GG",
                           "(1.000000) vcan0 123#000102030405060708", "(1.000000) vcan0 123##100",
                           "(x.000000) vcan0 123#00"}) {
    EXPECT_FALSE(candump_parse_line(line).ok()) << line;
  }
}

TEST(Candump, WriterAndReaderRoundTripAFile) {
  const auto path = std::filesystem::temp_directory_path() / ("svs_candump_" + std::to_string(::getpid()) + ".log");
  {
    auto w = CandumpWriter::open(path.string());
    ASSERT_TRUE(w.ok());
    for (int i = 0; i < 5; ++i) {
      CandumpRecord r{1000000LL * i + 7, "vcan0", {}};
      r.frame.id = static_cast<std::uint32_t>(0x100 + i);
      r.frame.dlc = 2;
      r.frame.data = {static_cast<std::uint8_t>(i), 0xAA};
      ASSERT_TRUE(w->write(r).ok());
    }
  }
  auto rd = CandumpReader::open(path.string());
  ASSERT_TRUE(rd.ok());
  int n = 0;
  while (auto rec = rd->next()) {
    ASSERT_TRUE(rec->ok()) << rec->error().detail;
    EXPECT_EQ((*rec)->frame.id, static_cast<std::uint32_t>(0x100 + n));
    EXPECT_EQ((*rec)->time_us, 1000000LL * n + 7);
    ++n;
  }
  EXPECT_EQ(n, 5);
  std::filesystem::remove(path);
}
