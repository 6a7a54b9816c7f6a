// For the loaders that take a path: writes the input to a file of the given name in a fresh
// temporary folder, calls `load(path)`, and removes the folder.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

template <typename Load>
void WithInputFile(const uint8_t* data, size_t size, const std::string& name, Load load) {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("toponav_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  load(path.string());
}
