#pragma once
#include <spdlog/spdlog.h>

#include <memory>
#include <string>
#include <string_view>

namespace cf {
// Logs to stderr with the component name in every line; level is one of spdlog's names.
// Every message goes through printable_log_text: a drone id or event id from a foreign sample cannot
// forge log lines or put control bytes in them.
void init_logging(const std::string& component, const std::string& level);

// `text` with control bytes and invalid UTF-8 written as \xNN (valid UTF-8 kept).
std::string printable_log_text(std::string_view text);

// Where one component's lines go in a process that hosts several (cinefleet-host, ADR 0010): its own
// file (stderr when `file` is empty), with its name and level in every line, as it logs when it runs
// alone. A thread logs through the route ScopedLogRoute gives it; a thread without one (a DDS thread)
// through the process's own name. Routes must outlive the threads that log through them.
class LogRoute {
 public:
  LogRoute(const std::string& name, const std::string& level, const std::string& file);
  [[nodiscard]] const std::shared_ptr<spdlog::sinks::sink>& sink() const { return sink_; }
  [[nodiscard]] spdlog::level::level_enum level() const { return level_; }

 private:
  std::shared_ptr<spdlog::sinks::sink> sink_;
  spdlog::level::level_enum level_;
};

// The calling thread logs through `route` (null: the process's default) until the object goes.
class ScopedLogRoute {
 public:
  explicit ScopedLogRoute(const LogRoute* route);
  ~ScopedLogRoute();
  ScopedLogRoute(const ScopedLogRoute&) = delete;
  ScopedLogRoute& operator=(const ScopedLogRoute&) = delete;

 private:
  const LogRoute* previous_;
};

// The default logger of a process that hosts several components: each thread's lines through its
// route, the others' to stderr as `process`, at `level`. Lines below `finest` (the finest level any
// route takes) are not even formatted.
void init_host_logging(const std::string& process, const std::string& level, const std::string& finest);
}  // namespace cf
