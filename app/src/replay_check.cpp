#include "svs/app/replay_check.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "svs/app/scenario_display.h"
#include "svs/display/frame_clock.h"

namespace svs::app {
namespace fs = std::filesystem;

namespace {

std::set<std::string> frame_files(const std::string& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    // frame-NNNNN.png (not frame-times.png, the plot)
    const bool numbered = n.size() > 10 && n.starts_with("frame-") && n.ends_with(".png") &&
                          std::all_of(n.begin() + 6, n.end() - 4, [](char c) { return c >= '0' && c <= '9'; });
    if (e.is_regular_file() && numbered) out.insert(n);
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = static_cast<std::uint8_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<std::uint8_t>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<std::uint8_t>(bytes[i + 2]);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[v & 63] : '=';
  }
  return out;
}

Result<std::string> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(ErrorCode::kIo, "cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string verdict(const FrameCheck& f) {
  if (!f.has_golden) return "no golden frame";
  if (!f.has_frame) return "not written by the replay";
  if (!f.match.same_size) return "sizes differ";
  return f.match.matches ? "match" : "differs";
}

// Half size: a box filter for the pictures, a max for the difference (one changed pixel must stay visible).
display::Image half(const display::Image& a, bool max_filter) {
  display::Image o;
  o.width = std::max(1, a.width / 2);
  o.height = std::max(1, a.height / 2);
  o.rgba.assign(static_cast<std::size_t>(o.width) * o.height * 4, 255);
  for (int y = 0; y < o.height; ++y) {
    for (int x = 0; x < o.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        int acc = 0;
        for (int dy = 0; dy < 2; ++dy) {
          for (int dx = 0; dx < 2; ++dx) {
            const int sx = std::min(a.width - 1, 2 * x + dx), sy = std::min(a.height - 1, 2 * y + dy);
            const int v = a.rgba[(static_cast<std::size_t>(sy) * a.width + sx) * 4 + c];
            acc = max_filter ? std::max(acc, v) : acc + v;
          }
        }
        o.rgba[(static_cast<std::size_t>(y) * o.width + x) * 4 + c] = static_cast<std::uint8_t>(max_filter ? acc : (acc + 2) / 4);
      }
    }
  }
  return o;
}

