// Output files that a crash, a full disk or a second writer can never leave half written under
// their final name: the bytes go to a temporary file beside the target (named after it and the
// writing process), are flushed to the disk with fsync, and then renamed over the target, and the
// folder is synced so that the rename itself survives a power cut. When any step fails the
// temporary file is removed and the previous file at `path`, if any, is untouched.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "exec/status.h"

namespace toponav::exec {

// Writes `bytes` to `path` atomically. The error names the path, the step and the system's reason
// (`what` is the file's role: "map", "summary", ...), e.g. "out/summary.json: cannot write the
// summary: No space left on device".
Status WriteFileAtomically(const std::string& path, std::span<const uint8_t> bytes,
                           const std::string& what);
Status WriteFileAtomically(const std::string& path, std::string_view text, const std::string& what);

// The temporary name WriteFileAtomically uses for `path` in this process (".NAME.tmp-PID" in the
// same folder): tests and cleanup code look for it.
std::string TemporaryNameFor(const std::string& path);

}  // namespace toponav::exec
