#include "cf/components/component_host.hpp"

#include <pthread.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <optional>
#include <thread>

#include "cf/common/log.hpp"
#include "component_startup.hpp"

namespace cf::embedded {
std::string_view kit_defaults();
}

namespace cf {
namespace {

constexpr const char* kComponentFlag = "--component";

struct HostedComponent {
  const ComponentSpec* spec = nullptr;
  std::string instance;  // its name in the logs
  std::string log_file;
  std::string thread;  // the loop thread it shares with the others naming it; empty: one of its own
  std::map<std::string, std::string> values;  // its own options
  std::vector<std::string> config_files, sets;
  std::optional<Config> config;
  std::unique_ptr<LogRoute> route;
  std::unique_ptr<EventLoop> loop;
  std::unique_ptr<ComponentContext> context;
  std::unique_ptr<Component> component;
};

// argv split at each --component: the host's own arguments (argv[0] first), then one list per component
// (its name first).
std::vector<std::vector<std::string>> split_at_components(int argc, char** argv) {
  std::vector<std::vector<std::string>> parts(1);
  for (int i = 0; i < argc; ++i) {
    if (std::string(argv[i]) == kComponentFlag) {
      parts.emplace_back();
      continue;
    }
    parts.back().emplace_back(argv[i]);
  }
  return parts;
}

std::string known_names(const std::vector<ComponentSpec>& registry) {
  std::string out;
  for (const auto& s : registry) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

// Parses one component's arguments; on --help prints its options and sets `exit_code` to 0.
Status parse_component(const std::vector<std::string>& args, const std::vector<ComponentSpec>& registry,
                       HostedComponent& out, std::optional<int>& exit_code) {
  if (args.empty()) return make_error(std::string(kComponentFlag) + " without a component name");
  const auto it =
      std::find_if(registry.begin(), registry.end(), [&](const ComponentSpec& s) { return s.name == args[0]; });
  if (it == registry.end())
    return make_error("no component '" + args[0] + "' to host (this host has: " + known_names(registry) + ")");
  out.spec = &*it;
  CLI::App app(it->description, "cinefleet-host --component " + it->name);
  std::string as;
  app.add_option("--as", as, "its name in the logs (default: NAME-DRONE, or NAME)");
  app.add_option("--log-file", out.log_file, "its log file (default: stderr)");
  app.add_option("--thread", out.thread,
                 "run its event loop on the thread of this name, with the other components naming it "
                 "(default: a thread of its own)");
  app.add_option("--config", out.config_files, "configuration file(s) overlaid on its defaults, in order");
  app.add_option("--set", out.sets, "override one of its configuration keys: key=value (repeatable)");
  for (const auto& o : it->options) {
    auto* option = app.add_option("--" + o.name, out.values[o.name], o.description);
    if (o.required) option->required();
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend() - 1);  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != 0) return make_error(it->name + ": " + e.what());
    exit_code = app.exit(e);  // --help
    return {};
  }
  const std::string& drone = out.values.count("drone") != 0 ? out.values["drone"] : std::string();
  out.instance = !as.empty() ? as : drone.empty() ? it->name : it->name + "-" + drone;
  return {};
}

// The first dds.* setting two participants' options differ in, or empty.
std::string first_difference(const Participant::Options& a, const Participant::Options& b) {
  if (a.profiles_file != b.profiles_file) return "dds.profiles_file";
  if (a.participant_profile != b.participant_profile) return "dds.participant_profile";
  if (a.initial_peers != b.initial_peers) return "dds.initial_peers";
  if (a.discovery_servers != b.discovery_servers) return "dds.discovery_servers";
  if (a.security_dir != b.security_dir) return "dds.security.dir";
  if (a.security_identity != b.security_identity) return "dds.security.identity";
  return {};
}

// Every component's configuration, and the one participant they share; errors name the component.
Result<Participant::Options> configure_all(std::vector<std::unique_ptr<HostedComponent>>& hosted,
                                           const std::string& process, int domain, std::string& finest_level) {
  std::optional<Participant::Options> shared;
  const HostedComponent* first = nullptr;
  auto finest = spdlog::level::off;
  for (auto& h : hosted) {
    auto config = Config::load({embedded::kit_defaults(), h->spec->defaults}, h->config_files, h->sets);
    if (!config) return make_error(h->instance + ": " + config.error().message);
    h->config = std::move(*config);
    ConfigReader kit(*h->config);
    const auto level = kit.get<std::string>("log.level");
    auto options = participant_options(*h->config, process, domain);
    if (auto st = kit.status(); !st) return make_error(h->instance + ": " + st.error().message);
    if (!options) return make_error(h->instance + ": " + options.error().message);
    h->route = std::make_unique<LogRoute>(h->instance, level, h->log_file);
    finest = std::min(finest, h->route->level());
    if (!shared) {
      shared = *options;
      first = h.get();
    } else if (const auto key = first_difference(*shared, *options); !key.empty()) {
      return make_error(h->instance + " and " + first->instance + " differ in " + key +
                        ": components hosted together share one participant");
    }
  }
  finest_level = spdlog::level::to_string_view(finest).data();
  return *shared;
}

// The loop threads of a process: one per --thread name, and one per component without one.
struct LoopThreads {
  std::map<std::string, std::unique_ptr<LoopThread>> named;
  std::vector<std::thread> running;
  std::unique_ptr<EventLoop> loop_for(const HostedComponent& h, const Clock& clock) {
    if (h.thread.empty()) return std::make_unique<EventLoop>(clock);
    auto& shared = named[h.thread];
    if (!shared) shared = std::make_unique<LoopThread>();
    return std::make_unique<EventLoop>(clock, *shared);
  }
  void start(const std::vector<std::unique_ptr<HostedComponent>>& hosted) {
    for (const auto& h : hosted) {
      if (h->thread.empty()) running.emplace_back([loop = h->loop.get()] { loop->run(); });
    }
    for (auto& [name, shared] : named) running.emplace_back([t = shared.get()] { t->run(); });
  }
  void join() {
    for (auto& t : running) t.join();
  }
};

// Makes, configures and activates each component in order, each logging through its own route.
Status start_all(std::vector<std::unique_ptr<HostedComponent>>& hosted, Participant& participant, const Clock& clock,
                 LoopThreads& threads) {
  for (auto& h : hosted) {
    const ScopedLogRoute route(h->route.get());
    h->loop = threads.loop_for(*h, clock);
    h->loop->set_log_route(h->route.get());
    h->context = std::make_unique<ComponentContext>(ComponentContext{*h->config, participant, *h->loop, clock});
    auto made = h->spec->make(*h->context, ComponentArgs(h->values));
    Status st = made ? Status{} : Status(made.error());
    if (st) {
      h->component = std::move(*made);
      st = h->component->configure();
    }
    if (st) st = h->component->activate();
    if (!st) {
      spdlog::error("start-up failed: {}", st.error().message);
      return make_error(h->instance + ": start-up failed: " + st.error().message);
    }
    spdlog::info("active on domain {} (clock rate {}), hosted", participant.domain(), clock.rate());
  }
  return {};
}

}  // namespace

