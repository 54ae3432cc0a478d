// Private: byte-order helpers shared by the codecs.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace svs::datalink::detail {

inline std::uint16_t be16(const std::uint8_t* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }
inline std::uint32_t be24(const std::uint8_t* p) {
  return (static_cast<std::uint32_t>(p[0]) << 16) | (static_cast<std::uint32_t>(p[1]) << 8) | p[2];
}
inline std::uint32_t be32(const std::uint8_t* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | p[3];
}
inline std::uint64_t be64(const std::uint8_t* p) {
  return (static_cast<std::uint64_t>(be32(p)) << 32) | be32(p + 4);
}
inline std::uint16_t le16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
inline std::uint32_t le32(const std::uint8_t* p) {
  return p[0] | (static_cast<std::uint32_t>(p[1]) << 8) | (static_cast<std::uint32_t>(p[2]) << 16) |
         (static_cast<std::uint32_t>(p[3]) << 24);
}
inline float f32(std::uint32_t bits) { return std::bit_cast<float>(bits); }
inline double f64(std::uint64_t bits) { return std::bit_cast<double>(bits); }

// Sign-extends the low `bits` bits of v.
inline std::int32_t sign_extend(std::uint32_t v, unsigned bits) {
  const std::uint32_t m = 1u << (bits - 1);
  v &= (1u << bits) - 1u;
  return static_cast<std::int32_t>(v ^ m) - static_cast<std::int32_t>(m);
}

inline void put_be16(std::vector<std::uint8_t>& o, std::uint32_t v) {
  o.push_back(static_cast<std::uint8_t>(v >> 8));
  o.push_back(static_cast<std::uint8_t>(v));
}
inline void put_be24(std::vector<std::uint8_t>& o, std::uint32_t v) {
  o.push_back(static_cast<std::uint8_t>(v >> 16));
  put_be16(o, v & 0xFFFFu);
}
inline void put_be32(std::vector<std::uint8_t>& o, std::uint32_t v) {
  put_be16(o, v >> 16);
  put_be16(o, v & 0xFFFFu);
}
inline void put_be64(std::vector<std::uint8_t>& o, std::uint64_t v) {
  put_be32(o, static_cast<std::uint32_t>(v >> 32));
  put_be32(o, static_cast<std::uint32_t>(v));
}
inline void put_le32(std::vector<std::uint8_t>& o, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) o.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
inline void put_f32_be(std::vector<std::uint8_t>& o, float f) { put_be32(o, std::bit_cast<std::uint32_t>(f)); }
inline void put_f64_be(std::vector<std::uint8_t>& o, double d) { put_be64(o, std::bit_cast<std::uint64_t>(d)); }

// A bounds-checked big-endian reader over a span; `ok()` turns false on overrun.
class BeReader {
 public:
  explicit BeReader(std::span<const std::uint8_t> s) : s_(s) {}
  bool ok() const { return ok_; }
  std::size_t remaining() const { return ok_ ? s_.size() - pos_ : 0; }
  std::uint8_t u8() { return need(1) ? s_[pos_++] : 0; }
  std::uint16_t u16() { if (!need(2)) return 0; auto v = be16(&s_[pos_]); pos_ += 2; return v; }
  std::uint32_t u32() { if (!need(4)) return 0; auto v = be32(&s_[pos_]); pos_ += 4; return v; }
  std::uint64_t u64() { if (!need(8)) return 0; auto v = be64(&s_[pos_]); pos_ += 8; return v; }
  float f32v() { return f32(u32()); }
  double f64v() { return f64(u64()); }

 private:
  bool need(std::size_t n) {
    if (!ok_ || s_.size() - pos_ < n) { ok_ = false; return false; }
    return true;
  }
  std::span<const std::uint8_t> s_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace svs::datalink::detail
