// libFuzzer target: FlightGear generic-protocol lines (sim/flightgear/svs.xml).
#include "svs/datalink/flightgear.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)svs::datalink::flightgear_decode({data, size});
  return 0;
}
