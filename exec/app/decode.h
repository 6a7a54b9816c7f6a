// `toponav decode kobuki|scip FILE`: one JSON object per line for every frame or reply in a raw
// byte capture, with its byte offset; bad frames are reported as {"offset":N,"error":...}.
#pragma once

#include <ostream>
#include <string>

namespace toponav::app {

// Returns the exit code: 0 (even when frames were bad), 2 when the file cannot be read.
int DecodeKobukiFile(const std::string& path, std::ostream& out);
int DecodeScipFile(const std::string& path, std::ostream& out);

}  // namespace toponav::app
