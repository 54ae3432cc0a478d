// The pager: byte budget over a scripted flight, corrupt tiles reported and
// replaced by their parent, the frame thread never blocked.
#include <chrono>
#include <cmath>
#include <cstdio>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "lod_fixture.h"
#include "svs/terrain/tile_pager.h"

namespace svs::terrain {
namespace {

using test::view_at;

// A scripted flight across the window: a descending circle around the massif.
LodView flight(const LocalFrame& frame, int frame_index, int frames) {
  const double t = static_cast<double>(frame_index) / frames;
  const double a = 2.0 * 3.14159265358979 * t;
  const double lat = 22.10 + 0.07 * std::cos(a), lon = -159.55 + 0.07 * std::sin(a);
  return view_at(frame, lat, lon, 2500.0 - 1500.0 * t, std::fmod(glm::degrees(a) + 90.0, 360.0));
}

TEST(TilePager, CacheNeverExceedsItsByteBudgetOverAScriptedFlight) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  TilePagerOptions o;
  o.cache_budget_bytes = 24 * (kTileSamples * kTileSamples * sizeof(ChunkVertex) + sizeof(ChunkMesh));  // 24 tiles
  TilePager pager(p->pyramid, *p->frame, o);
  constexpr int kFrames = 120;
  std::size_t drawn_total = 0;
  for (int f = 0; f < kFrames; ++f) {
    const LodView view = flight(*p->frame, f, kFrames);
    pager.begin_frame();
    const LodSelection s = select_lod(p->tree, view, {}, [&](const TileKey& k) { return pager.acquire(k) != nullptr; });
    const LodView ahead = flight(*p->frame, std::min(kFrames, f + 10), kFrames);
    pager.request(s.missing, wanted_tiles(p->tree, ahead, {}));
    for (const SelectedChunk& c : s.chunks) {
      EXPECT_NE(pager.acquire(c.key), nullptr) << "selected but not resident: " << c.key.to_string();
    }
    drawn_total += s.chunks.size();
    const TilePagerStats st = pager.stats();
    ASSERT_LE(st.resident_bytes, pager.budget_bytes()) << "frame " << f;
    if (f % 4 == 0) pager.wait_idle();  // let the pager catch up now and then, deterministically
  }
  const TilePagerStats st = pager.stats();
  EXPECT_LE(st.peak_bytes, pager.budget_bytes());
  EXPECT_GT(st.evictions, 0u);  // the budget was actually binding
  EXPECT_GT(drawn_total, static_cast<std::size_t>(kFrames));
  EXPECT_EQ(st.failures, 0u);
}

TEST(TilePager, CorruptTileIsReportedAndItsParentDrawn) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  // Corrupt every level-2 tile's payload: their level-1 parents must stay on screen.
  {
    std::FILE* f = std::fopen(p->path.c_str(), "r+b");
    ASSERT_NE(f, nullptr);
    for (const TileIndexEntry& e : p->pyramid->index()) {
      if (e.key.level != 2) continue;
      std::fseek(f, static_cast<long>(e.offset + 7), SEEK_SET);
      std::fputc(0xA5, f);
      std::fputc(0x5A, f);
    }
    std::fclose(f);
  }
  auto reopened = Pyramid::open(p->path);
  ASSERT_TRUE(reopened.ok());
  auto pyramid = std::make_shared<Pyramid>(std::move(*reopened));
  TilePager pager(pyramid, *p->frame, {});
  const LodView view = view_at(*p->frame, 22.10, -159.55, 1800.0, 150.0);
  LodSelection s;
  for (int f = 0; f < 6; ++f) {
    pager.begin_frame();
    s = select_lod(p->tree, view, {}, [&](const TileKey& k) { return pager.acquire(k) != nullptr; });
    pager.request(s.missing);
    pager.wait_idle();
  }
  const auto failures = pager.take_failures();
  ASSERT_FALSE(failures.empty());
  // The count stays readable after take_failures(): a frame loop annunciates from it.
  EXPECT_EQ(pager.failed_tiles(), failures.size());
  EXPECT_EQ(pager.stats().failures, failures.size());
  for (const TileFailure& fl : failures) {
    EXPECT_EQ(fl.key.level, 2);
    EXPECT_NE(fl.message.find("CRC32"), std::string::npos) << fl.message;
    EXPECT_TRUE(pager.failed(fl.key));
  }
  ASSERT_FALSE(s.chunks.empty());
  bool parent_drawn = false;
  for (const SelectedChunk& c : s.chunks) {
    EXPECT_LT(c.key.level, 2) << "drawn from a corrupt tile or below it: " << c.key.to_string();
    if (c.key.level == 1 && c.limited) parent_drawn = true;
  }
  EXPECT_TRUE(parent_drawn);
}

TEST(TilePager, AcquireNeverWaitsForTheDisk) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  auto p = test::make_small_pyramid();
  ASSERT_TRUE(p);
  TilePager pager(p->pyramid, *p->frame, {});
  std::vector<TileKey> all;
  for (const TileIndexEntry& e : p->pyramid->index()) all.push_back(e.key);
  pager.request(all);
  // While the pager works through 85 tiles, look-ups answer at once.
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t hits = 0;
  for (int i = 0; i < 1000; ++i) hits += pager.acquire(all[static_cast<std::size_t>(i) % all.size()]) != nullptr;
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(ms, 200.0);
  pager.wait_idle();
  EXPECT_EQ(pager.stats().resident_tiles, all.size());
  (void)hits;
}

}  // namespace
}  // namespace svs::terrain
