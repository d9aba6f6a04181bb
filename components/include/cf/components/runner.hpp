#pragma once
// The main() of every component executable: command line (CLI11), configuration (defaults + host files +
// --set), logging, the mission clock, one participant, the lifecycle, and a clean stop on SIGINT/SIGTERM
// (participants deleted, so no DDS resources are left behind).
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "cf/components/component.hpp"

namespace cf {

class ComponentMain {
 public:
  using Factory = std::function<Result<std::unique_ptr<Component>>(ComponentContext&)>;

  ComponentMain(std::string name, const std::string& description, std::string_view defaults_yaml);
  // Component-specific options are added here before run().
  CLI::App& cli() { return app_; }
  // A flag that, instead of starting the component, runs `fn` on the effective configuration (no DDS)
  // and exits with what it returns: the component's logic offline (the mission controller's --plan-only).
  void add_offline_mode(const std::string& flag, const std::string& description, std::function<int(const Config&)> fn);
  // Adjusts the participant's options from the configuration before it is created (the discovery server
  // makes its participant a server).
  void set_participant_options(std::function<void(const Config&, Participant::Options&)> fn) {
    participant_options_ = std::move(fn);
  }
  // Returns only when it ends before the participant exists (bad options, --help, --print-config, the
  // offline mode); otherwise ends the process in exit_without_leaving (ADR 0010).
  int run(int argc, char** argv, const Factory& make);

 private:
  std::string name_;
  std::string_view defaults_;
  CLI::App app_;
  int domain_ = 0;
  std::vector<std::string> config_files_;
  std::vector<std::string> sets_;
  std::int64_t epoch_ns_ = 0;
  double rate_ = 1.0;
  bool print_config_ = false;
  bool offline_ = false;
  std::function<int(const Config&)> offline_fn_;
  std::function<void(const Config&, Participant::Options&)> participant_options_;
};

}  // namespace cf
