// libFuzzer target: candump log lines.
#include <string_view>

#include "svs/datalink/candump.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace svs::datalink;
  auto r = candump_parse_line(std::string_view(reinterpret_cast<const char*>(data), size));
  if (r) (void)candump_format_line(*r);
  return 0;
}
