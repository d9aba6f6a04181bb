#pragma once
// What it takes to start a component, alone (its own executable, cinefleet-NAME) or hosted with others
// in one process (cinefleet-host, ADR 0010): its name, what it does, its defaults, its own command-line
// options and how to make it. Each component defines one; the two mains read nothing else.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cf/components/component.hpp"

namespace cf {

// The values of a component's own options, by name without the dashes ("drone" for --drone).
class ComponentArgs {
 public:
  explicit ComponentArgs(std::map<std::string, std::string> values) : values_(std::move(values)) {}
  // Empty when not given.
  [[nodiscard]] const std::string& get(const std::string& name) const;

 private:
  std::map<std::string, std::string> values_;
};

struct ComponentSpec {
  struct Option {
    std::string name;  // the flag without its dashes
    std::string description;
    bool required = false;
  };
  // A flag that, instead of starting the component, runs its logic offline on the effective
  // configuration (no DDS) and exits with what it returns (the mission controller's --plan-only).
  struct OfflineMode {
    std::string flag;
    std::string description;
    std::function<int(const Config&, const ComponentArgs&)> run;
  };
  using Factory = std::function<Result<std::unique_ptr<Component>>(ComponentContext&, const ComponentArgs&)>;

  std::string name;  // "scheduler": cinefleet-scheduler; its settings section is scheduler
  std::string description;
  std::string_view defaults;  // its config/default.yaml
  std::vector<Option> options;
  Factory make;
  std::optional<OfflineMode> offline{};
};

// The spec of a component on board one drone whose one option is --drone (its constructor takes the
// context and the drone's id).
template <typename ComponentType>
ComponentSpec on_board_component(std::string name, std::string description, std::string_view defaults) {
  return {std::move(name),
          std::move(description),
          defaults,
          {{"drone", "id of the drone it runs on", true}},
          [](ComponentContext& ctx, const ComponentArgs& args) -> Result<std::unique_ptr<Component>> {
            return std::unique_ptr<Component>(new ComponentType(ctx, args.get("drone")));
          }};
}

// The main() of a component's own executable: its options, the kit's (--domain, --config, --set, ...).
// Returns only when it ends before its participant exists; otherwise ends the process in
// exit_without_leaving (ADR 0010).
int run_component(const ComponentSpec& spec, int argc, char** argv);

}  // namespace cf
