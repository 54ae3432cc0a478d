#include "svs/app/prep.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include <spdlog/spdlog.h>

#include "svs/app/stop_signal.h"
#include "svs/terrain/prep.h"
#include "svs/terrain/pyramid.h"

namespace svs::app {

CLI::App* add_prep_command(CLI::App& app, PrepArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "prep", "preprocess DEM files (SRTM .hgt tiles side by side form a mosaic, DEMs apart separate regions; "
              "GeoTIFF) into a terrain tile pyramid (docs/formats/terrain-pyramid.md); a no-op when the output is "
              "up to date");
  cmd->add_option("inputs", args.inputs, "DEM files (.hgt, .tif)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args.output, "pyramid file to write (e.g. kauai.svsp)")->required();
  cmd->add_option("--threads", args.threads, "worker threads (default: all cores)")->check(CLI::Range(0, 256));
  cmd->add_flag("--force", args.force, "rebuild even when the output is up to date");
  cmd->add_flag("-q,--quiet", args.quiet, "no progress bar");
  cmd->add_option("--memory-cap-mb", args.memory_cap_mb,
                  "refuse a region whose estimated peak memory exceeds this (default: 3/4 of physical memory)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 30));
  cmd->add_flag("--assume-latlon", args.assume_latlon,
                "take a GeoTIFF without GeoKeys as geographic lat/lon degrees (refused otherwise)");
  return cmd;
}

namespace {

void draw_bar(const char* stage, std::size_t done, std::size_t total) {
  constexpr int kWidth = 40;
  const double f = total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  const int fill = static_cast<int>(f * kWidth);
  std::fprintf(stderr, "\r%-9s [%.*s%*s] %3d%% %zu/%zu", stage, fill, "########################################",
               kWidth - fill, "", static_cast<int>(f * 100.0), done, total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace

int command_prep(const PrepArgs& args) {
  install_stop_handlers();  // first: a signal during the read still ends prep cleanly
  terrain::PrepOptions options;
  options.threads = args.threads;
  options.force = args.force;
  if (args.memory_cap_mb > 0) options.memory_cap_bytes = args.memory_cap_mb << 20;
  options.read.assume_latlon = args.assume_latlon;
  options.cancelled = [] { return stop_requested() != 0; };
  if (!args.quiet && ::isatty(STDERR_FILENO)) options.progress = draw_bar;
  if (!args.quiet) {
    std::printf("prep: %zu input%s -> %s\n", args.inputs.size(), args.inputs.size() == 1 ? "" : "s", args.output.c_str());
    std::fflush(stdout);
  }
  auto summary = terrain::prep_terrain(args.inputs, args.output, options);
  if (!summary) {
    std::fprintf(stderr, "svs: error: %s\n", summary.error().message.c_str());
    return 1;
  }
  if (summary->bad_tiles > 0) {
    std::fprintf(stderr, "prep: %s had %zu bad tiles (the first: %s): rebuilding it\n", args.output.c_str(),
                 summary->bad_tiles, summary->first_bad_tile.c_str());
  }
  if (summary->implausible_heights > 0) {
    std::fprintf(stderr, "prep: warning: %zu input heights outside the plausible range were taken as voids\n",
                 summary->implausible_heights);
  }
  if (summary->cancelled) {
    std::printf("prep: stopped by %s in the %s stage after %.2f s; nothing written, %s left as it was\n",
                stop_signal_name(), summary->stage.c_str(), summary->seconds, args.output.c_str());
    return stopped_exit_status();
  }
  if (summary->up_to_date) {
    std::printf("prep: %s is up to date (%zu tiles, %zu bytes, every tile read back in %.2f s); nothing to do\n",
                args.output.c_str(), summary->tiles, summary->bytes, summary->seconds);
    return 0;
  }
  std::printf("prep: %zu tiles in %d levels, %zu bytes from %zu input bytes, %zu voids filled, %.2f s -> %s\n",
              summary->tiles, summary->levels, summary->bytes, summary->input_bytes, summary->void_count,
              summary->seconds, args.output.c_str());
  std::printf("prep: %zu region%s", summary->region_sources.size(), summary->region_sources.size() == 1 ? "" : "s");
  for (std::size_t i = 0; i < summary->region_sources.size(); ++i) {
    std::printf("%s%s", i ? ", " : " (", summary->region_sources[i].c_str());
  }
  std::printf("); estimated peak memory %.1f MiB (cap %.1f MiB)\n",
              static_cast<double>(summary->estimated_peak_bytes) / (1024.0 * 1024.0),
              static_cast<double>(options.memory_cap_bytes) / (1024.0 * 1024.0));
  // A signal after the file was renamed into place: the pyramid is complete, the exit still says why.
  return stopped_exit_status();
}

Result<std::string> terrain_cache_dir(const TerrainConfig& terrain) {
  if (!terrain.cache_dir.empty()) return terrain.cache_dir;
  const auto env = [](const char* name) -> std::string {
    const char* v = std::getenv(name);
    return v ? v : "";
  };
  if (const std::string d = env("SVS_CACHE_DIR"); !d.empty()) return d;
  if (const std::string d = env("XDG_CACHE_HOME"); !d.empty()) return (std::filesystem::path(d) / "svs").string();
  if (const std::string d = env("HOME"); !d.empty()) return (std::filesystem::path(d) / ".cache" / "svs").string();
  return make_error(ErrorCode::kConfig, "no terrain cache folder: HOME is not set; set [terrain] cache_dir or "
                                        "SVS_CACHE_DIR, or draw the grid mesh (--terrain-mesh grid)");
}

Result<std::string> dem_pyramid(const TerrainConfig& terrain) {
  auto dir = terrain_cache_dir(terrain);
  if (!dir) return dir.error();
  std::error_code ec;
  std::filesystem::create_directories(*dir, ec);
  if (ec) {
    return make_error(ErrorCode::kIo, "terrain cache folder " + *dir + " cannot be created (" + ec.message() +
                                          "); set [terrain] cache_dir or SVS_CACHE_DIR, or --terrain-mesh grid");
  }
  // The path names the file; prep's fingerprint (content CRC) decides whether it is up to date.
  const std::filesystem::path dem(terrain.dem);
  const std::string absolute = std::filesystem::absolute(dem, ec).lexically_normal().string();
  char hash[16];
  std::snprintf(hash, sizeof hash, "%08x", terrain::crc32_of(absolute.data(), absolute.size()));
  const std::string pyramid = (std::filesystem::path(*dir) / (dem.stem().string() + "-" + hash + ".svsp")).string();
  terrain::PrepOptions options;
  options.read.assume_latlon = terrain.assume_latlon;
  options.cancelled = [] { return stop_requested() != 0; };
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  if (terminal) options.progress = draw_bar;
  auto summary = terrain::prep_terrain({terrain.dem}, pyramid, options);
  if (!summary) return make_error(summary.error().code, "terrain pyramid of " + terrain.dem + ": " + summary.error().message);
  if (summary->cancelled) {
    return make_error(ErrorCode::kIo, "terrain pyramid of " + terrain.dem + ": stopped by " +
                                          std::string(stop_signal_name()) + " before it was written");
  }
  if (summary->bad_tiles > 0) {
    spdlog::warn("terrain cache {} had {} bad tiles (the first: {}): rebuilt", pyramid, summary->bad_tiles,
                 summary->first_bad_tile);
  }
  if (summary->up_to_date) {
    spdlog::info("terrain: {} from the cache {} ({} tiles, checked in {:.2f} s)", terrain.dem, pyramid,
                 summary->tiles, summary->seconds);
  } else {
    spdlog::info("terrain: {} prepared into the cache {} ({} tiles in {} levels, {:.2f} s)", terrain.dem, pyramid,
                 summary->tiles, summary->levels, summary->seconds);
  }
  return pyramid;
}

}  // namespace svs::app
