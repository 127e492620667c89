// Fuzz target: the tracker config loader (host/files/config_file.hpp), as `track --config` uses it: over the
// defaults, and over the papers' preset as gasweep starts it.
#include "dualeye/config.hpp"
#include "host/files/config_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dualeye;
  const std::string path = fuzz::write_input("cfg.yml", fuzz::bytes_of(data, size));
  fuzz::expect_bad_input([&] { load_config(path); });
  fuzz::expect_bad_input([&] { load_config(path, papers_tracker_config()); });
  return 0;
}
