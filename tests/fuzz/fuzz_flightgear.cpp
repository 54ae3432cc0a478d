// libFuzzer target: FlightGear generic-protocol lines (sim/flightgear/svs.xml).
#include "svs/datalink/flightgear.h"

#include "ingest_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)svs::datalink::flightgear_decode({data, size});
  svs::fuzz::through_ingest(svs::datalink::Protocol::kFlightGear, {data, size});
  return 0;
}
