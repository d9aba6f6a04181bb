#pragma once
// Lookups in a run's report.json, shared by the integration tests.
#include <nlohmann/json.hpp>
#include <string>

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

}  // namespace cf::test
