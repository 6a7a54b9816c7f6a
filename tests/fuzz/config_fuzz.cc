// libFuzzer target: the YAML config reader (exec/app/config/) on arbitrary text. It must return
// a status, never throw or crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "exec/app/config/config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  toponav::app::Config config;
  (void)toponav::app::ParseConfig(std::string(reinterpret_cast<const char*>(data), size),
                                  "fuzz.yaml", &config);
  return 0;
}