Status write_reports(const GoldenReport& r, const display::ImageTolerance& tol) {
  const fs::path dir(r.report_dir);
  std::string j = "{\n  \"golden_dir\": " + display::json_string(r.golden_dir) + ",\n";
  j += "  \"tolerance\": {\"pixel_threshold\": " + json_number(tol.pixel_threshold) + ", \"max_fail_fraction\": " +
       json_number(tol.max_fail_fraction) + ", \"max_mean_error\": " + json_number(tol.max_mean_error) + "},\n";
  j += "  \"frames_compared\": " + std::to_string(r.frames.size()) + ",\n  \"frames_failed\": " + std::to_string(r.failed) + ",\n";
  j += "  \"passed\": " + std::string(r.passed() ? "true" : "false") + ",\n  \"frames\": [";
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const FrameCheck& f = r.frames[i];
    char nums[200];
    std::snprintf(nums, sizeof nums, "\"mean_error\": %.6f, \"max_error\": %.4f, \"fail_fraction\": %.6f", f.match.mean_error,
                  f.match.max_error, f.match.fail_fraction);
    j += std::string(i ? ",\n" : "\n") + "    {\"frame\": " + display::json_string(f.name) + ", \"result\": " +
         display::json_string(verdict(f)) + ", \"passed\": " + (f.passed() ? "true" : "false") + ", " + nums;
    if (!f.side_by_side.empty()) j += ", \"side_by_side\": " + display::json_string(f.side_by_side);
    if (!f.difference.empty()) j += ", \"difference\": " + display::json_string(f.difference);
    j += "}";
  }
  j += "\n  ]\n}\n";
  if (Status s = write_text_file((dir / "report.json").string(), j); !s) return s;

  std::string h =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>svs replay: golden report</title>\n"
      "<style>body{font-family:sans-serif;margin:1.5em;background:#fafafa}table{border-collapse:collapse}"
      "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}td:first-child{text-align:left}"
      ".fail{background:#fdd}.pass{background:#dfd}img{max-width:100%;border:1px solid #888}</style></head><body>\n";
  h += "<h1>" + std::string(r.passed() ? "PASS" : "FAIL") + ": " + std::to_string(r.failed) + " of " +
       std::to_string(r.frames.size()) + " frames differ from the golden frames</h1>\n";
  char tol_line[240];
  std::snprintf(tol_line, sizeof tol_line,
                "<p>Golden frames: %s. A pixel fails when R, G or B differs by more than %.3f; a frame matches when at most "
                "%.2f %% of its pixels fail and its mean error is below %.3f (docs/replay-ci.md).</p>\n",
                html_escape(r.golden_dir).c_str(), tol.pixel_threshold, tol.max_fail_fraction * 100.0, tol.max_mean_error);
  h += tol_line;
  h += "<table><tr><th>frame</th><th>result</th><th>mean error</th><th>max error</th><th>failing pixels %</th></tr>\n";
  for (const FrameCheck& f : r.frames) {
    char row[400];
    std::snprintf(row, sizeof row, "<tr class=\"%s\"><td>%s</td><td>%s</td><td>%.5f</td><td>%.3f</td><td>%.3f</td></tr>\n",
                  f.passed() ? "pass" : "fail", html_escape(f.name).c_str(), verdict(f).c_str(), f.match.mean_error,
                  f.match.max_error, f.match.fail_fraction * 100.0);
    h += row;
  }
  h += "</table>\n";
  // The failing frames' pictures, embedded (the report is one file to attach to a CI run).
  int embedded = 0;
  for (const FrameCheck& f : r.frames) {
    if (f.passed() || f.side_by_side.empty()) continue;
    if (++embedded > 24) {
      h += "<p>(more failing frames: their pictures are in this folder)</p>\n";
      break;
    }
    auto bytes = read_bytes((dir / ("half-" + f.side_by_side)).string());
    if (!bytes) return bytes.error();
    h += "<h2>" + html_escape(f.name) + ": replay | golden | difference x8</h2>\n<img alt=\"" + html_escape(f.name) +
         "\" src=\"data:image/png;base64," + base64(*bytes) + "\">\n";
    std::error_code ec;
    fs::remove(dir / ("half-" + f.side_by_side), ec);
  }
  h += "</body></html>\n";
  return write_text_file((dir / "report.html").string(), h);
}

}  // namespace

Result<GoldenReport> check_against_golden(const std::string& out_dir, const std::string& golden_dir,
                                          const display::ImageTolerance& tolerance) {
  std::error_code ec;
  if (!fs::is_directory(golden_dir, ec)) {
    return make_error(ErrorCode::kIo, "--golden: no folder " + golden_dir + " (make one with --update-golden)");
  }
  GoldenReport r;
  r.golden_dir = golden_dir;
  r.report_dir = (fs::path(out_dir) / "golden").string();
  fs::create_directories(r.report_dir, ec);
  if (ec) return make_error(ErrorCode::kIo, "cannot create " + r.report_dir + ": " + ec.message());
  const std::set<std::string> mine = frame_files(out_dir), golden = frame_files(golden_dir);
  std::set<std::string> all = mine;
  all.insert(golden.begin(), golden.end());
  for (const std::string& name : all) {
    FrameCheck f;
    f.name = name;
    f.has_frame = mine.contains(name);
    f.has_golden = golden.contains(name);
    if (f.has_frame && f.has_golden) {
      auto a = display::read_image_rgba((fs::path(out_dir) / name).string());
      if (!a) return a.error();
      auto b = display::read_image_rgba((fs::path(golden_dir) / name).string());
      if (!b) return b.error();
      f.match = display::compare_images(*a, *b, tolerance);
      if (!f.match.matches && f.match.same_size) {
        const std::string stem = name.substr(0, name.size() - 4);
        f.side_by_side = stem + "-side-by-side.png";
        f.difference = stem + "-difference.png";
        const display::Image diff = display::amplified_difference(*a, *b);
        const fs::path d(r.report_dir);
        if (Status s = display::write_image((d / f.difference).string(), diff); !s) return s.error();
        if (Status s = display::write_image((d / f.side_by_side).string(), display::side_by_side(*a, *b, diff)); !s) return s.error();
        // The report embeds a half-size copy (removed once embedded).
        const display::Image small = display::side_by_side(half(*a, false), half(*b, false), half(diff, true));
        if (Status s = display::write_image((d / ("half-" + f.side_by_side)).string(), small); !s) return s.error();
      }
    }
    r.failed += !f.passed();
    r.frames.push_back(std::move(f));
  }
  std::stable_sort(r.frames.begin(), r.frames.end(), [](const FrameCheck& a, const FrameCheck& b) { return !a.passed() && b.passed(); });
  if (Status s = write_reports(r, tolerance); !s) return s.error();
  return r;
}

