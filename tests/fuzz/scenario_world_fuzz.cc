// libFuzzer target: the scenario YAML and the three world formats (map_server YAML + PGM, Moving
// AI .map, BARN .world) on arbitrary bytes; the first byte picks the loader. They must return a
// status, never throw or crash.
#include <cstddef>
#include <cstdint>

#include "hal/sim/scenario_loader.h"
#include "hal/sim/world_loader.h"
#include "tests/fuzz/file_loader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  using toponav::hal::sim::World;
  static const char* const kNames[] = {"s.yaml", "w.yaml", "w.pgm", "w.map", "w.world"};
  const int kind = data[0] % 5;
  WithInputFile(data + 1, size - 1, kNames[kind], [&](const std::string& path) {
    if (kind == 0) {
      toponav::hal::sim::Scenario scenario;
      (void)toponav::hal::sim::LoadScenario(path, &scenario);
    } else if (kind == 2) {
      // A PGM behind a fixed map_server YAML.
      const std::string yaml = path.substr(0, path.size() - 3) + "yaml";
      const std::string map_yaml = "image: w.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n";
      WithInputFile(reinterpret_cast<const uint8_t*>(map_yaml.data()), map_yaml.size(), "w.yaml",
                    [](const std::string&) {});
      World world;
      (void)toponav::hal::sim::LoadWorld(yaml, 0.05, &world);
    } else {
      World world;
      (void)toponav::hal::sim::LoadWorld(path, 0.05, &world);
    }
  });
  return 0;
}
