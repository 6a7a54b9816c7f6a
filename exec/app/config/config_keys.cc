// The keys as text: `toponav check-config --list-keys` and docs/configuration.md.
#include <cstdio>
#include <set>
#include <sstream>

#include "exec/app/config/config_fields.h"

namespace toponav::app {
namespace {

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

std::string MarkdownRow(const ConfigField& f, const Config& defaults) {
  return "| `" + f.key + "` | " + FieldValueText(f, defaults) + " | " + FieldRangeText(f) + " | " +
         f.unit + " | " + f.doc + " |\n";
}

}  // namespace

std::string FieldValueText(const ConfigField& field, const Config& config) {
  if (!field.words.empty()) return field.get_word(config);
  Config c = config;  // `at` is the accessor the reader writes by: it reads a copy here
  return std::visit(Overloaded{
                        [&](double* v) { return Number(*v / field.scale); },
                        [](int* v) { return std::to_string(*v); },
                        [](bool* v) { return std::string(*v ? "true" : "false"); },
                        [](size_t* v) { return std::to_string(*v); },
                        [](std::string* v) { return *v; },
                    },
                    field.at(c));
}

std::string FieldRangeText(const ConfigField& field) {
  if (!field.words.empty()) {
    std::string text;
    for (size_t i = 0; i < field.words.size(); ++i) {
      text += (i == 0 ? "" : i + 1 == field.words.size() ? " or " : ", ") + field.words[i];
    }
    return text;
  }
  Config probe;
  return std::visit(
      Overloaded{
          [&](bool*) { return std::string("true or false"); },
          [&](std::string*) { return std::string("a string"); },
          [&](size_t*) {
            return field.hi > 2147483647.0 ? std::string("[0, 2^64)")
                                           : "[" + Number(field.lo) + ", " + Number(field.hi) + "]";
          },
          [&](auto*) { return "[" + Number(field.lo) + ", " + Number(field.hi) + "]"; },
      },
      field.at(probe));
}

std::string FormatConfigKeys(bool markdown) {
  const Config defaults;
  std::ostringstream out;
  if (!markdown) {
    for (const ConfigField& f : ConfigFields()) {
      out << f.key << " = " << FieldValueText(f, defaults) << "  " << FieldRangeText(f)
          << (f.unit.empty() ? "" : " " + f.unit) << (f.doc.empty() ? "" : "  " + f.doc) << "\n";
    }
    out << "tasks.NAME.{period_ms, offset_ms, budget_us, criticality, overload}"
        << "  a row of the task table, overridden\n";
    return out.str();
  }
  out << "# Configuration\n\n"
      << "Every key of `config/*.yaml`, its default, range, unit and meaning. Generated from the\n"
      << "parameter tables beside the structs that own the keys (`toponav check-config "
         "--list-keys\n--markdown > docs/configuration.md`; a test checks that it matches). A "
         "key not listed\nhere is refused with its file and line; so is a value outside its "
         "range.\n";
  std::string section;
  for (const ConfigField& f : ConfigFields()) {
    if (ConfigSection(f.key) != section) {
      section = ConfigSection(f.key);
      out << "\n## " << section << "\n\n| key | default | range | unit | meaning |\n"
          << "|---|---|---|---|---|\n";
    }
    out << MarkdownRow(f, defaults);
  }
  out << "\n## tasks\n\n"
      << "`tasks.NAME.period_ms`, `offset_ms`, `budget_us`, `criticality` (critical, normal,\n"
      << "background) and `overload` (run_late, skip_next, degrade) override row NAME of the "
         "task\ntable (`toponav check-config F` prints the table a config gives).\n";
  return out.str();
}

}  // namespace toponav::app
