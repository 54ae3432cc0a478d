// libFuzzer target: our weather datagrams, reassembly, and product decoding.
// The input is split into datagrams at each "SVWX" marker.
#include <cstring>

#include "svs/datalink/weather.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace svs::datalink;
  const std::span<const std::uint8_t> in(data, size);
  WeatherReassembler r(2);
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= size; ++i) {
    if (i == size || (i + 4 <= size && std::memcmp(data + i, "SVWX", 4) == 0)) {
      auto chunk = weather_decode_chunk(in.subspan(begin, i - begin));
      if (chunk) {
        auto done = r.add(*chunk);
        if (done && done->has_value()) {
          const auto& p = **done;
          if (p.kind == WeatherKind::kGrid) (void)weather_decode_grid(p.payload, p.sequence);
          else (void)weather_decode_hazards(p.payload, p.sequence);
        }
      }
      begin = i;
    }
  }
  (void)weather_decode_grid(in, 0);
  (void)weather_decode_hazards(in, 0);
  return 0;
}
