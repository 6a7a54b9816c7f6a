// libFuzzer target: SCIP 2.0 reply splitting, sum checks, scan and key-value decoding on
// arbitrary bytes.
#include <cstddef>
#include <cstdint>

#include "hal/urg/scip_protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  toponav::hal::urg::ReplyParser parser;
  toponav::hal::urg::ScipReply reply;
  toponav::hal::urg::ScipScan scan;
  const size_t third = size / 3;
  parser.Push({data, third});
  while (parser.Next(&reply)) (void)toponav::hal::urg::DecodeScan(reply, &scan);
  parser.Push({data + third, size - third});
  const uint8_t end[2] = {'\n', '\n'};
  parser.Push(end);
  while (parser.Next(&reply)) {
    (void)toponav::hal::urg::DecodeScan(reply, &scan);
    (void)toponav::hal::urg::DecodeKeyValues(reply);
  }
  return 0;
}
