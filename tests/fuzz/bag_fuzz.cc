// libFuzzer target: the ROS 1 bag reader (exec/log/bag_reader.h) on arbitrary bytes: open, then
// read every message. It must stop with a status naming the offset, never throw or crash.
#include <cstddef>
#include <cstdint>

#include "exec/log/bag_reader.h"
#include "tests/fuzz/file_loader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  WithInputFile(data, size, "run.bag", [](const std::string& path) {
    toponav::exec::log::BagReader reader;
    if (!reader.Open(path).ok()) return;
    toponav::exec::log::BagMessage m;
    for (int i = 0; i < 100000 && reader.Next(&m); ++i) {
    }
  });
  return 0;
}
