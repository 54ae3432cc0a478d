// The interactive prototype window end to end: `svs run --window` under Xvfb,
// driven by synthetic key events from xdotool (XSendEvent to the window), the
// window read back from the X server after each key: a method toggled changes
// the frame and toggled back restores it, declutter changes it, "s" saves the
// configuration, "q" quits.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

#include "image_compare.h"
#include "test_data.h"
#include "x11_screenshot.h"

extern char** environ;

using namespace svs;
using namespace svs::test;
using namespace std::chrono_literals;

namespace {

constexpr int kWidth = 320, kHeight = 240;

bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d != nullptr && *d != '\0';
}

std::string run_capture(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
    pclose(p);
  }
  return out;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The svs program in its own process, stdout and stderr to a file.
struct Svs {
  pid_t pid = -1;
  std::string log;
  ~Svs() {
    if (pid > 0) {
      kill(pid, SIGTERM);
      waitpid(pid, nullptr, 0);
    }
  }
  bool start(const std::vector<std::string>& args, const std::string& log_path) {
    log = log_path;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    return rc == 0;
  }
  // Exit status, or -1 when it has not exited within the time.
  int wait_exit(std::chrono::milliseconds limit) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < until) {
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) {
        pid = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(50ms);
    }
    return -1;
  }
};

// Polls the window until pred holds for its frame (or the time runs out); returns the last frame.
display::Image frame_when(std::uint64_t window, const std::function<bool(const display::Image&)>& pred,
                          std::chrono::milliseconds limit = 8s) {
  const auto until = std::chrono::steady_clock::now() + limit;
  display::Image img;
  do {
    img = screenshot(window, kWidth, kHeight);
    if (img.width == kWidth && pred(img)) return img;
    std::this_thread::sleep_for(100ms);
  } while (std::chrono::steady_clock::now() < until);
  return img;
}

bool same(const display::Image& a, const display::Image& b) { return compare_images(a, b).matches; }

// Pixels where any channel differs by more than 40 of 255.
// Pixels where some channel differs by more than by (of 255).
int changed_pixels(const display::Image& a, const display::Image& b, int by = 40) {
  if (a.rgba.size() != b.rgba.size()) return 1 << 30;
  int n = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size(); i += 4) {
    bool d = false;
    for (std::size_t c = 0; c < 3; ++c) d |= std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])) > by;
    n += d;
  }
  return n;
}

}  // namespace

TEST(InteractiveWindow, SyntheticKeysToggleAMethodStepDeclutterSaveAndQuit) {
  if (!have_display()) {
    if (running_on_ci()) FAIL() << "DISPLAY not set on CI: scripts/test.sh starts Xvfb";
    GTEST_SKIP() << "no DISPLAY: run under Xvfb (scripts/test.sh does)";
  }
  if (std::system("command -v xdotool >/dev/null 2>&1") != 0) {
    if (running_on_ci()) FAIL() << "xdotool missing on CI: scripts/setup.sh installs it";
    GTEST_SKIP() << "xdotool not installed (scripts/setup.sh)";
  }
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("svs_interactive_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string config = (dir / "window.toml").string();
  // Built-in terrain, the camera held (no scripted flight): the frame is still
  // until a key changes something. A slow rate, no DISPLAY caution and no
  // degrade policy (its scene-scale controller would redraw the scene smaller),
  // so that frames over budget (ASan, a loaded machine) do not change it either.
  std::ofstream(config) << "[view]\nwidth_px = 320\nheight_px = 240\n[run]\nrate_hz = 5.0\nframes = 100000\n"
                           "caution_after_misses = 100000\ncapture_every = 0\nscripted_flight = false\noutput_dir = \""
                        << dir.string() << "\"\n[degrade]\nenabled = false\n";
  Svs svs;
  ASSERT_TRUE(svs.start({SVS_BINARY, "run", "--window", "--config", config}, (dir / "svs.log").string()));

  // The window: _NET_WM_PID names the process that owns it.
  const std::string found =
      run_capture("timeout 30 xdotool search --sync --pid " + std::to_string(svs.pid) + " 2>/dev/null | head -1");
  ASSERT_FALSE(found.empty()) << "no window for svs (log: " << read_all(svs.log) << ")";
  const std::uint64_t window = std::stoull(found);
  const std::string window_id = std::to_string(window);
  auto press = [&](const char* k) { return std::system(("xdotool key --window " + window_id + " " + k + " 2>/dev/null").c_str()); };

  const display::Image first = frame_when(window, [](const display::Image& i) { return mean_brightness(i) > 20.0; }, 30s);
  ASSERT_GT(mean_brightness(first), 20.0) << "no frame on screen";
  // The terrain coverage of a frame annunciates from the next (TERRAIN PARTIAL
  // here, the sea beyond the built-in terrain): a few frames later the view is still.
  std::this_thread::sleep_for(1500ms);
  const display::Image start = frame_when(window, [](const display::Image& i) { return mean_brightness(i) > 20.0; }, 30s);
  const display::Image settled = frame_when(window, [&](const display::Image& i) { return same(i, start); });
  ASSERT_TRUE(same(settled, start)) << "the held view is not still";

  // Edges off: the frame changes; on again: it comes back.
  ASSERT_EQ(press("2"), 0);
  const display::Image no_edges = frame_when(window, [&](const display::Image& i) { return !same(i, start); });
  EXPECT_FALSE(same(no_edges, start)) << "toggling edges did not change the frame: " << compare_images(no_edges, start);
  ASSERT_EQ(press("2"), 0);
  const display::Image back = frame_when(window, [&](const display::Image& i) { return same(i, start); });
  EXPECT_TRUE(same(back, start)) << "edges on again: " << compare_images(back, start);

  // Declutter two steps (full -> reduced -> minimal): the grid, heading marks and minor ladder go, DCLTR 2 shows.
  ASSERT_EQ(press("d"), 0);
  ASSERT_EQ(press("d"), 0);
  // The grid is dark at 40 % (docs/symbology.md, colour table): its lines differ from the
  // terrain by ~25-45 levels, so changes are counted from 20 up.
  const display::Image minimal = frame_when(window, [&](const display::Image& i) { return changed_pixels(i, start, 20) > 800; });
  EXPECT_GT(changed_pixels(minimal, start, 20), 800);
  std::printf("declutter to minimal: %d pixels changed by more than 20, %d by more than 40\n", changed_pixels(minimal, start, 20),
              changed_pixels(minimal, start));

  // Save: the config file now holds the minimal declutter level; quit.
  ASSERT_EQ(press("s"), 0);
  for (int i = 0; i < 50 && read_all(config).find("declutter = \"minimal\"") == std::string::npos; ++i) {
    std::this_thread::sleep_for(100ms);
  }
  EXPECT_NE(read_all(config).find("declutter = \"minimal\""), std::string::npos) << read_all(config);
  ASSERT_EQ(press("q"), 0);
  EXPECT_EQ(svs.wait_exit(15s), 0);
  const std::string log = read_all(svs.log);
  EXPECT_NE(log.find("edges off"), std::string::npos) << log;
  EXPECT_NE(log.find("edges on"), std::string::npos) << log;
  EXPECT_NE(log.find("declutter reduced"), std::string::npos) << log;
  EXPECT_NE(log.find("declutter minimal"), std::string::npos) << log;
  EXPECT_NE(log.find("save " + config), std::string::npos) << log;
  std::filesystem::remove_all(dir);
}
