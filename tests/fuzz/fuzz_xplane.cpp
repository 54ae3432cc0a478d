// libFuzzer target: X-Plane DATA datagrams.
#include "svs/datalink/xplane.h"

#include "ingest_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)svs::datalink::xplane_decode({data, size});
  svs::fuzz::through_ingest(svs::datalink::Protocol::kXPlane, {data, size});
  return 0;
}
