#include "svs/datalink/candump.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>

namespace svs::datalink {

namespace {

bool parse_hex(std::string_view s, std::uint32_t& out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out, 16);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

Decoded<CandumpRecord> candump_parse_line(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
  if (line.size() < 4 || line[0] != '(') return decode_failure(DecodeError::kBadText, "candump: line does not start with '(timestamp)'");
  const auto close = line.find(')');
  if (close == std::string_view::npos) return decode_failure(DecodeError::kBadText, "candump: no ')' after the timestamp");
  const std::string_view ts = line.substr(1, close - 1);
  const auto dot = ts.find('.');
  if (dot == std::string_view::npos || ts.size() - dot - 1 != 6) {
    return decode_failure(DecodeError::kBadText, "candump: timestamp must be SECONDS.MICROSECONDS (6 digits)");
  }
  std::int64_t sec = 0, usec = 0;
  auto r1 = std::from_chars(ts.data(), ts.data() + dot, sec);
  auto r2 = std::from_chars(ts.data() + dot + 1, ts.data() + ts.size(), usec);
  if (r1.ec != std::errc() || r1.ptr != ts.data() + dot || r2.ec != std::errc() || r2.ptr != ts.data() + ts.size() || sec < 0 ||
      sec > 100000000000LL) {
    return decode_failure(DecodeError::kBadText, "candump: timestamp is not a number");
  }
  CandumpRecord rec;
  rec.time_us = sec * 1000000 + usec;
  std::string_view rest = line.substr(close + 1);
  if (rest.empty() || rest[0] != ' ') return decode_failure(DecodeError::kBadText, "candump: no interface after the timestamp");
  rest.remove_prefix(1);
  const auto sp = rest.find(' ');
  if (sp == std::string_view::npos || sp == 0 || sp > 15) return decode_failure(DecodeError::kBadText, "candump: no interface name");
  rec.interface = std::string(rest.substr(0, sp));
  const std::string_view frame = rest.substr(sp + 1);
  const auto hash = frame.find('#');
  if (hash == std::string_view::npos) return decode_failure(DecodeError::kBadText, "candump: no '#' in the frame");
  const std::string_view id = frame.substr(0, hash);
  std::string_view data = frame.substr(hash + 1);
  if (!data.empty() && data[0] == '#') return decode_failure(DecodeError::kUnsupported, "candump: CAN FD frame");
  std::uint32_t idv = 0;
  if (!parse_hex(id, idv)) return decode_failure(DecodeError::kBadText, "candump: id is not hex");
  if (id.size() == 3) {
    if (idv > 0x7FF) return decode_failure(DecodeError::kOutOfRange, "candump: standard id above 0x7FF");
  } else if (id.size() == 8) {
    if (idv > 0x1FFFFFFF) return decode_failure(DecodeError::kOutOfRange, "candump: extended id above 0x1FFFFFFF");
    rec.frame.extended = true;
  } else {
    return decode_failure(DecodeError::kBadText, "candump: id must have 3 or 8 hex digits");
  }
  rec.frame.id = idv;
  if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) {
    rec.frame.remote = true;
    if (data.size() == 2 && data[1] >= '0' && data[1] <= '8') rec.frame.dlc = static_cast<std::uint8_t>(data[1] - '0');
    else if (data.size() != 1) return decode_failure(DecodeError::kBadText, "candump: bad remote frame length");
    return rec;
  }
  std::size_t n = 0;
  for (std::size_t i = 0; i < data.size();) {
    if (data[i] == '.') { ++i; continue; }  // cansend accepts '.' separators
    if (i + 1 >= data.size()) return decode_failure(DecodeError::kBadText, "candump: odd number of data digits");
    const int hi = hex_digit(data[i]), lo = hex_digit(data[i + 1]);
    if (hi < 0 || lo < 0) return decode_failure(DecodeError::kBadText, "candump: data is not hex");
    if (n == 8) return decode_failure(DecodeError::kTooLong, "candump: more than 8 data bytes");
    rec.frame.data[n++] = static_cast<std::uint8_t>((hi << 4) | lo);
    i += 2;
  }
  rec.frame.dlc = static_cast<std::uint8_t>(n);
  return rec;
}

std::string candump_format_line(const CandumpRecord& r) {
  char head[64];
  std::snprintf(head, sizeof head, "(%lld.%06lld) ", static_cast<long long>(r.time_us / 1000000),
                static_cast<long long>(r.time_us % 1000000));
  std::string s = head;
  s += r.interface;
  char id[16];
  if (r.frame.extended) std::snprintf(id, sizeof id, " %08X#", r.frame.id & 0x1FFFFFFFu);
  else std::snprintf(id, sizeof id, " %03X#", r.frame.id & 0x7FFu);
  s += id;
  if (r.frame.remote) {
    s += 'R';
    return s;
  }
  static const char* kHex = "0123456789ABCDEF";
  for (std::size_t i = 0; i < r.frame.dlc && i < 8; ++i) {
    s += kHex[r.frame.data[i] >> 4];
    s += kHex[r.frame.data[i] & 15];
  }
  return s;
}

Result<CandumpReader> CandumpReader::open(const std::string& path) {
  std::ifstream in(path);
  if (!in) return make_error(ErrorCode::kIo, "candump: cannot open " + path);
  return CandumpReader(std::move(in));
}

std::optional<Decoded<CandumpRecord>> CandumpReader::next() {
  std::string line;
  while (std::getline(in_, line)) {
    ++line_;
    if (line.empty() || line[0] == '#') continue;
    auto r = candump_parse_line(line);
    if (!r) return Decoded<CandumpRecord>(decode_failure(r.error().kind, "line " + std::to_string(line_) + ": " + r.error().detail));
    return r;
  }
  return std::nullopt;
}

Result<CandumpWriter> CandumpWriter::open(const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) return make_error(ErrorCode::kIo, "candump: cannot create " + path);
  return CandumpWriter(std::move(out), path);
}

Status CandumpWriter::write(const CandumpRecord& r) {
  errno = 0;
  out_ << candump_format_line(r) << '\n';
  if (!out_) return make_error(ErrorCode::kIo, "candump: writing " + path_ + ": " + (errno != 0 ? std::strerror(errno) : "write error"));
  return {};
}

Status CandumpWriter::flush() {
  errno = 0;
  out_.flush();
  if (!out_) return make_error(ErrorCode::kIo, "candump: writing " + path_ + ": " + (errno != 0 ? std::strerror(errno) : "write error"));
  return {};
}

}  // namespace svs::datalink
