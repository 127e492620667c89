// Fuzz target: the marker loader (host/files/marker_file.hpp), as `track --marker` uses it.
#include "host/files/marker_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dualeye;
  const std::string path = fuzz::write_input("marker.yml", fuzz::bytes_of(data, size));
  fuzz::expect_bad_input([&] { load_marker(path); });
  return 0;
}
