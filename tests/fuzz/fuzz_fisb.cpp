// libFuzzer target: UAT uplink payloads -> FIS-B APDUs -> NEXRAD blocks, and dump978 lines.
#include <string_view>

#include "svs/datalink/fisb.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace svs::datalink;
  const std::span<const std::uint8_t> in(data, size);
  (void)uat_uplink_nexrad(in);
  if (auto apdu = fisb_decode_apdu(in)) (void)nexrad_decode_block(*apdu);
  (void)dump978_parse_line(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
