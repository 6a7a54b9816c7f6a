// libFuzzer target: the Kobuki frame parser and every payload decoder on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/kobuki/kobuki_protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using toponav::hal::kobuki::FrameParser;
  FrameParser parser;
  std::vector<toponav::hal::kobuki::Command> commands;
  // Feed in two pieces so partial frames are exercised too.
  const size_t half = size / 2;
  for (const auto& piece :
       {std::span<const uint8_t>(data, half), std::span<const uint8_t>(data + half, size - half)}) {
    parser.Push(piece);
    for (;;) {
      const auto e = parser.Next();
      if (e == FrameParser::Event::kNone) break;
      if (e != FrameParser::Event::kFrame) continue;
      toponav::hal::kobuki::Feedback f;
      (void)toponav::hal::kobuki::DecodeFeedback(parser.payload(), &f);
      commands.clear();
      (void)toponav::hal::kobuki::DecodeCommands(parser.payload(), &commands);
    }
  }
  // The raw bytes as a payload, bypassing the frame checks.
  toponav::hal::kobuki::Feedback f;
  (void)toponav::hal::kobuki::DecodeFeedback({data, size}, &f);
  return 0;
}
