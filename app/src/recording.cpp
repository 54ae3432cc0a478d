#include "svs/app/recording.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <toml++/toml.h>

#include "svs/app/datalink_options.h"
#include "svs/app/scenario_display.h"
#include "svs/datalink/candump.h"
#include "svs/datalink/pcap_reader.h"
#include "svs/terrain/pyramid.h"

namespace svs::app {
namespace fs = std::filesystem;

namespace {

struct FileKey {
  const char* key;
  std::string& (*ref)(Config&);
};

// Every configuration key that names an input file the frames depend on.
constexpr FileKey kFileKeys[] = {
    {"terrain.dem", [](Config& c) -> std::string& { return c.terrain.dem; }},
    {"terrain.geoid", [](Config& c) -> std::string& { return c.terrain.geoid; }},
    {"terrain.pyramid", [](Config& c) -> std::string& { return c.terrain.pyramid; }},
    {"weather.file", [](Config& c) -> std::string& { return c.weather_file; }},
    {"runways.file", [](Config& c) -> std::string& { return c.layers.runways_file; }},
    {"trajectory.file", [](Config& c) -> std::string& { return c.layers.trajectory_file; }},
};

std::string toml_quote(const std::string& s) {
  std::ostringstream os;
  os << toml::value<std::string>(s);
  return os.str();
}

// A capture file's first bytes: pcap (either byte order, µs or ns) or pcapng.
bool is_capture_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char m[4] = {};
  if (!in.read(reinterpret_cast<char*>(m), 4)) return false;
  const std::uint32_t le = static_cast<std::uint32_t>(m[0] | (m[1] << 8) | (m[2] << 16) | (m[3] << 24));
  return le == 0xA1B2C3D4u || le == 0xD4C3B2A1u || le == 0xA1B23C4Du || le == 0x4D3CB2A1u || le == 0x0A0D0D0Au;
}

double median_interval(const std::vector<double>& times) {
  if (times.size() < 2) return 0.0;
  std::vector<double> d;
  d.reserve(times.size() - 1);
  for (std::size_t i = 1; i < times.size(); ++i) d.push_back(times[i] - times[i - 1]);
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

Status read_pcap(const std::string& path, const std::vector<RecordedStream>& streams, std::vector<std::pair<std::int64_t, sim::Outgoing>>& out,
                 Recording& rec) {
  auto reader = datalink::PcapReader::open(path);
  if (!reader) return reader.error();
  std::map<std::uint16_t, datalink::Protocol> by_port;
  for (const RecordedStream& s : streams) {
    if (!s.can) by_port[s.port] = s.protocol;
  }
  std::uint64_t other_ports = 0;
  for (;;) {
    auto d = (*reader)->next();
    if (!d) return d.error();
    if (!d->has_value()) break;
    const auto it = by_port.find((*d)->dst_port);
    if (it == by_port.end()) {
      ++other_ports;
      continue;
    }
    sim::Outgoing m;
    m.protocol = it->second;
    m.bytes = std::move((*d)->payload);
    out.emplace_back((*d)->time_us, std::move(m));
  }
  const datalink::PcapSkips& k = (*reader)->skips();
  const std::uint64_t skipped = k.not_udp + k.fragments + k.truncated + other_ports;
  if (skipped > 0) {
    char line[200];
    std::snprintf(line, sizeof line, "%s: %llu not UDP, %llu fragments, %llu truncated, %llu to ports no stream names",
                  fs::path(path).filename().c_str(), static_cast<unsigned long long>(k.not_udp),
                  static_cast<unsigned long long>(k.fragments), static_cast<unsigned long long>(k.truncated),
                  static_cast<unsigned long long>(other_ports));
    rec.skipped_detail += (rec.skipped_detail.empty() ? "" : "; ") + std::string(line);
  }
  rec.skipped += skipped;
  return {};
}

Status read_candump(const std::string& path, const std::vector<RecordedStream>& streams,
                    std::vector<std::pair<std::int64_t, sim::Outgoing>>& out, Recording& rec) {
  auto reader = datalink::CandumpReader::open(path);
  if (!reader) return reader.error();
  std::map<std::string, datalink::Protocol> by_interface;
  const RecordedStream* only = nullptr;
  for (const RecordedStream& s : streams) {
    if (!s.can) continue;
    by_interface[s.interface] = s.protocol;
    only = &s;
  }
  std::uint64_t other = 0;
  while (auto line = reader->next()) {
    if (!*line) {  // a malformed line is a broken recording, not something to skip quietly
      return make_error(ErrorCode::kFormat, path + ":" + std::to_string(reader->line_number()) + ": " + line->error().detail);
    }
    const datalink::CandumpRecord& r = **line;
    auto it = by_interface.find(r.interface);
    // A bare log given with --can PROTO takes every interface in it.
    if (it == by_interface.end() && !(by_interface.size() == 1 && only->interface.empty())) {
      ++other;
      continue;
    }
    sim::Outgoing m;
    m.protocol = it == by_interface.end() ? only->protocol : it->second;
    m.frame = r.frame;
    out.emplace_back(r.time_us, std::move(m));
  }
  if (other > 0) {
    rec.skipped += other;
    rec.skipped_detail += (rec.skipped_detail.empty() ? "" : "; ") + std::to_string(other) + " CAN frames on interfaces no stream names";
  }
  return {};
}

Result<RecordingManifest> parse_manifest(const std::string& path) {
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    return make_error(ErrorCode::kFormat, path + ": " + std::string(e.description()));
  }
  RecordingManifest m;
  m.format = static_cast<int>(t["recording"]["format"].value_or(0));
  if (m.format != kRecordingFormat) {
    return make_error(ErrorCode::kFormat, path + ": recording format " + std::to_string(m.format) + " (this svs reads " +
                                             std::to_string(kRecordingFormat) + ")");
  }
  m.program = t["recording"]["program"].value_or(std::string{});
  m.started_utc = t["recording"]["started_utc"].value_or(std::string{});
  m.started_unix_us = t["recording"]["started_unix_us"].value_or(std::int64_t{0});
  m.duration_s = t["recording"]["duration_s"].value_or(0.0);
  const auto stream_list = [&](const char* kind, bool can) -> Status {
    const toml::array* a = t[kind].as_array();
    if (!a) return {};
    for (const toml::node& n : *a) {
      const toml::table* s = n.as_table();
      if (!s) return make_error(ErrorCode::kFormat, path + ": [[" + kind + "]] entries are tables");
      RecordedStream r;
      r.can = can;
      const std::string proto = (*s)["protocol"].value_or(std::string{});
      const auto p = datalink::protocol_from_name(proto);
      if (!p || datalink::is_can(*p) != can) {
        return make_error(ErrorCode::kFormat, path + ": [[" + kind + "]] protocol '" + proto + "' is not a " +
                                                 (can ? "CAN" : "UDP") + " protocol (" + datalink::protocol_name_list(can) + ")");
      }
      r.protocol = *p;
      const std::int64_t port = (*s)["port"].value_or(std::int64_t{0});
      if (!can && (port < 1 || port > 65535)) return make_error(ErrorCode::kFormat, path + ": [[udp]] " + proto + ": port out of range");
      r.port = static_cast<std::uint16_t>(port);
      r.interface = (*s)["interface"].value_or(std::string{});
      r.file = (*s)["file"].value_or(std::string(can ? "can.log" : "udp.pcap"));
      m.streams.push_back(std::move(r));
    }
    return {};
  };
  if (Status s = stream_list("udp", false); !s) return s.error();
  if (Status s = stream_list("can", true); !s) return s.error();
  if (const toml::array* a = t["file"].as_array()) {
    for (const toml::node& n : *a) {
      const toml::table* f = n.as_table();
      if (!f) continue;
      RecordedFile r;
      r.key = (*f)["key"].value_or(std::string{});
      r.path = (*f)["path"].value_or(std::string{});
      r.bytes = static_cast<std::uint64_t>((*f)["bytes"].value_or(std::int64_t{0}));
      const std::string crc = (*f)["crc32"].value_or(std::string{});
      r.crc32 = static_cast<std::uint32_t>(std::strtoul(crc.c_str(), nullptr, 16));
      m.files.push_back(std::move(r));
    }
  }
  return m;
}

// Streams named on the command line replace the manifest's of their transport.
Status apply_stream_overrides(const RecordingSource& src, RecordingManifest& m, bool has_pcap, bool has_candump) {
  if (!src.udp.empty()) {
    auto eps = parse_udp_list(src.udp, "", false);
    if (!eps) return make_error(ErrorCode::kConfig, "--udp: " + eps.error().message);
    std::erase_if(m.streams, [](const RecordedStream& s) { return !s.can; });
    for (const auto& e : *eps) m.streams.push_back({e.protocol, false, e.port, "", "udp.pcap"});
  }
  if (!src.can.empty()) {
    auto ep = parse_can(src.can, false);
    if (!ep) return make_error(ErrorCode::kConfig, "--can: " + ep.error().message);
    std::erase_if(m.streams, [](const RecordedStream& s) { return s.can; });
    // "PROTO" alone (no interface) takes every frame of the log.
    const bool bare = src.can.find(':') == std::string::npos;
    m.streams.push_back({ep->protocol, true, 0, bare ? "" : ep->interface, "can.log"});
  }
  const bool any_udp = std::any_of(m.streams.begin(), m.streams.end(), [](const RecordedStream& s) { return !s.can; });
  const bool any_can = std::any_of(m.streams.begin(), m.streams.end(), [](const RecordedStream& s) { return s.can; });
  if (has_pcap && !any_udp) {
    return make_error(ErrorCode::kConfig, "a capture file says nothing of what its ports carry: give --udp PROTO:PORT[,...] (e.g. flightgear-native:5500)");
  }
  if (has_candump && !any_can) return make_error(ErrorCode::kConfig, "a candump log needs --can PROTO[:IFACE] (e.g. canaerospace)");
  return {};
}

}  // namespace

