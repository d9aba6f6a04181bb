#pragma once
// `cinefleet replay`: a recording published again on a domain with its timing.
#include <string>
#include <vector>

#include "dds_tools.hpp"

namespace cf::cli {

struct ReplayOptions {
  std::string file;
  double speed = 1.0;
  std::vector<std::string> topics;  // globs on DDS topics or channel names; none: every recorded topic
  double lead = 1.5;                // s for the domain's readers to match before the first sample
  bool force = false;               // publish even where a live system writes the same topics
};

int replay_command(const DdsOptions& o, const ReplayOptions& r);

}  // namespace cf::cli
