// docs/mission-format.md's "Ranges" table is kept in step with the loader: every range the loader
// enforces (each shown by its fixture in tests/fixtures/invalid/: "must be within [min, max] unit") is
// the one the table gives for that key.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cf/common/mission/mission_loader.hpp"

namespace {

struct DocRange {
  std::vector<std::string> keys;  // backticked keys of the row, e.g. rt.heading, pan_s
  std::string min, max, unit;
};

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string ascii_minus(std::string s) {
  for (std::string::size_type at = 0; (at = s.find("\u2212", at)) != std::string::npos;) s.replace(at, 3, "-");
  return s;
}

// The rows of the table under "## Ranges": | keys | min … max | unit |.
std::vector<DocRange> doc_ranges(const std::string& markdown) {
  std::vector<DocRange> out;
  const auto from = markdown.find("\n## Ranges");
  if (from == std::string::npos) return out;
  const auto to = markdown.find("\n## ", from + 1);
  std::istringstream lines(markdown.substr(from, to - from));
  const std::regex row(std::string(R"(^\| (.*) \| (\S+) )") + "\u2026" + R"( (\S+) \| (.*) \|$)");
  const std::regex key("`([a-z_.0-9]+)`");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    DocRange r;
    const std::string keys = m[1];
    for (auto it = std::sregex_iterator(keys.begin(), keys.end(), key); it != std::sregex_iterator(); ++it)
      r.keys.push_back((*it)[1]);
    r.min = ascii_minus(m[2]);
    r.max = ascii_minus(m[3]);
    r.unit = m[4];
    out.push_back(r);
  }
  return out;
}

// "drones[0].sim.faults[1].gps_loss" -> "drones.sim.faults.gps_loss"
std::string without_indices(const std::string& path) {
  return std::regex_replace(path, std::regex(R"(\[\d+\])"), "");
}

bool names(const std::string& path, const std::string& key) {
  return path == key || (path.size() > key.size() && path.compare(path.size() - key.size(), key.size(), key) == 0 &&
                         path[path.size() - key.size() - 1] == '.');
}

TEST(MissionFormatDoc, EveryRangeTheLoaderEnforcesIsTheOneTheReferenceGives) {
  // Arrange
  const auto rows = doc_ranges(read(CF_DOCS_DIR "/mission-format.md"));
  ASSERT_GE(rows.size(), 10u) << "no Ranges table in docs/mission-format.md";
  const std::regex expect(R"(^# expect: \d+: (\S+): must be within \[(\S+), (\S+)\] ?(.*), got .*$)");
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(CF_FIXTURES_DIR "/invalid")) {
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    std::smatch m;
    if (!std::regex_match(first, m, expect)) continue;
    const std::string path = without_indices(m[1]);
    // Act
    std::vector<const DocRange*> found;
    for (const auto& r : rows) {
      if (std::any_of(r.keys.begin(), r.keys.end(), [&](const std::string& k) { return names(path, k); }))
        found.push_back(&r);
    }
    // Assert
    ASSERT_EQ(found.size(), 1u) << path << " (" << e.path().filename() << ") is in " << found.size()
                                << " rows of the Ranges table";
    EXPECT_EQ(found[0]->min, m[2].str()) << path;
    EXPECT_EQ(found[0]->max, m[3].str()) << path;
    EXPECT_EQ(found[0]->unit.rfind(m[4].str(), 0), 0u) << path << ": unit '" << found[0]->unit << "'";
    ++checked;
  }
  EXPECT_GE(checked, 30) << "fixtures with a range expectation";
}

TEST(MissionFormatDoc, EveryKeyTheLoaderReadsIsInTheReference) {
  // Arrange: every key path the loader looks for, over every mission in the project (a key is asked for
  // whenever its map is there, given or not).
  std::set<std::string> asked;
  int missions = 0;
  for (const char* folder : {"/missions", "/tests/missions"}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(CF_SOURCE_DIR) + folder)) {
      if (e.path().extension() != ".yaml") continue;
      const auto load = cf::load_mission_file(e.path().string());
      asked.insert(load.keys_asked.begin(), load.keys_asked.end());
      ++missions;
    }
  }
  const std::string doc = read(CF_DOCS_DIR "/mission-format.md");
  // Act: each key's own name, as the reference writes a key (in its skeleton "name:", in text `name`).
  std::vector<std::string> missing;
  for (const auto& path : asked) {
    const std::string leaf = path.substr(path.rfind('.') == std::string::npos ? 0 : path.rfind('.') + 1);
    if (doc.find(leaf + ":") == std::string::npos && doc.find("`" + leaf + "`") == std::string::npos)
      missing.push_back(path);
  }
  // Assert
  EXPECT_GE(missions, 15);
  EXPECT_GE(asked.size(), 80u) << "keys the loader asked for";
  std::string list;
  for (const auto& m : missing) list += " " + m;
  EXPECT_TRUE(missing.empty()) << "keys the loader reads that docs/mission-format.md does not name:" << list;
}

}  // namespace
