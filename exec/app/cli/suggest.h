// "Did you mean ...?" for a mistyped subcommand or option: the nearest name by edit distance
// among the ones the command line could have meant.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace toponav::app::cli {

// The candidate nearest to `typed` (at most 2 edits per 5 characters), or "" when none is near.
std::string Nearest(const std::string& typed, const std::vector<std::string>& candidates);

// For the arguments CLI11 did not expect: a suggestion line per word that is near a subcommand
// (at the top level) or an option of the deepest subcommand parsed, "" when none is.
std::string Suggestions(const CLI::App& app, const std::vector<std::string>& unexpected);

}  // namespace toponav::app::cli
