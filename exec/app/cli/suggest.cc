#include "exec/app/cli/suggest.h"

#include <algorithm>

namespace toponav::app::cli {
namespace {

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

const CLI::App* DeepestParsed(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {
    if (sub->parsed()) return DeepestParsed(*sub);
  }
  return &app;
}

}  // namespace

std::string Nearest(const std::string& typed, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = 2 * std::max<size_t>(1, typed.size() / 5) + 1;
  for (const std::string& c : candidates) {
    const size_t d = EditDistance(typed, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

std::string Suggestions(const CLI::App& app, const std::vector<std::string>& unexpected) {
  const CLI::App* at = DeepestParsed(app);
  std::vector<std::string> names;
  for (const CLI::App* sub : at->get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(sub->get_name());
  }
  for (const CLI::Option* o : at->get_options()) {
    for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
  }
  std::string out;
  for (const std::string& word : unexpected) {
    const std::string key = word.substr(0, word.find('='));
    const std::string near = Nearest(key, names);
    if (!near.empty()) out += "did you mean '" + near + "' for '" + key + "'?\n";
  }
  return out;
}

}  // namespace toponav::app::cli