int run_host(const std::vector<ComponentSpec>& registry, int argc, char** argv) {
  const auto parts = split_at_components(argc, argv);
  CLI::App app("cinefleet-host: several components in one process, one DDS participant (components: " +
                   known_names(registry) + ")",
               "cinefleet-host");
  int domain = 0;
  std::int64_t epoch_ns = 0;
  double rate = 1.0;
  std::string process = "host";
  app.add_option("--domain", domain, "DDS domain id")->default_val(0)->check(CLI::Range(0, 232));
  app.add_option("--epoch-ns", epoch_ns, "wall time (ns since 1970) of mission time 0; default: now");
  app.add_option("--rate", rate, "mission clock rate")->default_val(1.0)->check(CLI::PositiveNumber);
  app.add_option("--name", process, "the process's name: its participant's, and in its own log lines")
      ->default_val("host");
  app.footer("Then, for each component: --component NAME [its options] (cinefleet-host --component NAME --help)");
  std::vector<std::string> head(parts[0].rbegin(), parts[0].rend() - 1);
  try {
    app.parse(head);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  LoopThreads threads;  // before the components: their loops go first
  std::vector<std::unique_ptr<HostedComponent>> hosted;
  for (std::size_t k = 1; k < parts.size(); ++k) {
    hosted.push_back(std::make_unique<HostedComponent>());
    std::optional<int> exit_code;
    if (auto st = parse_component(parts[k], registry, *hosted.back(), exit_code); !st) {
      std::cerr << "cinefleet-host: " << st.error().message << "\n";
      return 2;
    }
    if (exit_code) return *exit_code;
  }
  if (hosted.empty()) {
    std::cerr << "cinefleet-host: nothing to host (" << kComponentFlag
              << " NAME ...; components: " << known_names(registry) << ")\n";
    return 2;
  }
  std::string finest;
  auto dds_options = configure_all(hosted, process, domain, finest);
  if (!dds_options) {
    std::cerr << "cinefleet-host: " << dds_options.error().message << "\n";
    return 2;
  }
  init_host_logging(process, "info", finest);

  // Block the stop signals in every thread (DDS and loop threads inherit the mask); this one waits.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  const ScaledClock clock(epoch_ns != 0 ? epoch_ns : wall_now_ns(), rate);
  int rc = 0;
  {
    auto participant = Participant::create(*dds_options);
    if (!participant) {
      spdlog::error("{}", participant.error().message);
      return 1;
    }
    if (auto st = start_all(hosted, **participant, clock, threads); !st) {
      spdlog::error("{}", st.error().message);
      rc = 1;
    } else {
      threads.start(hosted);
      spdlog::info("hosting {} components on {} threads on domain {}", hosted.size(), threads.running.size(), domain);
      int sig = 0;
      sigwait(&signals, &sig);
      for (auto& h : hosted) h->loop->stop();
      threads.join();
      for (auto it = hosted.rbegin(); it != hosted.rend(); ++it) {
        const ScopedLogRoute route((*it)->route.get());
        (*it)->component->deactivate();
        log_lateness((*it)->loop->lateness(), rate);
        spdlog::info("stopped");
      }
    }
    if (const auto wire = (*participant)->wire().summary(); !wire.empty())
      spdlog::warn("bad wire input dropped: {}", wire);
    if (const auto written = (*participant)->written().summary(); !written.empty())
      spdlog::info("samples written: {}", written);
    for (auto it = hosted.rbegin(); it != hosted.rend(); ++it) {
      const ScopedLogRoute route((*it)->route.get());
      (*it)->component.reset();  // its endpoints, before the participant goes
    }
  }
  spdlog::info("stopped");
  exit_without_leaving(rc);
}

}  // namespace cf
