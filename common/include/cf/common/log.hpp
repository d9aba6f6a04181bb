#pragma once
#include <spdlog/spdlog.h>

#include <string>

namespace cf {
// Logs to stderr with the component name in every line; level is one of spdlog's names.
void init_logging(const std::string& component, const std::string& level);
}  // namespace cf
