// libFuzzer target: CAN frames (first byte: dlc + flags, then 4 id bytes, 8 data
// bytes) through the CANaerospace and CAN-FIX decoders.
#include <cstring>

#include "svs/datalink/canaerospace.h"
#include "svs/datalink/canfix.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace svs::datalink;
  static CanasSequence sequence;
  if (size < 5) return 0;
  CanFrame f;
  f.dlc = data[0] & 0x0F;  // up to 15: decoders must reject > 8
  f.extended = (data[0] & 0x10) != 0;
  f.remote = (data[0] & 0x20) != 0;
  f.id = (static_cast<std::uint32_t>(data[1]) << 24 | static_cast<std::uint32_t>(data[2]) << 16 |
          static_cast<std::uint32_t>(data[3]) << 8 | data[4]) & (f.extended ? 0x1FFFFFFFu : 0x7FFu);
  std::memcpy(f.data.data(), data + 5, std::min<std::size_t>(8, size - 5));
  if (auto m = canas_decode(f)) (void)sequence.update(m->message_id, m->message_code);
  (void)canfix_decode(f);
  return 0;
}
