#pragma once
// Lookups in a run's report.json, shared by the integration tests.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace cf::test {

// The shot of that id in report["shots"], or null.
inline const nlohmann::json* report_shot(const nlohmann::json& report, const std::string& id) {
  for (const auto& s : report["shots"]) {
    if (s["id"] == id) return &s;
  }
  return nullptr;
}

// The first contingency of that drone ("" for the ground's own) and kind, or null.
inline const nlohmann::json* report_contingency(const nlohmann::json& report, const std::string& drone,
                                                const std::string& kind) {
  for (const auto& c : report["contingencies"]) {
    if (c["drone"] == drone && c["kind"] == kind) return &c;
  }
  return nullptr;
}

// Each shot of `starts` (id, the time its event gave it) is in the report, done, scheduled at that time
// and started within `tolerance` of it.
inline void expect_shots_started_at(const nlohmann::json& report,
                                    const std::vector<std::pair<std::string, double>>& starts, double tolerance) {
  for (const auto& [id, when] : starts) {
    const nlohmann::json* s = report_shot(report, id);
    ASSERT_NE(s, nullptr) << id;
    EXPECT_EQ((*s)["status"], "done") << s->dump();
    EXPECT_NEAR((*s)["scheduled_start"].get<double>(), when, 1e-6) << s->dump();
    EXPECT_NEAR((*s)["start"].get<double>(), when, tolerance) << s->dump();
  }
}

}  // namespace cf::test
