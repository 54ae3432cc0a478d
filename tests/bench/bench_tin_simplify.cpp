// Benchmark (c): TIN simplification of fuji_terrain_rgb.png (513x513 after
// martini's backfill) at fixed world errors, next to the reference
// figures for @mapbox/martini and delatin on this kind of machine.
// Prints a table of medians over repetitions (default 5; argv[1] overrides).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "svs/terrain/simplify.h"
#include "svs/terrain/terrain_rgb.h"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// From issue 3 (measured by the filer on this kind of machine); only 10 m was given.
struct Reference {
  double error_m;
  const char* martini;
  const char* delatin;
};
constexpr Reference kReference[] = {
    {1, "-", "-"}, {5, "-", "-"}, {10, "89,513 tris, 86+7.6 ms", "53,771 tris, 182 ms"}, {20, "-", "-"}, {50, "-", "-"}};

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string path = std::string(SVS_SHARED_DATA_DIR) + "/dem/fuji_terrain_rgb.png";
  svs::terrain::TerrainRgbOptions opts;
  opts.backfill_to_odd = true;
  auto dem = svs::terrain::read_terrain_rgb(path, opts);
  if (!dem) {
    std::fprintf(stderr, "bench_tin_simplify: %s\n", dem.error().message.c_str());
    return 1;
  }
  std::printf("fuji_terrain_rgb.png as %dx%d grid, median of %d runs\n\n", dem->width, dem->height, reps);
  std::printf("| max error | greedy only: tris | ms | + decimation: tris | ms | measured max error | martini (issue) | delatin (issue) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const Reference& ref : kReference) {
    std::vector<double> t_greedy, t_full;
    std::size_t tris_greedy = 0, tris_full = 0;
    double err = 0.0;
    for (int r = 0; r < reps; ++r) {
      svs::terrain::SimplifyOptions o;
      o.max_error_m = ref.error_m;
      o.decimate = false;
      auto t0 = std::chrono::steady_clock::now();
      auto g = svs::terrain::simplify_heightfield(dem->heights_m, dem->width, dem->height, o);
      auto t1 = std::chrono::steady_clock::now();
      o.decimate = true;
      auto f = svs::terrain::simplify_heightfield(dem->heights_m, dem->width, dem->height, o);
      auto t2 = std::chrono::steady_clock::now();
      if (!g || !f) return 1;
      t_greedy.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      t_full.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
      tris_greedy = g->triangle_count();
      tris_full = f->triangle_count();
      err = f->max_error_m;
    }
    std::printf("| %g m | %zu | %.1f | %zu | %.1f | %.2f m | %s | %s |\n", ref.error_m, tris_greedy, median(t_greedy),
                tris_full, median(t_full), err, ref.martini, ref.delatin);
  }
  return 0;
}
