#include "cf/common/log.hpp"

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <algorithm>

namespace cf {

namespace {

// Length of the valid UTF-8 sequence at s[i], or 0.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  const std::size_t n = c >= 0xf0 && c <= 0xf4 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return 0;
  }
  return n;
}

// The message with what a foreign sample may carry made visible: a log line stays one printable line.
class PrintableMessage final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&, spdlog::memory_buf_t& dest) override {
    const std::string text = printable_log_text(std::string_view(msg.payload.data(), msg.payload.size()));
    dest.append(text.data(), text.data() + text.size());
  }
  [[nodiscard]] std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<PrintableMessage>();
  }
};

// Every line: time, the component's name (baked in: in a host the logger's own name is the process's),
// level, the printable message.
std::unique_ptr<spdlog::formatter> line_format(const std::string& name) {
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  std::string literal;  // the name as pattern text: a '%' in a drone's id is not a flag
  for (const char c : printable_log_text(name)) literal += c == '%' ? std::string("%%") : std::string(1, c);
  formatter->add_flag<PrintableMessage>('*').set_pattern("[%H:%M:%S.%e] [" + literal + "] [%^%l%$] %*");
  return formatter;
}

// The route of the calling thread. Per thread by nature: which component's code the thread runs.
thread_local const LogRoute* t_route = nullptr;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)

class RoutingSink final : public spdlog::sinks::sink {
 public:
  explicit RoutingSink(std::shared_ptr<spdlog::sinks::sink> fallback, spdlog::level::level_enum level)
      : fallback_(std::move(fallback)), level_(level) {}
  void log(const spdlog::details::log_msg& msg) override {
    if (t_route != nullptr) {
      if (msg.level >= t_route->level()) t_route->sink()->log(msg);
    } else if (msg.level >= level_) {
      fallback_->log(msg);
    }
  }
  void flush() override {
    if (t_route != nullptr) t_route->sink()->flush();
    fallback_->flush();
  }
  void set_pattern(const std::string&) override {}                    // each route has its own
  void set_formatter(std::unique_ptr<spdlog::formatter>) override {}  // each route has its own

 private:
  std::shared_ptr<spdlog::sinks::sink> fallback_;
  spdlog::level::level_enum level_;
};

}  // namespace

LogRoute::LogRoute(const std::string& name, const std::string& level, const std::string& file)
    : level_(spdlog::level::from_str(level)) {
  if (file.empty()) {
    sink_ = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  } else {
    sink_ = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file, /*truncate=*/true);
  }
  sink_->set_formatter(line_format(name));
}

ScopedLogRoute::ScopedLogRoute(const LogRoute* route) : previous_(t_route) {
  t_route = route;
}

ScopedLogRoute::~ScopedLogRoute() {
  t_route = previous_;
}

void init_host_logging(const std::string& process, const std::string& level, const std::string& finest) {
  auto fallback = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  fallback->set_formatter(line_format(process));
  const auto process_level = spdlog::level::from_str(level);
  auto logger =
      std::make_shared<spdlog::logger>(process, std::make_shared<RoutingSink>(std::move(fallback), process_level));
  logger->set_level(std::min(process_level, spdlog::level::from_str(finest)));
  logger->flush_on(spdlog::level::trace);  // every line on disk at once, as stderr's were
  spdlog::set_default_logger(logger);
}

std::string printable_log_text(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      ++i;
    } else if (const std::size_t n = c >= 0x80 ? utf8_length(text, i) : 0; n > 0) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
      ++i;
    }
  }
  return out;
}

void init_logging(const std::string& component, const std::string& level) {
  auto logger = spdlog::stderr_color_mt(component);
  logger->set_formatter(line_format(component));
  logger->set_level(spdlog::level::from_str(level));
  spdlog::set_default_logger(logger);
}

}  // namespace cf
