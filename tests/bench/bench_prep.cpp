// Benchmark (a): `svs prep` work (prep_terrain) on N22W160.hgt — time, tiles
// and bytes; median of N forced rebuilds (argv[1], default 3) and of the no-op
// rerun on unchanged input. Threads: hardware concurrency unless argv[2].
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "svs/terrain/prep.h"

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const std::string input = std::string(SVS_SHARED_DATA_DIR) + "/dem/N22W160.hgt";
  const auto dir = std::filesystem::temp_directory_path() / ("svs-bench-prep-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string output = (dir / "N22W160.svsp").string();
  svs::terrain::PrepOptions options;
  if (argc > 2) options.threads = std::atoi(argv[2]);
  const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  std::vector<double> build_s, noop_s;
  svs::terrain::PrepSummary last;
  for (int r = 0; r < reps; ++r) {
    options.force = true;
    auto s = svs::terrain::prep_terrain({input}, output, options);
    if (!s) {
      std::fprintf(stderr, "bench_prep: %s\n", s.error().message.c_str());
      return 1;
    }
    build_s.push_back(s->seconds);
    last = *s;
    options.force = false;
    auto again = svs::terrain::prep_terrain({input}, output, options);
    if (!again || !again->up_to_date) {
      std::fprintf(stderr, "bench_prep: rerun was not a no-op\n");
      return 1;
    }
    noop_s.push_back(again->seconds);
  }
  std::printf("svs prep N22W160.hgt (SRTM3 1201x1201, %zu bytes in), %d threads, median of %d\n\n", last.input_bytes,
              threads, reps);
  std::printf("| stage | seconds | tiles | levels | bytes out | bytes/tile |\n|---|---|---|---|---|---|\n");
  std::printf("| full build | %.2f | %zu | %d | %zu | %.0f |\n", median(build_s), last.tiles, last.levels, last.bytes,
              static_cast<double>(last.bytes) / static_cast<double>(std::max<std::size_t>(1, last.tiles)));
  std::printf("| rerun, unchanged input (no-op) | %.3f | - | - | - | - |\n", median(noop_s));
  std::printf("\nroot tile geometric error %.1f m; %zu void samples filled\n", last.max_geometric_error_m,
              last.void_count);
  std::filesystem::remove_all(dir);
  return 0;
}
