// svs — the synthetic vision display program.
//
//   svs                     built-in demo: scripted flight over procedural terrain
//   svs render [options]    one frame to a PNG
//   svs run [options]       fixed-rate loop (headless, --window or --kms)
//   svs gallery [options]   one PNG per rendering method (docs/rendering.md)
//   svs config [options]    print the effective configuration as TOML
//   svs bench [SCENARIO...] real-time frame-budget benchmark (docs/bench.md)
//   svs soak --minutes N    the display with a live, faulty datalink for a long run (docs/soak.md)
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "svs/app/bench.h"
#include "svs/app/commands.h"
#include "svs/app/monitor.h"
#include "svs/app/record.h"
#include "svs/app/session.h"
#include "svs/app/soak.h"
#include "svs/app/weather_command.h"
#include "svs/app/scenario_commands.h"
#include "svs/app/prep.h"
#include "svs/app/config.h"
#include "svs/app/terrain_pose.h"

namespace {

struct CommonOptions {
  std::string config_path;
  std::string size;
  std::map<std::string, std::string> values;  // flag -> text, only those given
  bool window = false;
  bool kms = false;
  bool hold = false;
  bool verbose = false;
};

void add_common(CLI::App* cmd, CommonOptions& o) {
  cmd->add_option("--config", o.config_path, "TOML configuration file (flags override it)");
  cmd->add_option("--size", o.size, "image size WIDTHxHEIGHT, e.g. 1024x768");
  for (const auto& f : svs::app::config_fields()) {
    if (f.flag.empty() || f.flag == "output") continue;
    cmd->add_option("--" + f.flag, o.values[f.flag], f.help + " (" + f.expected + ")");
  }
  cmd->add_flag("-v,--verbose", o.verbose, "log more");
}

// Applies the config file, then the flags, in that order.
bool build_config(const CommonOptions& o, svs::app::Config& cfg, CLI::App* cmd) {
  if (!o.config_path.empty()) {
    if (svs::Status s = svs::app::load_config_file(o.config_path, cfg); !s) {
      std::fprintf(stderr, "svs: error: %s\n", s.error().message.c_str());
      return false;
    }
    cfg.source_path = o.config_path;
  }
  for (const auto& [flag, text] : o.values) {
    if (cmd->count("--" + flag) == 0) continue;
    if (svs::Status s = svs::app::set_config_value(cfg, flag, text); !s) {
      std::fprintf(stderr, "svs: error: %s\n", s.error().message.c_str());
      return false;
    }
  }
  if (svs::Status s = svs::app::apply_size_option(cfg, o.size); !s) {
    std::fprintf(stderr, "svs: error: %s\n", s.error().message.c_str());
    return false;
  }
  if (o.window) cfg.run.window = true;
  if (o.kms) cfg.display.platform = svs::app::DisplayPlatform::kKms;
  if (o.hold) cfg.run.scripted_flight = false;
  spdlog::set_level(o.verbose ? spdlog::level::debug : spdlog::level::warn);
  // Terrain given but no camera position: look at the terrain, not at the default pose's Alps.
  if (svs::Status s = svs::app::choose_pose_on_terrain(cfg); !s) {
    std::fprintf(stderr, "svs: error: %s\n", s.error().message.c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // Log lines (tile errors, missed deadlines, cautions) go to stderr: stdout
  // carries each command's own output (summaries, tables, TOML) only.
  spdlog::set_default_logger(
      std::make_shared<spdlog::logger>("", std::make_shared<spdlog::sinks::stderr_color_sink_mt>()));
  CLI::App app{"SVS — synthetic vision display. Without a command: the built-in demo "
               "(scripted flight over procedural terrain, frames + timing in svs-out/)."};
  app.require_subcommand(0, 1);
  CommonOptions demo_opts, render_opts, run_opts, config_opts;

  CLI::App* render = app.add_subcommand("render", "render one frame to a PNG");
  add_common(render, render_opts);
  std::string output;
  render->add_option("-o,--output", output, "output image (.png)");

  CLI::App* run = app.add_subcommand("run", "fixed-rate frame loop (headless unless --window or --kms)");
  add_common(run, run_opts);
  run->add_flag("--window", run_opts.window, "draw into an X11 window (DISPLAY)");
  run->add_flag("--kms", run_opts.kms,
                "full screen on a DRM/KMS display, no X server ([display] platform = \"kms\"; --connector, --mode; "
                "README \"Running on a board\")");
  run->add_flag("--hold", run_opts.hold, "hold the camera pose instead of flying the scripted path");

  CLI::App* gallery = app.add_subcommand("gallery", "render every rendering method's gallery image into a folder");
  CommonOptions gallery_opts;
  add_common(gallery, gallery_opts);
  std::string gallery_dir = "gallery";
  gallery->add_option("--out", gallery_dir, "output folder (created)");

  CLI::App* config = app.add_subcommand("config", "print the effective configuration as TOML");
  add_common(config, config_opts);
  bool markdown = false;
  config->add_flag("--markdown", markdown, "print the reference table of every key instead (docs/config.md)");

  svs::app::PrepArgs prep_args;
  CLI::App* prep = svs::app::add_prep_command(app, prep_args);

  svs::app::add_monitor_command(app);
  svs::app::add_record_command(app);
  svs::app::add_weather_command(app);
  svs::app::add_replay_command(app);
  svs::app::add_sim_command(app);
  svs::app::add_bench_command(app);
  svs::app::add_soak_command(app);

  CLI11_PARSE(app, argc, argv);

  if (prep->parsed()) return svs::app::command_prep(prep_args);

  svs::app::Config cfg;
  if (render->parsed()) {
    if (!build_config(render_opts, cfg, render)) return 2;
    if (!output.empty()) cfg.render_output = output;
    return svs::app::command_render(cfg);
  }
  if (run->parsed()) {
    if (!build_config(run_opts, cfg, run)) return 2;
    return svs::app::command_run(cfg);
  }
  if (gallery->parsed()) {
    if (!build_config(gallery_opts, cfg, gallery)) return 2;
    return svs::app::command_gallery(cfg, gallery_dir);
  }
  if (config->parsed()) {
    if (!build_config(config_opts, cfg, config)) return 2;
    std::fputs(markdown ? svs::app::config_reference_markdown().c_str() : svs::app::config_to_toml(cfg).c_str(),
               stdout);
    return 0;
  }
  spdlog::set_level(spdlog::level::warn);
  std::printf("svs: built-in demo — scripted flight over procedural terrain (see README)\n");
  return svs::app::command_run(cfg);
}
