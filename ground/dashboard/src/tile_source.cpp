#include "cf/dashboard/tile_source.hpp"

#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace cf::dashboard {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The XYZ folder's zoom levels: its numbered subfolders.
std::pair<int, int> folder_zooms(const fs::path& folder) {
  int lo = 99, hi = -1;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_directory() || name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const int z = std::stoi(name);
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  return {lo, hi};
}

std::string metadata(sqlite3* db, const char* name) {
  sqlite3_stmt* st = nullptr;
  std::string out;
  if (sqlite3_prepare_v2(db, "SELECT value FROM metadata WHERE name = ?", -1, &st, nullptr) != SQLITE_OK) return out;
  sqlite3_bind_text(st, 1, name, -1, SQLITE_STATIC);
  if (sqlite3_step(st) == SQLITE_ROW) {
    if (const auto* text = sqlite3_column_text(st, 0)) out = reinterpret_cast<const char*>(text);
  }
  sqlite3_finalize(st);
  return out;
}

}  // namespace

std::string image_type(const std::string& b) {
  if (b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return "image/png";
  if (b.size() >= 3 && static_cast<unsigned char>(b[0]) == 0xFF && static_cast<unsigned char>(b[1]) == 0xD8)
    return "image/jpeg";
  if (b.size() >= 12 && b.compare(0, 4, "RIFF") == 0 && b.compare(8, 4, "WEBP") == 0) return "image/webp";
  return {};
}

Result<std::unique_ptr<TileSource>> TileSource::open(const std::string& path) {
  std::unique_ptr<TileSource> s(new TileSource());
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    const auto [lo, hi] = folder_zooms(path);
    if (hi < 0) return make_error("dashboard.tiles: " + path + " has no zoom folders (Z/X/Y.png)");
    s->folder_ = path;
    s->min_zoom_ = lo;
    s->max_zoom_ = hi;
    return s;
  }
  if (!fs::is_regular_file(path, ec)) return make_error("dashboard.tiles: no folder or file " + path);
  if (sqlite3_open_v2(path.c_str(), &s->db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK)
    return make_error("dashboard.tiles: " + path + " cannot be opened: " + sqlite3_errmsg(s->db_));
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(s->db_, "SELECT 1 FROM tiles LIMIT 1", -1, &st, nullptr) != SQLITE_OK)
    return make_error("dashboard.tiles: " + path +
                      " is not an MBTiles file (no tiles table): " + sqlite3_errmsg(s->db_));
  sqlite3_finalize(st);
  const std::string lo = metadata(s->db_, "minzoom"), hi = metadata(s->db_, "maxzoom");
  if (!lo.empty()) s->min_zoom_ = std::stoi(lo);
  if (!hi.empty()) s->max_zoom_ = std::stoi(hi);
  s->attribution_ = metadata(s->db_, "attribution");
  return s;
}

TileSource::~TileSource() {
  if (db_ != nullptr) sqlite3_close(db_);
}

std::optional<Tile> TileSource::get(int z, int x, int y) const {
  if (z < 0 || z > 30 || x < 0 || y < 0 || x >= (1 << z) || y >= (1 << z)) return std::nullopt;
  std::optional<std::string> bytes;
  if (db_ == nullptr) {
    const fs::path base = fs::path(folder_) / std::to_string(z) / std::to_string(x);
    for (const char* ext : {".png", ".jpg", ".jpeg", ".webp"}) {
      if ((bytes = read_file(base / (std::to_string(y) + ext)))) break;
    }
  } else {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, "SELECT tile_data FROM tiles WHERE zoom_level = ? AND tile_column = ? AND tile_row = ?",
                           -1, &st, nullptr) != SQLITE_OK)
      return std::nullopt;
    sqlite3_bind_int(st, 1, z);
    sqlite3_bind_int(st, 2, x);
    sqlite3_bind_int(st, 3, (1 << z) - 1 - y);  // MBTiles counts rows from the south
    if (sqlite3_step(st) == SQLITE_ROW) {
      const auto* data = static_cast<const char*>(sqlite3_column_blob(st, 0));
      bytes = std::string(data, static_cast<std::size_t>(sqlite3_column_bytes(st, 0)));
    }
    sqlite3_finalize(st);
  }
  if (!bytes) return std::nullopt;
  const std::string type = image_type(*bytes);
  if (type.empty()) return std::nullopt;
  return Tile{std::move(*bytes), type};
}

}  // namespace cf::dashboard
