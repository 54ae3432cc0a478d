// svs/terrain/prep.h — the terrain preprocessor behind `svs prep`: DEM files
// in, one tile pyramid file out (pyramid.h, docs/formats/terrain-pyramid.md).
//
// Inputs that touch (SRTM neighbours) form one mosaic; inputs far apart
// (Kauai and Fuji) become separate regions of the same file, built one after
// the other, so memory follows the largest region, never the bounding box of
// all inputs. Before allocating, each region's peak bytes are estimated and
// checked against PrepOptions::memory_cap_bytes.
//
// Multi-threaded (tiles in parallel); the output is written to a temporary
// file and renamed, so an interrupted run never leaves a valid-looking
// pyramid. The header carries a fingerprint of the inputs (names, sizes,
// content CRC32) and the format version: a rerun on unchanged input finds it
// and, when every tile still reads back (CRC, inflate, plausible heights),
// does nothing; a pyramid with bad tiles is rebuilt. A cancel predicate (a
// signal) ends the run between work items: the temporary file is removed and
// the summary says how far it got.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "svs/core/result.h"
#include "svs/terrain/dem.h"
#include "svs/terrain/dem_readers.h"
#include "svs/terrain/pyramid.h"

namespace svs::terrain {

// Three quarters of physical memory (sysconf), 8 GiB when that is unknown.
std::size_t default_prep_memory_cap_bytes();

struct PrepOptions {
  int threads = 0;       // 0: hardware concurrency
  bool force = false;    // rebuild even when up to date
  double horizon_max_distance_m = 30000.0;
  // A region whose estimated peak exceeds this is refused (Error kRange naming it) before anything is allocated.
  std::size_t memory_cap_bytes = default_prep_memory_cap_bytes();
  DemReadOptions read;   // how the inputs are read (assume_latlon)
  // Called from the calling thread only, a few times a second and at the end.
  std::function<void(const char* stage, std::size_t done, std::size_t total)> progress;
  // Polled by every worker between items and between stages (it must be
  // cheap and thread-safe, e.g. a signal flag); true ends the run cancelled.
  std::function<bool()> cancelled;
};

struct PrepSummary {
  bool up_to_date = false;  // nothing was done
  bool cancelled = false;   // options.cancelled ended the run: no output written, the temporary removed
  std::string stage;        // cancelled: the stage it was in ("read", "horizons", "tiles", "compress", "write")
  std::size_t bad_tiles = 0;  // tiles of the existing up-to-date pyramid that did not read back (rebuilt)
  std::string first_bad_tile; // the first one's error
  std::size_t implausible_heights = 0;  // input samples outside the plausible range, made voids
  std::size_t tiles = 0;
  int levels = 0;
  std::size_t bytes = 0;         // output file size
  std::size_t input_bytes = 0;
  std::size_t void_count = 0;
  double seconds = 0.0;
  double max_geometric_error_m = 0.0;  // of the roots (largest over regions)
  std::size_t estimated_peak_bytes = 0;  // largest region's estimate (0 when up to date: nothing was built)
  std::vector<std::string> region_sources;  // per region, its input file names "+"-separated
};

// Reads every tile of an existing pyramid back (CRC32, inflate, decode,
// plausible heights): the number that fail, and the first failure's message.
struct PyramidCheck {
  std::size_t tiles = 0;
  std::size_t bad_tiles = 0;
  std::string first_error;
};
PyramidCheck verify_pyramid_tiles(const Pyramid& pyramid);

// Reads the inputs (read_dem_mosaic) and builds the pyramid.
Result<PrepSummary> prep_terrain(const std::vector<std::string>& inputs, const std::string& output,
                                 const PrepOptions& options);

// Builds from a grid already in memory (tests, terrain-RGB). fingerprint
// goes into the header as is.
Result<PrepSummary> build_pyramid(const DemGrid& dem, const std::string& output, std::uint32_t fingerprint,
                                  const PrepOptions& options);
// The same with one region per grid, in order (region k is regions[k]).
Result<PrepSummary> build_pyramid(const std::vector<const DemGrid*>& regions, const std::string& output,
                                  std::uint32_t fingerprint, const PrepOptions& options);

}  // namespace svs::terrain
