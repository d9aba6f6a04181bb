// Map tiles from a folder (XYZ) and from an MBTiles file (rows from the south), as Leaflet asks for them.
#include "cf/dashboard/tile_source.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>

#include "cf/test/support.hpp"

namespace cf::dashboard {
namespace {

const std::string kPng = std::string("\x89PNG\r\n\x1a\n", 8) + "not really the rest of a PNG";
const std::string kJpeg = std::string("\xFF\xD8\xFF\xE0", 4) + "jpeg";

TEST(TileSource, AFolderServesZxyTilesOfEachImageKind) {
  // Arrange: zoom 17 and 18, one PNG and one JPEG tile.
  const test::TempDir dir;
  std::filesystem::create_directories(dir.file("17/68912"));
  std::filesystem::create_directories(dir.file("18/1"));
  std::ofstream(dir.file("17/68912/42000.png"), std::ios::binary) << kPng;
  std::ofstream(dir.file("18/1/2.jpg"), std::ios::binary) << kJpeg;
  std::ofstream(dir.file("18/1/3.png"), std::ios::binary) << "neither";
  // Act
  const auto source = TileSource::open(dir.path());
  // Assert
  ASSERT_TRUE(source) << source.error().message;
  EXPECT_EQ((*source)->min_zoom(), 17);
  EXPECT_EQ((*source)->max_zoom(), 18);
  const auto png = (*source)->get(17, 68912, 42000);
  ASSERT_TRUE(png);
  EXPECT_EQ(png->content_type, "image/png");
  EXPECT_EQ(png->bytes, kPng);
  EXPECT_EQ((*source)->get(18, 1, 2)->content_type, "image/jpeg");
  EXPECT_FALSE((*source)->get(18, 1, 3));  // not an image
  EXPECT_FALSE((*source)->get(17, 1, 1));  // none there
  EXPECT_FALSE((*source)->get(2, 4, 0));   // beyond the zoom's 4 columns
}

TEST(TileSource, AnMbtilesFileCountsItsRowsFromTheSouth) {
  // Arrange: zoom 3 (8 rows): Leaflet's row 1 is the file's row 6.
  const test::TempDir dir;
  const std::string path = dir.file("field.mbtiles");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(
      sqlite3_exec(db,
                   "CREATE TABLE metadata (name TEXT, value TEXT);"
                   "CREATE TABLE tiles (zoom_level INTEGER, tile_column INTEGER, tile_row INTEGER, tile_data BLOB);"
                   "INSERT INTO metadata VALUES ('minzoom', '3'), ('maxzoom', '5'), ('attribution', 'our survey');",
                   nullptr, nullptr, nullptr),
      SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO tiles VALUES (3, 2, 6, ?)", -1, &st, nullptr);
  sqlite3_bind_blob(st, 1, kPng.data(), static_cast<int>(kPng.size()), SQLITE_STATIC);
  ASSERT_EQ(sqlite3_step(st), SQLITE_DONE);
  sqlite3_finalize(st);
  sqlite3_close(db);
  // Act
  const auto source = TileSource::open(path);
  // Assert
  ASSERT_TRUE(source) << source.error().message;
  EXPECT_EQ((*source)->min_zoom(), 3);
  EXPECT_EQ((*source)->max_zoom(), 5);
  EXPECT_EQ((*source)->attribution(), "our survey");
  ASSERT_TRUE((*source)->get(3, 2, 1));
  EXPECT_EQ((*source)->get(3, 2, 1)->bytes, kPng);
  EXPECT_FALSE((*source)->get(3, 2, 6));
}

TEST(TileSource, WhatIsNotATileSourceIsRefusedNamingIt) {
  // Arrange
  const test::TempDir dir;
  std::ofstream(dir.file("notes.mbtiles")) << "just text";
  // Act
  const auto missing = TileSource::open(dir.file("nowhere"));
  const auto empty = TileSource::open(dir.path());
  const auto text = TileSource::open(dir.file("notes.mbtiles"));
  // Assert
  EXPECT_EQ(missing.error().message, "dashboard.tiles: no folder or file " + dir.file("nowhere"));
  EXPECT_EQ(empty.error().message, "dashboard.tiles: " + dir.path() + " has no zoom folders (Z/X/Y.png)");
  EXPECT_NE(text.error().message.find("is not an MBTiles file"), std::string::npos) << text.error().message;
}

}  // namespace
}  // namespace cf::dashboard
