// libFuzzer target: a UDP datagram through GDL90 framing, CRC and message decoding.
#include "svs/datalink/gdl90.h"

#include "ingest_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace svs::datalink;
  const std::span<const std::uint8_t> in(data, size);
  for (const auto& slice : gdl90_split(in)) {
    if (!slice.delimited) continue;
    auto raw = gdl90_unframe(slice.bytes);
    if (raw) (void)gdl90_decode_message(*raw);
  }
  (void)gdl90_decode_message(in);  // also the message layer without CRC in the way
  svs::fuzz::through_ingest(svs::datalink::Protocol::kGdl90, {data, size});
  return 0;
}