Result<RecordedFile> describe_file(const std::string& key, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(ErrorCode::kIo, key + ": cannot read " + path);
  RecordedFile f{key, path, 0, 0};
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    f.crc32 = terrain::crc32_of(buf.data(), n, f.crc32);
    f.bytes += n;
  }
  if (in.bad()) return make_error(ErrorCode::kIo, key + ": read error in " + path);
  return f;
}

Status write_recording(const std::string& dir, RecordingManifest m, const Config& cfg) {
  // display.toml names its files relative to the folder.
  Config rel = cfg;
  const fs::path base = fs::absolute(dir);
  m.files.clear();
  for (const FileKey& k : kFileKeys) {
    std::string& p = k.ref(rel);
    if (p.empty()) continue;
    auto f = describe_file(k.key, p);
    if (!f) return f.error();
    std::error_code ec;
    const fs::path r = fs::relative(fs::absolute(p), base, ec);
    if (!ec && !r.empty()) p = r.string();
    f->path = p;
    m.files.push_back(*f);
  }
  rel.datalink.udp.clear();  // the live ports are the manifest's; a replay makes its own
  rel.datalink.can.clear();
  if (Status s = write_text_file((fs::path(dir) / "display.toml").string(),
                                 "# The display's configuration when this was recorded (svs record); file paths are\n"
                                 "# relative to this folder. svs replay loads it over the defaults and --config.\n" +
                                     config_to_toml(rel));
      !s) {
    return s;
  }
  std::string t = "# svs recording (docs/replay-ci.md): svs replay THIS-FOLDER\n[recording]\n";
  t += "format = " + std::to_string(m.format) + "\n";
  t += "program = " + toml_quote(m.program) + "\n";
  t += "started_utc = " + toml_quote(m.started_utc) + "\n";
  t += "started_unix_us = " + std::to_string(m.started_unix_us) + "\n";
  t += "duration_s = " + json_number(m.duration_s) + "\n";
  t += "udp_datagrams = " + std::to_string(m.udp_datagrams) + "\n";
  t += "can_frames = " + std::to_string(m.can_frames) + "\n";
  for (const RecordedStream& s : m.streams) {
    t += s.can ? "\n[[can]]\n" : "\n[[udp]]\n";
    t += "protocol = " + toml_quote(datalink::to_string(s.protocol)) + "\n";
    t += s.can ? "interface = " + toml_quote(s.interface) + "\n" : "port = " + std::to_string(s.port) + "\n";
    t += "file = " + toml_quote(s.file) + "\n";
  }
  for (const RecordedFile& f : m.files) {
    char crc[16];
    std::snprintf(crc, sizeof crc, "%08x", f.crc32);
    t += "\n[[file]]\nkey = " + toml_quote(f.key) + "\npath = " + toml_quote(f.path) + "\nbytes = " + std::to_string(f.bytes) +
         "\ncrc32 = \"" + crc + "\"\n";
  }
  return write_text_file((fs::path(dir) / "manifest.toml").string(), t);
}

