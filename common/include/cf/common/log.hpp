#pragma once
#include <spdlog/spdlog.h>

#include <string>
#include <string_view>

namespace cf {
// Logs to stderr with the component name in every line; level is one of spdlog's names.
// Every message goes through printable_log_text: a drone id or event id from a foreign sample cannot
// forge log lines or put control bytes in them.
void init_logging(const std::string& component, const std::string& level);

// `text` with control bytes and invalid UTF-8 written as \xNN (valid UTF-8 kept).
std::string printable_log_text(std::string_view text);
}  // namespace cf
