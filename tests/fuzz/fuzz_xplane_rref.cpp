// libFuzzer target: X-Plane RREF replies (and requests, which X-Plane's side
// decodes: the simulator end and the tests use that decoder too).
#include "svs/datalink/xplane_rref.h"

#include "ingest_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)svs::datalink::xplane_rref_decode({data, size});
  (void)svs::datalink::xplane_rref_request_decode({data, size});
  svs::fuzz::through_ingest(svs::datalink::Protocol::kXPlaneRref, {data, size});
  return 0;
}
