// svs/datalink/can_frame.h — one classic CAN frame, independent of SocketCAN.
#pragma once

#include <array>
#include <cstdint>

namespace svs::datalink {

struct CanFrame {
  std::uint32_t id = 0;    // 11 bits, or 29 when extended
  bool extended = false;
  bool remote = false;     // RTR
  std::uint8_t dlc = 0;    // 0..8
  std::array<std::uint8_t, 8> data{};
  bool operator==(const CanFrame&) const = default;
};

}  // namespace svs::datalink
