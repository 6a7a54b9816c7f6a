// `toponav map info M`, `toponav map png M [--out P]`, `toponav map export M --pgm STEM
// [--cell-m C]`: what a saved topological map holds (docs/map_format.md), as text, as a picture
// (and its dendrogram), and as a map_server occupancy grid. A file that cannot be read, is
// corrupt, truncated or of another version exits 2 with the byte offset or the version.
#include <spdlog/spdlog.h>

#include <iostream>

#include "exec/app/cli/command.h"
#include "exec/app/mapfile/map_file.h"
#include "exec/app/mapfile/map_tools.h"

namespace toponav::app::cli {
namespace {

struct MapOptions {
  std::string path, out, pgm, labels;
  double cell_m = 0.05;
  double max_range_m = 5.6;
};

// Loads the map, or says why on stderr.
bool Load(const std::string& path, algorithms::TopoMap* map) {
  const exec::Status s = mapfile::ReadMapFile(path, map);
  if (!s.ok()) spdlog::error("{}", s.message());
  return s.ok();
}

int Done(const exec::Status& s, const std::string& wrote) {
  if (!s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  std::cout << "wrote " << wrote << "\n";
  return 0;
}

}  // namespace

void AddMapCommand(CLI::App& app, Commands* commands) {
  CLI::App* map = app.add_subcommand("map", "inspect, draw or export a saved topological map");
  map->require_subcommand(1);
  auto o = std::make_shared<MapOptions>();

  CLI::App* info = map->add_subcommand("info", "counts, extent, places and levels");
  info->add_option("map", o->path, "map file (sim --save-map)")->required();
  commands->Add(info, [o] {
    algorithms::TopoMap m;
    if (!Load(o->path, &m)) return 2;
    std::cout << mapfile::MapInfoText(m, o->path);
    return 0;
  });

  CLI::App* png = map->add_subcommand("png", "nodes, edges, places coloured, and the dendrogram");
  png->add_option("map", o->path, "map file")->required();
  png->add_option("--out", o->out, "picture (default: the map's name with .png)");
  png->add_option("--labels", o->labels,
                  "the floor's labels.json: its rooms' outlines under the learned places");
  commands->Add(png, [o] {
    algorithms::TopoMap m;
    if (!Load(o->path, &m)) return 2;
    std::vector<algorithms::RoomPolygon> rooms;
    if (!o->labels.empty()) {
      if (exec::Status s = mapfile::RoomsInMapFrame(m, o->labels, &rooms); !s.ok()) {
        spdlog::error("{}", s.message());
        return 2;
      }
    }
    std::string out = o->out.empty() ? o->path + ".png" : o->out;
    if (out.size() < 4 || out.substr(out.size() - 4) != ".png") out += ".png";
    return Done(mapfile::WriteMapPng(m, out, rooms), out);
  });

  CLI::App* exp = map->add_subcommand("export", "a map_server YAML + PGM from the nodes' scans");
  exp->add_option("map", o->path, "map file")->required();
  exp->add_option("--pgm", o->pgm, "output stem: STEM.pgm and STEM.yaml")->required();
  exp->add_option("--cell-m", o->cell_m, "cell size (m)")->check(CLI::Range(0.01, 1.0));
  exp->add_option("--max-range-m", o->max_range_m, "open directions are free this far (m)")
      ->check(CLI::Range(0.5, 30.0));
  commands->Add(exp, [o] {
    algorithms::TopoMap m;
    if (!Load(o->path, &m)) return 2;
    return Done(mapfile::ExportPgm(m, o->pgm, o->cell_m, o->max_range_m),
                o->pgm + ".pgm, " + o->pgm + ".yaml");
  });
}

}  // namespace toponav::app::cli