Result<Recording> load_recording(const RecordingSource& src, const Config& base) {
  Recording rec;
  std::error_code ec;
  const bool folder = fs::is_directory(src.path, ec);
  if (!folder && !fs::is_regular_file(src.path, ec)) return make_error(ErrorCode::kIo, "no recording at " + src.path);
  std::vector<std::pair<std::int64_t, sim::Outgoing>> timed;
  if (folder) {
    const fs::path dir(src.path);
    rec.name = fs::absolute(dir).lexically_normal().filename().string();
    if (rec.name.empty()) rec.name = fs::absolute(dir).parent_path().filename().string();
    auto m = parse_manifest((dir / "manifest.toml").string());
    if (!m) return m.error();
    rec.manifest = std::move(*m);
    if (Status s = apply_stream_overrides(src, rec.manifest, false, false); !s) return s.error();
    if (fs::exists(dir / "display.toml")) {
      Config c = base;
      std::ifstream in(dir / "display.toml");
      std::stringstream text;
      text << in.rdbuf();
      if (Status s = load_config_text(text.str(), (dir / "display.toml").string(), c); !s) return s.error();
      // Its paths are the folder's; a --config given to the replay still wins (loaded again over it).
      for (const FileKey& k : kFileKeys) {
        std::string& p = k.ref(c);
        if (!p.empty() && fs::path(p).is_relative()) p = (dir / p).lexically_normal().string();
      }
      if (!base.source_path.empty()) {
        if (Status s = load_config_file(base.source_path, c); !s) return s.error();
      }
      c.source_path = base.source_path;
      rec.display = std::move(c);
    }
    std::map<std::string, bool> read;  // each file once, whichever streams share it
    for (const RecordedStream& s : rec.manifest.streams) {
      if (read[s.file]) continue;
      read[s.file] = true;
      const std::string p = (dir / s.file).string();
      if (Status st = s.can ? read_candump(p, rec.manifest.streams, timed, rec) : read_pcap(p, rec.manifest.streams, timed, rec); !st) {
        return st.error();
      }
    }
  } else {
    rec.name = fs::path(src.path).stem().string();
    const bool pcap = is_capture_file(src.path);
    if (Status s = apply_stream_overrides(src, rec.manifest, pcap, !pcap); !s) return s.error();
    if (Status st = pcap ? read_pcap(src.path, rec.manifest.streams, timed, rec) : read_candump(src.path, rec.manifest.streams, timed, rec);
        !st) {
      return st.error();
    }
  }
  if (timed.empty()) return make_error(ErrorCode::kFormat, src.path + ": no message of a recorded stream in it" +
                                                              (rec.skipped_detail.empty() ? "" : " (" + rec.skipped_detail + ")"));
  std::stable_sort(timed.begin(), timed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::int64_t t0 = timed.front().first;
  std::vector<std::vector<double>> times(rec.manifest.streams.size());
  for (auto& [us, m] : timed) {
    m.t_s = static_cast<double>(us - t0) * 1e-6;
    for (std::size_t i = 0; i < rec.manifest.streams.size(); ++i) {
      if (rec.manifest.streams[i].protocol == m.protocol) times[i].push_back(m.t_s);
    }
    rec.messages.push_back(std::move(m));
  }
  for (const auto& t : times) rec.period_s.push_back(median_interval(t));
  return rec;
}

Status verify_recorded_files(const RecordingManifest& manifest, const Config& cfg) {
  Config c = cfg;
  for (const RecordedFile& recorded : manifest.files) {
    const FileKey* k = nullptr;
    for (const FileKey& fk : kFileKeys) {
      if (recorded.key == fk.key) k = &fk;
    }
    if (!k) continue;  // a key a later version added: nothing to compare it with
    const std::string& now = k->ref(c);
    if (now.empty()) {
      return make_error(ErrorCode::kConfig, "the recording used " + recorded.key + " = " + recorded.path +
                                                " and the replay's configuration has none: frames would not compare");
    }
    auto f = describe_file(recorded.key, now);
    if (!f) return f.error();
    if (f->bytes != recorded.bytes || f->crc32 != recorded.crc32) {
      char line[160];
      std::snprintf(line, sizeof line, " (%llu bytes, CRC-32 %08x) is not the recorded file (%llu bytes, CRC-32 %08x)",
                    static_cast<unsigned long long>(f->bytes), f->crc32, static_cast<unsigned long long>(recorded.bytes),
                    recorded.crc32);
      return make_error(ErrorCode::kConfig, recorded.key + ": " + now + line + ": frames would not compare; give --config naming the right file");
    }
  }
  return {};
}

}  // namespace svs::app
