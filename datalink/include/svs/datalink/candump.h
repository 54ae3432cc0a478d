// svs/datalink/candump.h — can-utils' candump log format, read and written, so
// recordings replay with `canplayer` and with our reader alike:
//   (1436509052.249713) vcan0 123#DEADBEEF      standard id, 3 hex digits
//   (1436509052.249713) vcan0 12345678#0102     extended id, 8 hex digits
//   (1436509052.249713) vcan0 123#R             remote frame
#pragma once

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

#include "svs/core/result.h"
#include "svs/datalink/can_frame.h"
#include "svs/datalink/decode.h"

namespace svs::datalink {

struct CandumpRecord {
  std::int64_t time_us = 0;  // wall-clock microseconds since the Unix epoch
  std::string interface;
  CanFrame frame;
};

Decoded<CandumpRecord> candump_parse_line(std::string_view line);
std::string candump_format_line(const CandumpRecord& r);  // no trailing newline

// Reads a log line by line; malformed lines come back as errors with their number.
class CandumpReader {
 public:
  static Result<CandumpReader> open(const std::string& path);
  // nullopt at end of file.
  std::optional<Decoded<CandumpRecord>> next();
  std::size_t line_number() const { return line_; }

 private:
  explicit CandumpReader(std::ifstream in) : in_(std::move(in)) {}
  std::ifstream in_;
  std::size_t line_ = 0;
};

class CandumpWriter {
 public:
  static Result<CandumpWriter> open(const std::string& path);
  Status write(const CandumpRecord& r);
  // Writes the buffer out; an error names the file.
  Status flush();

 private:
  CandumpWriter(std::ofstream out, std::string path) : out_(std::move(out)), path_(std::move(path)) {}
  std::ofstream out_;
  std::string path_;
};

}  // namespace svs::datalink
