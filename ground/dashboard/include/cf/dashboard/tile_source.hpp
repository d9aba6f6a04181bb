#pragma once
// Map tiles from this machine, for a field without internet: a folder in the XYZ layout of
// OpenStreetMap's servers (Z/X/Y.png, .jpg or .webp) or an MBTiles file (SQLite, its rows counted from
// the south: TMS). The page draws them under the mission when the host file names one.
#include <memory>
#include <optional>
#include <string>

#include "cf/common/result.hpp"

struct sqlite3;

namespace cf::dashboard {

struct Tile {
  std::string bytes;
  std::string content_type;  // from the bytes' signature: image/png, image/jpeg, image/webp
};

class TileSource {
 public:
  // A folder or an .mbtiles file; an error names what is wrong with it.
  static Result<std::unique_ptr<TileSource>> open(const std::string& path);
  ~TileSource();
  TileSource(const TileSource&) = delete;
  TileSource& operator=(const TileSource&) = delete;

  // The tile at zoom z, column x, row y counted from the north (Leaflet's), or none.
  [[nodiscard]] std::optional<Tile> get(int z, int x, int y) const;
  [[nodiscard]] int min_zoom() const { return min_zoom_; }
  [[nodiscard]] int max_zoom() const { return max_zoom_; }
  [[nodiscard]] const std::string& attribution() const { return attribution_; }

 private:
  TileSource() = default;
  std::string folder_;
  sqlite3* db_ = nullptr;  // an MBTiles file, read-only, serialized by SQLite (several HTTP threads ask)
  int min_zoom_ = 0, max_zoom_ = 22;
  std::string attribution_;
};

// The content type of image bytes from their signature, or empty when they are no PNG, JPEG or WebP.
std::string image_type(const std::string& bytes);

}  // namespace cf::dashboard
