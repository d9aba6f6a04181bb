#pragma once
// A recording (MCAP, `cinefleet run`'s run.mcap or `cinefleet record`'s) as the page plays it: the fleet
// topics the live page reads, decoded in the order they were logged into a ReplayTimeline.
#include <nlohmann/json.hpp>
#include <string>

#include "cf/common/mission/mission.hpp"
#include "cf/common/result.hpp"

namespace cf::dashboard {

// The replay document (ReplayTimeline::document), with "file", "samples" and "undecodable" added. An
// error names the file: unreadable, not MCAP, or a recording of another mission than `mission`.
Result<nlohmann::json> replay_document(const std::string& mcap_file, const Mission& mission);

}  // namespace cf::dashboard
