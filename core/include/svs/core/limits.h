// svs/core/limits.h — the documented caps on input sizes (docs/config.md
// "Limits", docs/scenarios.md). Each is far above any real use and far below
// what would stall a frame or exhaust memory; an input over one is refused at
// load with a one-line error naming the limit, never truncated silently.
#pragma once

#include <cstddef>
#include <cstdint>

namespace svs::limits {

// Output image (view.width_px x view.height_px, a scenario's width_px x
// height_px): 16.8 Mpx, e.g. 4096x4096 or 7680x2160. Every render target and
// read-back scales with it (an 8192x8192 frame needs over 1 GB of targets).
inline constexpr std::int64_t kMaxImagePixels = 4096LL * 4096LL;
// Weather cells in a scenario: the weather model evaluates every cell for
// every grid voxel of each product (10,000 cells took 2 s a frame).
inline constexpr std::size_t kMaxWeatherCells = 64;
// Rows of a runways CSV (OurAirports' whole-world runways.csv has about
// 47,000) and its size in bytes (that file is about 4 MB).
inline constexpr std::size_t kMaxRunwayRows = 100'000;
inline constexpr std::uintmax_t kMaxRunwayFileBytes = 64ULL << 20;

}  // namespace svs::limits
