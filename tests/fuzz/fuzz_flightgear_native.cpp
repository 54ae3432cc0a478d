// libFuzzer target: FlightGear native FDM datagrams (FGNetFDM v24, 408 bytes).
#include "svs/datalink/flightgear_native.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto d = svs::datalink::flightgear_native_decode({data, size});
  if (d.ok()) (void)svs::datalink::flightgear_native_state(d.value());
  return 0;
}
