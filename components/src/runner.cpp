#include "cf/components/runner.hpp"

#include <pthread.h>
#include <signal.h>

#include <iostream>
#include <thread>

#include "cf/common/log.hpp"
#include "component_startup.hpp"

namespace cf::embedded {
std::string_view kit_defaults();
}

namespace cf {

ComponentMain::ComponentMain(std::string name, const std::string& description, std::string_view defaults_yaml)
    : name_(std::move(name)), defaults_(defaults_yaml), app_(description, "cinefleet-" + name_) {
  app_.add_option("--domain", domain_, "DDS domain id")->default_val(0)->check(CLI::Range(0, 232));
  app_.add_option("--config", config_files_, "host configuration file(s) overlaid on the defaults, in order");
  app_.add_option("--set", sets_, "override one configuration key: key=value (repeatable)");
  app_.add_option("--epoch-ns", epoch_ns_, "wall time (ns since 1970) of mission time 0; default: now");
  app_.add_option("--rate", rate_, "mission clock rate (simulation faster than real time)")
      ->default_val(1.0)
      ->check(CLI::PositiveNumber);
  app_.add_flag("--print-config", print_config_, "print the effective configuration and exit");
}

void ComponentMain::add_offline_mode(const std::string& flag, const std::string& description,
                                     std::function<int(const Config&)> fn) {
  app_.add_flag(flag, offline_, description);
  offline_fn_ = std::move(fn);
}

int ComponentMain::run(int argc, char** argv, const Factory& make) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app_.exit(e);
  }
  auto config = Config::load({embedded::kit_defaults(), defaults_}, config_files_, sets_);
  if (!config) {
    std::cerr << "cinefleet-" << name_ << ": " << config.error().message << "\n";
    return 2;
  }
  if (print_config_) {
    std::cout << config->dump();
    return 0;
  }
  if (offline_ && offline_fn_) return offline_fn_(*config);
  ConfigReader kit(*config);
  const auto level = kit.get<std::string>("log.level");
  auto dds_options = participant_options(*config, name_, domain_);
  if (auto st = kit.status(); !st || !dds_options) {
    std::cerr << "cinefleet-" << name_ << ": " << (!st ? st.error().message : dds_options.error().message) << "\n";
    return 2;
  }
  if (participant_options_) participant_options_(*config, *dds_options);
  init_logging(name_, level);

  // Block the stop signals in every thread (DDS threads inherit the mask); one thread waits for them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  const ScaledClock clock(epoch_ns_ != 0 ? epoch_ns_ : wall_now_ns(), rate_);
  EventLoop loop(clock);
  std::thread signal_thread([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    if (sig == SIGINT || sig == SIGTERM) loop.stop();
  });

  int rc = 0;
  {
    auto participant = Participant::create(*dds_options);
    if (!participant) {
      spdlog::error("{}", participant.error().message);
      rc = 1;
    } else {
      ComponentContext ctx{*config, **participant, loop, clock};
      auto component = make(ctx);
      Status st = component ? (*component)->configure() : Status(component.error());
      if (st) st = (*component)->activate();
      if (!st) {
        spdlog::error("start-up failed: {}", st.error().message);
        rc = 1;
      } else {
        spdlog::info("active on domain {} (clock rate {})", domain_, rate_);
        loop.run();
        (*component)->deactivate();
        if (const auto wire = (*participant)->wire().summary(); !wire.empty())
          spdlog::warn("bad wire input dropped: {}", wire);
        if (const auto written = (*participant)->written().summary(); !written.empty())
          spdlog::info("samples written: {}", written);
        log_lateness(loop.lateness(), rate_);
        spdlog::info("stopped");
      }
    }
  }
  if (rc != 0) loop.stop();
  // Not a kill: SIGTERM is blocked in every thread, so it only ends the signal thread's sigwait.
  pthread_kill(signal_thread.native_handle(), SIGTERM);  // NOLINT(bugprone-bad-signal-to-kill-thread)
  signal_thread.join();
  exit_without_leaving(rc);
}

}  // namespace cf
