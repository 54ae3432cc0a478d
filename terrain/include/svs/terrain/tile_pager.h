// svs/terrain/tile_pager.h — asynchronous tile loading into a byte-bounded
// LRU cache of ready-to-upload chunk meshes.
//
// One pager thread reads, CRC-checks, inflates and meshes tiles (Pyramid +
// build_chunk_mesh); the frame thread only ever takes a mutex for a map look-up,
// never waits for the disk. Per frame:
//   pager.begin_frame();                       // new pin epoch
//   select_lod(tree, view, opts, [&](k) { return pager.acquire(k) != nullptr; });
//   pager.request(selection.missing, prefetch);  // replaces the queue
//   ... draw with pager.acquire(key) ...
// acquire() pins a tile for the current frame: eviction never drops a pinned
// tile, and when the budget can only be met by dropping one, the newly loaded
// tile is discarded instead (and asked for again later), so the cache never
// holds more than its budget. A tile that fails to load (corrupt, CRC) is
// reported once, remembered as failed and never drawn: its parent stays.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "svs/terrain/chunk_mesh.h"
#include "svs/terrain/geodesy.h"
#include "svs/terrain/pyramid.h"

namespace svs::terrain {

struct TilePagerOptions {
  std::size_t cache_budget_bytes = 192u << 20;
  const GeoidModel* geoid = nullptr;  // must outlive the pager
};

struct TileFailure {
  TileKey key;
  std::string message;
};

struct TilePagerStats {
  std::size_t resident_tiles = 0;
  std::size_t resident_bytes = 0;
  std::size_t peak_bytes = 0;  // highest resident_bytes ever
  std::size_t loads = 0;
  std::size_t evictions = 0;
  std::size_t discarded = 0;  // loaded but dropped: budget full of pinned tiles
  std::size_t failures = 0;
  std::size_t queued = 0;
};

class TilePager {
 public:
  TilePager(std::shared_ptr<const Pyramid> pyramid, const LocalFrame& frame, const TilePagerOptions& options);
  ~TilePager();
  TilePager(const TilePager&) = delete;
  TilePager& operator=(const TilePager&) = delete;

  void begin_frame();
  // The resident mesh, pinned for this frame; null when not (yet) resident or failed.
  std::shared_ptr<const ChunkMesh> acquire(const TileKey& key);
  bool failed(const TileKey& key) const;
  // Replaces the load queue: urgent first (in order), then prefetch.
  void request(const std::vector<TileKey>& urgent, const std::vector<TileKey>& prefetch = {});
  // Blocks until the queue is empty and the thread idle (tests and benchmarks only).
  void wait_idle();
  TilePagerStats stats() const;
  // Failures since the last call (each tile once).
  std::vector<TileFailure> take_failures();
  // Tiles that failed to load since the pager was made (corrupt, CRC, unreadable),
  // each counted once: they are never retried nor drawn. Unlike take_failures()
  // this does not consume anything, so a frame loop can read it every frame and
  // annunciate missing terrain while it is non-zero (a corrupt pyramid gives
  // every tile the view asks for). Same number as stats().failures.
  std::size_t failed_tiles() const;
  std::size_t budget_bytes() const { return options_.cache_budget_bytes; }

 private:
  struct State;
  void run();
  std::shared_ptr<const Pyramid> pyramid_;
  LocalFrame frame_;
  TilePagerOptions options_;
  std::unique_ptr<State> state_;
};

}  // namespace svs::terrain
