// tile_pager.cpp — pager thread + byte-bounded LRU (see tile_pager.h).
#include "svs/terrain/tile_pager.h"

#include <condition_variable>
#include <deque>
#include <list>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <unordered_set>

namespace svs::terrain {

struct TilePager::State {
  struct Entry {
    std::shared_ptr<const ChunkMesh> mesh;
    std::size_t bytes = 0;
    std::uint64_t pinned_epoch = 0;
    std::list<TileKey>::iterator lru;  // front = most recently used
  };
  mutable std::mutex mutex;
  std::condition_variable wake;
  std::condition_variable idle;
  std::unordered_map<TileKey, Entry, TileKeyHash> cache;
  std::list<TileKey> lru;
  std::deque<TileKey> queue;
  std::unordered_set<TileKey, TileKeyHash> failed;
  std::vector<TileFailure> new_failures;
  std::uint64_t epoch = 1;
  bool busy = false;
  bool stop = false;
  TilePagerStats stats;
  std::thread thread;
};

TilePager::TilePager(std::shared_ptr<const Pyramid> pyramid, const LocalFrame& frame, const TilePagerOptions& options)
    : pyramid_(std::move(pyramid)), frame_(frame), options_(options), state_(std::make_unique<State>()) {
  state_->thread = std::thread([this] { run(); });
}

TilePager::~TilePager() {
  {
    std::lock_guard lock(state_->mutex);
    state_->stop = true;
  }
  state_->wake.notify_all();
  state_->thread.join();
}

void TilePager::begin_frame() {
  std::lock_guard lock(state_->mutex);
  ++state_->epoch;
}

std::shared_ptr<const ChunkMesh> TilePager::acquire(const TileKey& key) {
  std::lock_guard lock(state_->mutex);
  auto it = state_->cache.find(key);
  if (it == state_->cache.end()) return nullptr;
  it->second.pinned_epoch = state_->epoch;
  state_->lru.splice(state_->lru.begin(), state_->lru, it->second.lru);
  return it->second.mesh;
}

bool TilePager::failed(const TileKey& key) const {
  std::lock_guard lock(state_->mutex);
  return state_->failed.count(key) != 0;
}

void TilePager::request(const std::vector<TileKey>& urgent, const std::vector<TileKey>& prefetch) {
  {
    std::lock_guard lock(state_->mutex);
    state_->queue.clear();
    std::unordered_set<TileKey, TileKeyHash> seen;
    for (const auto* list : {&urgent, &prefetch}) {
      for (const TileKey& k : *list) {
        if (state_->cache.count(k) || state_->failed.count(k) || !seen.insert(k).second) continue;
        if (!pyramid_->find(k)) continue;
        state_->queue.push_back(k);
      }
    }
    state_->stats.queued = state_->queue.size();
  }
  state_->wake.notify_one();
}

void TilePager::wait_idle() {
  std::unique_lock lock(state_->mutex);
  state_->idle.wait(lock, [&] { return state_->queue.empty() && !state_->busy; });
}

TilePagerStats TilePager::stats() const {
  std::lock_guard lock(state_->mutex);
  TilePagerStats s = state_->stats;
  s.resident_tiles = state_->cache.size();
  s.queued = state_->queue.size();
  return s;
}

std::size_t TilePager::failed_tiles() const {
  std::lock_guard lock(state_->mutex);
  return state_->failed.size();
}

std::vector<TileFailure> TilePager::take_failures() {
  std::lock_guard lock(state_->mutex);
  return std::exchange(state_->new_failures, {});
}

void TilePager::run() {
  State& s = *state_;
  for (;;) {
    TileKey key;
    {
      std::unique_lock lock(s.mutex);
      s.busy = false;
      if (s.queue.empty()) s.idle.notify_all();
      s.wake.wait(lock, [&] { return s.stop || !s.queue.empty(); });
      if (s.stop) return;
      key = s.queue.front();
      s.queue.pop_front();
      if (s.cache.count(key) || s.failed.count(key)) continue;
      s.busy = true;
    }
    const TileIndexEntry* entry = pyramid_->find(key);
    Result<TerrainTile> tile = entry ? pyramid_->read_tile(*entry)
                                     : Result<TerrainTile>(make_error(ErrorCode::kRange, "no tile " + key.to_string()));
    if (!tile) {
      std::lock_guard lock(s.mutex);
      s.failed.insert(key);
      s.new_failures.push_back({key, tile.error().message});
      ++s.stats.failures;
      continue;
    }
    auto mesh = std::make_shared<const ChunkMesh>(
        build_chunk_mesh(*tile, pyramid_->region(key.region), frame_, options_.geoid));
    const std::size_t bytes = mesh->bytes();
    std::lock_guard lock(s.mutex);
    ++s.stats.loads;
    if (bytes > options_.cache_budget_bytes) {
      ++s.stats.discarded;
      continue;
    }
    // Evict least recently used, unpinned tiles until the new one fits.
    auto victim = s.lru.end();
    while (s.stats.resident_bytes + bytes > options_.cache_budget_bytes && victim != s.lru.begin()) {
      --victim;
      auto it = s.cache.find(*victim);
      if (it->second.pinned_epoch == s.epoch) continue;
      s.stats.resident_bytes -= it->second.bytes;
      ++s.stats.evictions;
      victim = s.lru.erase(victim);
      s.cache.erase(it);
    }
    if (s.stats.resident_bytes + bytes > options_.cache_budget_bytes) {
      ++s.stats.discarded;
      continue;
    }
    s.lru.push_front(key);
    s.cache.emplace(key, State::Entry{std::move(mesh), bytes, 0, s.lru.begin()});
    s.stats.resident_bytes += bytes;
    s.stats.peak_bytes = std::max(s.stats.peak_bytes, s.stats.resident_bytes);
  }
}

}  // namespace svs::terrain