Result<std::size_t> update_golden(const std::string& out_dir, const std::string& golden_dir) {
  std::error_code ec;
  fs::create_directories(golden_dir, ec);
  if (ec) return make_error(ErrorCode::kIo, "cannot create " + golden_dir + ": " + ec.message());
  if (fs::equivalent(out_dir, golden_dir, ec)) return make_error(ErrorCode::kConfig, "--golden names the --out folder: give the golden frames their own");
  const std::set<std::string> mine = frame_files(out_dir);
  if (mine.empty()) return make_error(ErrorCode::kIo, "--update-golden: the replay wrote no frame to accept");
  for (const std::string& old : frame_files(golden_dir)) {
    if (!mine.contains(old) && !fs::remove(fs::path(golden_dir) / old, ec)) {
      return make_error(ErrorCode::kIo, "cannot remove " + (fs::path(golden_dir) / old).string() + ": " + ec.message());
    }
  }
  for (const std::string& name : mine) {
    fs::copy_file(fs::path(out_dir) / name, fs::path(golden_dir) / name, fs::copy_options::overwrite_existing, ec);
    if (ec) return make_error(ErrorCode::kIo, "cannot copy " + name + " to " + golden_dir + ": " + ec.message());
  }
  return mine.size();
}

Result<std::vector<double>> read_render_samples(const std::string& path) {
  auto text = read_bytes(path);
  if (!text) return make_error(ErrorCode::kIo, "--baseline: cannot read " + path);
  // Only this one array is read: the stats.json this program writes.
  const std::string key = "\"render_ms_samples\"";
  const std::size_t at = text->find(key);
  const std::size_t open = at == std::string::npos ? at : text->find('[', at + key.size());
  const std::size_t close = open == std::string::npos ? open : text->find(']', open);
  if (close == std::string::npos) {
    return make_error(ErrorCode::kFormat, "--baseline: " + path + " has no render_ms_samples (a stats.json of svs replay)");
  }
  std::vector<double> out;
  const char* p = text->c_str() + open + 1;
  const char* end = text->c_str() + close;
  while (p < end) {
    char* next = nullptr;
    const double v = std::strtod(p, &next);
    if (next == p) {
      ++p;  // a separator
      continue;
    }
    if (!std::isfinite(v) || v < 0.0) return make_error(ErrorCode::kFormat, "--baseline: " + path + ": a render time that is not a time");
    out.push_back(v);
    p = next;
  }
  if (out.size() < 10) return make_error(ErrorCode::kFormat, "--baseline: " + path + " has " + std::to_string(out.size()) + " samples (at least 10 needed)");
  return out;
}

TimingCheck compare_timing(const std::vector<double>& samples, const std::vector<double>& baseline, double tolerance) {
  TimingCheck c;
  c.samples = samples.size();
  c.baseline_samples = baseline.size();
  c.tolerance = tolerance;
  if (samples.empty() || baseline.empty()) return c;
  c.median_ms = display::percentile(samples, 50.0);
  c.baseline_median_ms = display::percentile(baseline, 50.0);
  c.ratio = c.baseline_median_ms > 0.0 ? c.median_ms / c.baseline_median_ms : 1.0;
  // Bootstrap: resample both sets, 1000 times, seeded (the same inputs give the same verdict).
  std::mt19937_64 rng(20261218);
  std::vector<double> ratios, a(samples.size()), b(baseline.size());
  std::uniform_int_distribution<std::size_t> pick_a(0, samples.size() - 1), pick_b(0, baseline.size() - 1);
  for (int i = 0; i < 1000; ++i) {
    for (double& v : a) v = samples[pick_a(rng)];
    for (double& v : b) v = baseline[pick_b(rng)];
    const double mb = display::percentile(b, 50.0);
    if (mb > 0.0) ratios.push_back(display::percentile(a, 50.0) / mb);
  }
  if (!ratios.empty()) {
    c.ratio_low = display::percentile(ratios, 2.5);
    c.ratio_high = display::percentile(ratios, 97.5);
  }
  c.regression = c.ratio_low > 1.0 + tolerance;
  return c;
}

}  // namespace svs::app
