#include "cf/components/component_spec.hpp"

#include "cf/components/runner.hpp"

namespace cf {

const std::string& ComponentArgs::get(const std::string& name) const {
  static const std::string kNone;
  const auto it = values_.find(name);
  return it == values_.end() ? kNone : it->second;
}

int run_component(const ComponentSpec& spec, int argc, char** argv) {
  ComponentMain main(spec.name, spec.description, spec.defaults);
  std::map<std::string, std::string> values;  // CLI11 writes into the elements: their addresses stay
  for (const auto& o : spec.options) {
    auto* option = main.cli().add_option("--" + o.name, values[o.name], o.description);
    if (o.required) option->required();
  }
  if (spec.offline) {
    main.add_offline_mode(spec.offline->flag, spec.offline->description,
                          [&](const Config& config) { return spec.offline->run(config, ComponentArgs(values)); });
  }
  return main.run(argc, argv, [&](ComponentContext& ctx) { return spec.make(ctx, ComponentArgs(values)); });
}

}  // namespace cf
