#include "hal/sim/world_loader.h"

#include <yaml-cpp/yaml.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <type_traits>
#include <vector>

#include "exec/input_file.h"

namespace toponav::hal::sim {
namespace {

exec::Status Error(const std::string& where, const std::string& what) {
  return exec::Status::Error(where + ": " + what);
}

bool ReadText(const std::string& path, std::string* text) {
  if (!exec::CheckInputFile(path, "file").ok()) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  *text = ss.str();
  return true;
}

// Next PGM header token, skipping '#' comments.
bool PgmToken(const std::string& s, size_t* i, std::string* token) {
  while (*i < s.size()) {
    if (s[*i] == '#') {
      while (*i < s.size() && s[*i] != '\n') ++*i;
    } else if (std::isspace(static_cast<unsigned char>(s[*i])) != 0) {
      ++*i;
    } else {
      break;
    }
  }
  token->clear();
  while (*i < s.size() && std::isspace(static_cast<unsigned char>(s[*i])) == 0) {
    token->push_back(s[(*i)++]);
  }
  return !token->empty();
}

bool ParseInt(const std::string& token, int* v) {
  try {
    size_t used = 0;
    *v = std::stoi(token, &used);
    return used == token.size();
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

exec::Status LoadPgm(const std::string& path, int* width, int* height,
                     std::vector<uint8_t>* pixels) {
  std::string s;
  if (!ReadText(path, &s)) return Error(path, "cannot read image");
  size_t i = 0;
  std::string magic, w, h, maxv;
  if (!PgmToken(s, &i, &magic) || (magic != "P5" && magic != "P2")) {
    return Error(path, "not a PGM image (P5 or P2) at byte offset 0");
  }
  if (!PgmToken(s, &i, &w) || !PgmToken(s, &i, &h) || !PgmToken(s, &i, &maxv) ||
      !ParseInt(w, width) || !ParseInt(h, height) || *width <= 0 || *height <= 0 ||
      *width > 20000 || *height > 20000) {
    return Error(path, "bad PGM header near byte offset " + std::to_string(i));
  }
  int max_value = 0;
  if (!ParseInt(maxv, &max_value) || max_value <= 0 || max_value > 255) {
    return Error(path, "PGM max value must be 1..255 (8-bit), got '" + maxv + "'");
  }
  const size_t n = static_cast<size_t>(*width) * static_cast<size_t>(*height);
  pixels->resize(n);
  if (magic == "P5") {
    ++i;  // the single whitespace after maxval
    if (s.size() < i + n) {
      return Error(path, "PGM data cut short: need " + std::to_string(n) + " bytes at offset " +
                             std::to_string(i) + ", file has " + std::to_string(s.size() - i));
    }
    for (size_t k = 0; k < n; ++k) {
      (*pixels)[k] = static_cast<uint8_t>(static_cast<unsigned char>(s[i + k]) * 255 / max_value);
    }
  } else {
    std::string token;
    for (size_t k = 0; k < n; ++k) {
      int v = 0;
      if (!PgmToken(s, &i, &token) || !ParseInt(token, &v) || v < 0 || v > max_value) {
        return Error(
            path, "bad PGM pixel " + std::to_string(k) + " near byte offset " + std::to_string(i));
      }
      (*pixels)[k] = static_cast<uint8_t>(v * 255 / max_value);
    }
  }
  return exec::Status::Ok();
}

// Any other image format map_server reads (the COLD floors are 8-bit PNG): decoded by OpenCV
// as 8-bit grey.
exec::Status LoadImage(const std::string& path, int* width, int* height,
                       std::vector<uint8_t>* pixels) {
  if (exec::Status s = exec::CheckInputFile(path, "image"); !s.ok()) return s;
  cv::Mat img;
  try {
    img = cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    return Error(path, std::string("cannot decode image: ") + e.what());
  }
  if (img.empty())
    return Error(path, "cannot decode image (PGM, PNG or another format OpenCV reads)");
  if (static_cast<int64_t>(img.cols) * img.rows > 100'000'000)
    return Error(path, "image too large");
  *width = img.cols;
  *height = img.rows;
  pixels->resize(static_cast<size_t>(img.cols) * img.rows);
  for (int r = 0; r < img.rows; ++r) {
    std::memcpy(pixels->data() + static_cast<size_t>(r) * img.cols, img.ptr<uint8_t>(r),
                static_cast<size_t>(img.cols));
  }
  return exec::Status::Ok();
}

exec::Status LoadMapServer(const std::string& yaml_path, World* world) {
  YAML::Node y;
  std::string text;
  if (exec::Status s = exec::ReadTextFile(yaml_path, "map_server YAML", &text); !s.ok()) return s;
  try {
    y = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return Error(yaml_path + ":" + std::to_string(e.mark.line + 1), e.msg);
  }
  if (!y.IsMap()) return Error(yaml_path, "a map_server YAML must be a map");
  std::string image;
  double resolution = 0, occupied = 0.65, free_t = 0.196;
  int negate = 0;
  std::vector<double> origin;
  if (!y["image"] || !y["resolution"] || !y["origin"]) {
    return Error(yaml_path, "keys 'image', 'resolution' and 'origin' are required");
  }
  // Each key's value, or an error naming the key and its line.
  std::string bad;
  const auto read = [&](const char* key, auto* value) {
    if (!bad.empty() || !y[key]) return;
    try {
      *value = y[key].template as<std::remove_pointer_t<decltype(value)>>();
    } catch (const YAML::Exception& e) {
      bad = yaml_path + ":" + std::to_string(y[key].Mark().line + 1) + ": key '" + key +
            "': bad value";
    }
  };
  read("image", &image);
  read("resolution", &resolution);
  read("origin", &origin);
  read("negate", &negate);
  read("occupied_thresh", &occupied);
  read("free_thresh", &free_t);
  if (!bad.empty()) return exec::Status::Error(bad);
  if (!(resolution > 0 && resolution < 10))
    return Error(yaml_path, "key 'resolution' must be in (0, 10) m");
  if (origin.size() != 3 || !std::isfinite(origin[0]) || !std::isfinite(origin[1]) ||
      !std::isfinite(origin[2])) {
    return Error(yaml_path, "key 'origin' must be [x, y, yaw] (three finite numbers)");
  }
  if (!(occupied > 0 && occupied <= 1 && free_t >= 0 && free_t < occupied)) {
    return Error(yaml_path, "need 0 <= free_thresh < occupied_thresh <= 1");
  }
  const std::filesystem::path img = std::filesystem::path(image).is_absolute()
                                        ? std::filesystem::path(image)
                                        : std::filesystem::path(yaml_path).parent_path() / image;
  int w = 0, h = 0;
  std::vector<uint8_t> px;
  const std::string ext = img.extension().string();
  if (exec::Status s =
          ext == ".pgm" ? LoadPgm(img.string(), &w, &h, &px) : LoadImage(img.string(), &w, &h, &px);
      !s.ok()) {
    return Error(yaml_path, "key 'image': " + s.message());
  }
  world->grid = algorithms::OccupancyGrid(w, h, resolution, origin[0], origin[1]);
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const double v = px[static_cast<size_t>(row) * w + col] / 255.0;
      const double p = negate != 0 ? v : 1.0 - v;     // probability of occupancy
      world->grid.Set(col, h - 1 - row, p > free_t);  // unknown counts as occupied
    }
  }
  world->source = yaml_path;
  return exec::Status::Ok();
}

exec::Status LoadMovingAi(const std::string& path, double resolution_m, World* world) {
  std::ifstream in(path);
  if (!in) return Error(path, "cannot read map");
  if (!(resolution_m > 0)) return Error(path, "a Moving AI map needs resolution_m > 0");
  std::string line;
  int height = -1, width = -1, line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "type") continue;
    if (key == "height")
      ls >> height;
    else if (key == "width")
      ls >> width;
    else if (key == "map")
      break;
    else
      return Error(path + ":" + std::to_string(line_no), "unexpected header line '" + line + "'");
  }
  if (height <= 0 || width <= 0 || height > 20000 || width > 20000) {
    return Error(path, "header needs 'height H' and 'width W' (1..20000) before 'map'");
  }
  world->grid = algorithms::OccupancyGrid(width, height, resolution_m, 0.0, 0.0);
  for (int row = 0; row < height; ++row) {
    ++line_no;
    if (!std::getline(in, line)) {
      return Error(
          path + ":" + std::to_string(line_no),
          "map ends after " + std::to_string(row) + " of " + std::to_string(height) + " rows");
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (static_cast<int>(line.size()) != width) {
      return Error(
          path + ":" + std::to_string(line_no),
          "row has " + std::to_string(line.size()) + " cells, expected " + std::to_string(width));
    }
    for (int col = 0; col < width; ++col) {
      const char c = line[static_cast<size_t>(col)];
      bool blocked = false;
      if (c == '@' || c == 'O' || c == 'T' || c == 'W')
        blocked = true;
      else if (c != '.' && c != 'G' && c != 'S') {
        return Error(
            path + ":" + std::to_string(line_no),
            std::string("unknown terrain '") + c + "' at column " + std::to_string(col + 1));
      }
      world->grid.Set(col, height - 1 - row, blocked);
    }
  }
  world->source = path;
  return exec::Status::Ok();
}

exec::Status LoadBarn(const std::string& path, World* world) {
  std::string text;
  if (!ReadText(path, &text)) return Error(path, "cannot read world");
  constexpr double kRadius = 0.075;
  const std::regex model(
      R"(<model name='(unit_cylinder_\d+)'>\s*(?:<static>[^<]*</static>\s*)?<pose frame=''>([^<]*)</pose>)");
  std::map<std::string, std::pair<double, double>> cylinders;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), model);
       it != std::sregex_iterator(); ++it) {
    std::istringstream pose((*it)[2].str());
    double x = 0, y = 0;
    if (!(pose >> x >> y) || !std::isfinite(x) || !std::isfinite(y) || std::abs(x) > 1000 ||
        std::abs(y) > 1000) {
      return Error(path + " (byte offset " + std::to_string(it->position(2)) + ")",
                   "bad pose '" + (*it)[2].str() + "'");
    }
    cylinders.emplace((*it)[1].str(), std::make_pair(x, y));  // first per name wins
  }
  if (cylinders.empty()) return Error(path, "no unit_cylinder models: not a BARN world");
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& [name, p] : cylinders) {
    x0 = std::min(x0, p.first);
    x1 = std::max(x1, p.first);
    y0 = std::min(y0, p.second);
    y1 = std::max(y1, p.second);
  }
  constexpr double kMargin = 2.0, kRes = 0.025;
  x0 -= kMargin;
  y0 -= kMargin;
  x1 += kMargin;
  y1 += kMargin + 4.0;  // room past the goal (y = 13)
  world->grid =
      algorithms::OccupancyGrid(static_cast<int>(std::ceil((x1 - x0) / kRes)),
                                static_cast<int>(std::ceil((y1 - y0) / kRes)), kRes, x0, y0);
  for (const auto& [name, p] : cylinders) world->grid.FillDisk(p.first, p.second, kRadius);
  world->source = path;
  return exec::Status::Ok();
}

World EmptyRoom(double side_m, double resolution_m) {
  const int n = static_cast<int>(std::lround(side_m / resolution_m));
  World w;
  w.grid = algorithms::OccupancyGrid(n, n, resolution_m, -side_m / 2, -side_m / 2);
  for (int i = 0; i < n; ++i) {
    w.grid.Set(i, 0, true);
    w.grid.Set(i, n - 1, true);
    w.grid.Set(0, i, true);
    w.grid.Set(n - 1, i, true);
  }
  w.source = "(empty room)";
  return w;
}

exec::Status LoadWorld(const std::string& path, double movingai_resolution_m, World* world) {
  if (exec::Status s = exec::CheckInputFile(path, "world"); !s.ok()) return s;
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".yaml" || ext == ".yml") return LoadMapServer(path, world);
  if (ext == ".map") return LoadMovingAi(path, movingai_resolution_m, world);
  if (ext == ".world") return LoadBarn(path, world);
  return Error(path, "unknown world format '" + ext + "' (expected .yaml, .map or .world)");
}

}  // namespace toponav::hal::sim
