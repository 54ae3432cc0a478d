// svs/app/recording.h — a recording folder (docs/replay-ci.md): what
// `svs record` writes and `svs replay RECORDING` reads.
//
//   manifest.toml   the streams (protocol, port or interface, file), program
//                   version, start time, and the files the display used, with
//                   their sizes and CRC-32s
//   display.toml    the display's effective configuration (`svs config`), with
//                   file paths relative to the folder
//   udp.pcap        every UDP datagram as received (pcap, raw IP)
//   can.log         every CAN frame (candump log)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "svs/app/config.h"
#include "svs/core/result.h"
#include "svs/datalink/protocol.h"
#include "svs/sim/simulator.h"

namespace svs::app {

inline constexpr int kRecordingFormat = 1;

struct RecordedStream {
  datalink::Protocol protocol = datalink::Protocol::kXPlane;
  bool can = false;
  std::uint16_t port = 0;   // UDP: the destination port it was received on
  std::string interface;    // CAN: the interface
  std::string file;         // udp.pcap or can.log, relative to the folder
};

// A file the display read (DEM, geoid, pyramid, weather, runways, track).
struct RecordedFile {
  std::string key;    // the configuration key naming it, e.g. "terrain.dem"
  std::string path;   // as display.toml names it (relative to the folder, or absolute)
  std::uint64_t bytes = 0;
  std::uint32_t crc32 = 0;
};

struct RecordingManifest {
  int format = kRecordingFormat;
  std::string program;      // "svs 0.1.0"
  std::string started_utc;  // ISO 8601
  std::int64_t started_unix_us = 0;
  double duration_s = 0.0;
  std::uint64_t udp_datagrams = 0, can_frames = 0;
  std::vector<RecordedStream> streams;
  std::vector<RecordedFile> files;
};

// Size and CRC-32 of a file; an error names it.
Result<RecordedFile> describe_file(const std::string& key, const std::string& path);

// Writes manifest.toml and display.toml into dir (paths in display.toml made
// relative to dir, so a recording committed next to its data replays anywhere).
Status write_recording(const std::string& dir, RecordingManifest manifest, const Config& cfg);

// What `svs replay` delivers: every message at its time from the first (t = 0).
struct Recording {
  std::string name;  // the folder's or file's name
  RecordingManifest manifest;
  std::optional<Config> display;  // display.toml, if the recording has one
  std::vector<sim::Outgoing> messages;  // sorted by t_s
  std::vector<double> period_s;         // per stream: the median interval between its messages
  std::uint64_t skipped = 0;            // capture records that were not a recorded stream's datagram
  std::string skipped_detail;           // why, in one line ("12 not UDP, 3 to other ports")
};

struct RecordingSource {
  std::string path;                 // a folder with manifest.toml, a .pcap/.pcapng, or a candump log
  std::vector<std::string> udp;     // PROTO:PORT: what a bare capture's ports carry (overrides the manifest's)
  std::string can;                  // PROTO[:IFACE]: what a bare candump log carries
};

// Reads the recording; `base` is the display configuration display.toml is
// loaded over (defaults and --config), its file paths resolved against the folder.
Result<Recording> load_recording(const RecordingSource& source, const Config& base);

// Every file the manifest names against the one the replay's configuration
// uses for the same key: same size and CRC-32, or an error saying which differs.
Status verify_recorded_files(const RecordingManifest& manifest, const Config& cfg);

}  // namespace svs::app
