// cinefleet: the command line of the ground station.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cf/common/mission/mission_loader.hpp"
#include "cf/components/participant.hpp"
#include "cf/components/security_documents.hpp"
#include "dds_tools.hpp"
#include "import_command.hpp"
#include "record_command.hpp"
#include "replay_command.hpp"
#include "run_command.hpp"
#include "run_settings.hpp"

namespace {

int last_domain() {
  std::ifstream in("/tmp/cinefleet-last-domain");
  int d = 0;
  return in >> d ? d : 0;
}

std::string bin_dir(const char* argv0) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return (ec ? std::filesystem::absolute(argv0) : self).parent_path().string();
}

// Becomes the component executable args[0] (returns only when it cannot be started).
int exec_component(std::vector<std::string> args, const std::string& command) {
  std::vector<char*> c_args;
  for (auto& a : args) c_args.push_back(a.data());
  c_args.push_back(nullptr);
  ::execv(c_args[0], c_args.data());
  std::cerr << "cinefleet " << command << ": cannot start " << args[0] << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("cinefleet: plan and run cinematography missions with a team of drones", "cinefleet");
  app.require_subcommand(1);

  auto* validate = app.add_subcommand("validate", "check mission files without flying (exit 0 when all are valid)");
  std::vector<std::string> files;
  validate->add_option("files", files, "mission files")->required();

  auto* run = app.add_subcommand("run", "run a mission in simulation, its components in processes of a layout");
  cf::cli::RunOptions ro;
  run->add_option("mission", ro.mission, "mission file")->required();
  run->add_option("--speed", ro.speed, "mission clock rate (K times real time)")
      ->default_val(1.0)
      ->check(CLI::Range(0.1, 200.0));
  run->add_option("--out", ro.out_dir, "output folder (default out/<mission>-<time>)");
  run->add_option("--domain", ro.domain, "DDS domain id (default: a free one)")->check(CLI::Range(0, 232));
  run->add_option("--timeout", ro.timeout, "give up after this many mission seconds")->default_val(900.0);
  run->add_flag("--manual-events", ro.manual_events,
                "do not raise manual events at their expected time: send them with `cinefleet event`");
  run->add_option("--qos", ro.profiles_file, "QoS profiles XML (default: built-in loopback)");
  run->add_option("--host", ro.host,
                  "the processes this host runs: all (one machine), ground, or a drone id (deploy/README)")
      ->default_val("all");
  run->add_option("--host-file", ro.host_file, "this host's settings (deploy/hosts/*.yaml), before --set")
      ->check(CLI::ExistingFile);
  run->add_option("--secure", ro.security_dir,
                  "DDS Security on, with this PKI folder (deploy/security/make-pki.sh DIR ground DRONE...)")
      ->check(CLI::ExistingDirectory);
  run->add_option("--epoch-ns", ro.epoch_ns, "mission time 0, wall ns since 1970 (required with --host)");
  run->add_option("--layout", ro.layout,
                  "processes (each component its own; the default), per-drone (a process per drone stack, the "
                  "ground's, the simulator's) or single (one process); default: the host file's launch.layout");
  std::string dashboard_port;
  auto* dashboard = run->add_option("--dashboard", dashboard_port,
                                    "serve the director's dashboard from the ground host: --dashboard (port 8080) or "
                                    "--dashboard=PORT (0: a free one); its address is printed (docs/dashboard.md)")
                        ->expected(0, 1)
                        ->check(CLI::Range(0, 65535));
  bool no_record = false;
  run->add_flag("--no-record", no_record, "do not record the run (by default: OUT/run.mcap, see docs/recording.md)");
  run->add_option("--apart", ro.apart, "a component that keeps a process of its own in any layout (repeatable)");
  run->add_option("--set", ro.settings,
                  "[DRONE:]KEY=VALUE: a component setting, on every drone or on DRONE only "
                  "(e.g. drone2:shot_executor.vision.enabled=false)");

  auto* plan =
      app.add_subcommand("plan", "plan a mission without flying: who flies what, when, and the planned conflicts");
  std::string plan_mission;
  std::vector<std::string> plan_sets;
  plan->add_option("mission", plan_mission, "mission file (YAML)")->required()->check(CLI::ExistingFile);
  plan->add_option("--set", plan_sets, "planner.KEY=VALUE: a planner setting (repeatable)");

  auto* import = app.add_subcommand("import", "convert a MultiDrone dashboard mission (XML) into cinefleet YAML");
  std::string import_file, import_out, import_home;
  cf::XmlImportOptions import_options;
  import->add_option("file", import_file, "mission XML")->required()->check(CLI::ExistingFile);
  import->add_option("-o,--output", import_out, "write the YAML here (default: standard output)");
  import->add_option("--home", import_home,
                     "X,Y: the first drone's home in the mission's local frame (metres east, north of the origin)");
  import->add_option("--expected-at", import_options.expected_at, "planning estimate of the event's time (s)")
      ->default_val(60.0)
      ->check(CLI::Range(0.0, 86400.0));
  import->add_option("--endurance", import_options.endurance,
                     "seconds of flight of each drone on a full battery (default: the format's 1200)");
  import->add_option("--target-speed", import_options.target_speed,
                     "m/s of the simulated targets (default: the formation speed)");

  int domain = -1;
  std::string qos;
  std::string dds_host_file;
  std::string secure_dir, secure_identity = "ground";
  auto add_dds = [&](CLI::App* sub) {
    sub->add_option("--domain", domain, "DDS domain id (default: the last `cinefleet run`)")->check(CLI::Range(0, 232));
    sub->add_option("--qos", qos, "QoS profiles XML (default: built-in loopback)");
    sub->add_option("--host-file", dds_host_file, "this host's file (deploy/hosts/*.yaml): its QoS and peers")
        ->check(CLI::ExistingFile);
    sub->add_option("--secure", secure_dir, "DDS Security PKI folder (the run's --secure)")
        ->check(CLI::ExistingDirectory);
    sub->add_option("--identity", secure_identity, "whose certificate in it")->default_val("ground");
  };
  auto* event = app.add_subcommand("event", "raise an event in a running mission");
  std::string event_id;
  double event_timeout = 5.0;
  event->add_option("name", event_id, "event id")->required();
  event->add_option("--timeout", event_timeout, "seconds to wait for the mission controller")->default_val(5.0);
  add_dds(event);
  auto* alarm = app.add_subcommand(
      "alarm", "land a drone (or every drone) now: it abandons its plan and lands at its closest reachable site");
  std::string alarm_drone, alarm_message = "operator alarm";
  double alarm_timeout = 5.0;
  alarm->add_option("drone", alarm_drone, "drone id (empty: every drone)");
  alarm->add_option("--message", alarm_message, "why, for the drones' log and the report");
  alarm->add_option("--timeout", alarm_timeout, "seconds to wait for the drones to confirm")->default_val(5.0);
  bool alarm_trace = false;
  alarm->add_flag("--trace", alarm_trace, "print when each participant, alarm reader and status was seen");
  add_dds(alarm);
  auto* status = app.add_subcommand("status", "show the mission and every drone");
  double status_seconds = 1.5;
  status->add_option("--seconds", status_seconds, "how long to listen")->default_val(1.5);
  add_dds(status);
  auto* topics = app.add_subcommand("topics", "list the topics on the domain: types, writers, readers");
  double topics_seconds = 2.0;
  topics->add_option("--seconds", topics_seconds, "how long to listen to discovery")->default_val(2.0);
  add_dds(topics);
  auto* echo = app.add_subcommand("echo", "print the samples of a topic as JSON lines");
  std::string echo_topic;
  int echo_count = 0;
  double echo_seconds = 0;
  echo->add_option("topic", echo_topic, "topic name, e.g. cinefleet/fleet_state")->required();
  echo->add_option("--count", echo_count, "stop after this many samples (0: never)")->default_val(0);
  echo->add_option("--seconds", echo_seconds, "stop after this many seconds (0: never)")->default_val(0);
  std::string echo_drone;
  echo->add_option("--drone", echo_drone, "an on-board topic: on board this drone only (default: every drone)");
  std::string echo_from;
  echo->add_option("--from", echo_from, "the samples a recording (.mcap) holds, instead of the domain's")
      ->check(CLI::ExistingFile);
  add_dds(echo);
  auto* record = app.add_subcommand("record", "record every topic of the domain into an MCAP file (Foxglove opens it)");
  cf::cli::RecordOptions record_options;
  std::string recover_from;
  record->add_option("-o,--output", record_options.output, "the MCAP file to write")->required();
  record->add_option("--drone", record_options.drones, "record this drone's topics (repeatable; default: every drone)");
  record->add_option("--seconds", record_options.seconds, "stop after this many seconds (0: at SIGINT or SIGTERM)")
      ->default_val(0.0);
  record->add_option("--flush", record_options.flush_period, "seconds between chunks written to disk")
      ->default_val(1.0)
      ->check(CLI::Range(0.05, 60.0));
  record
      ->add_option("--recover", recover_from,
                   "instead of recording: write --output from what a killed recording left (its whole chunks)")
      ->check(CLI::ExistingFile);
  record->add_flag("--link-only", record_options.link_only,
                   "only what crosses the radio link: the fleet's topics and the drones' cinefleet/* ones (a "
                   "ground host's recording; implied by --secure with the ground's identity)");
  record->add_flag("--images", record_options.images,
                   "the drones' camera images too (onboard/camera_image: 10 JPEGs a second per drone, which a "
                   "simulator renders only while they are read)");
  record->add_flag("--autopilot-link", record_options.autopilot_link,
                   "the simulated autopilot's link too (sim/autopilot_*: what the vehicle layer's topics carry "
                   "again; MAVLink, not DDS, on a real drone)");
  add_dds(record);
  auto* replay = app.add_subcommand("replay", "publish a recording again on a domain, with its timing");
  cf::cli::ReplayOptions replay_options;
  replay->add_option("file", replay_options.file, "the recording (.mcap)")->required()->check(CLI::ExistingFile);
  replay->add_option("--speed", replay_options.speed, "K times the recorded pace")
      ->default_val(1.0)
      ->check(CLI::Range(0.01, 1000.0));
  replay->add_option("--topics", replay_options.topics,
                     "only these: DDS topics or channel names, globs allowed (cinefleet/fleet_state, onboard/*, "
                     "/drone1/*)");
  replay->add_option("--lead", replay_options.lead, "seconds for the domain's readers to match before the first sample")
      ->default_val(1.5);
  replay->add_flag("--force", replay_options.force,
                   "publish even on a domain where a live system writes the recorded topics");
  add_dds(replay);
  auto* studio = app.add_subcommand(
      "dashboard",
      "the director's dashboard on its own: design and preview missions, replay recordings, and watch "
      "a mission running on the domain (docs/dashboard.md)");
  std::string studio_mission, studio_recordings;
  int studio_port = 8080;
  std::vector<std::string> studio_sets;
  studio->add_option("mission", studio_mission, "the mission it watches and whose recordings it plays")
      ->required()
      ->check(CLI::ExistingFile);
  studio->add_option("--port", studio_port, "HTTP port (0: a free one, printed)")->check(CLI::Range(0, 65535));
  studio->add_option("--recordings", studio_recordings, "the folder of the recordings it offers (a run's output)")
      ->check(CLI::ExistingDirectory);
  studio->add_option("--set", studio_sets, "dashboard.KEY=VALUE (repeatable)");
  studio->add_option("--domain", domain, "DDS domain id (default: the last `cinefleet run`)")
      ->check(CLI::Range(0, 232));
  studio
      ->add_option("--host-file", dds_host_file,
                   "this host's file (deploy/hosts/ground.yaml): its dashboard and dds sections")
      ->check(CLI::ExistingFile);
  auto* info = app.add_subcommand("info", "what an MCAP recording holds: topics, counts, rates, gaps, duration");
  std::string info_file;
  info->add_option("file", info_file, "the recording")->required()->check(CLI::ExistingFile);
  auto* report = app.add_subcommand(
      "report", "rebuild report.json and report.png of a run, from its output folder or from a recording (.mcap)");
  std::string report_mission, report_source, report_out;
  report->add_option("mission", report_mission, "mission file")->required();
  report->add_option("source", report_source, "the run's output folder, or a recording of it (FILE.mcap)")->required();
  report->add_option("--out", report_out, "where a recording's report goes (default: beside it, NAME-report/)");

  auto* security =
      app.add_subcommand("security", "the DDS Security documents of the topic table (make-pki.sh signs them)");
  security->require_subcommand(1);
  auto* governance = security->add_subcommand("governance", "print the governance (every topic encrypted)");
  auto* permissions = security->add_subcommand("permissions", "print what a host may publish and read");
  std::string security_host;
  permissions->add_option("host", security_host, "ground, or a drone id")->required();
  auto* subject = security->add_subcommand("subject", "print a host's certificate subject (RFC 2253)");
  subject->add_option("host", security_host, "ground, or a drone id")->required();
  bool openssl_form = false;
  subject->add_flag("--openssl", openssl_form, "in openssl's -subj form");

  CLI11_PARSE(app, argc, argv);
  if (governance->parsed()) {
    std::cout << cf::security::governance_xml();
    return 0;
  }
  if (permissions->parsed()) {
    std::cout << cf::security::permissions_xml(security_host);
    return 0;
  }
  if (subject->parsed()) {
    std::cout << (openssl_form ? cf::security::openssl_subject_of(security_host)
                               : cf::security::subject_of(security_host))
              << "\n";
    return 0;
  }
  cf::cli::DdsOptions dds{domain >= 0 ? domain : last_domain(), {}, {}};
  if (!dds_host_file.empty()) {
    if (auto st = cf::cli::apply_host_file(dds_host_file, dds); !st) {
      std::cerr << "cinefleet: " << st.error().message << "\n";
      return 2;
    }
  }
  if (!qos.empty()) dds.profiles_file = qos;
  dds.security_dir = secure_dir;
  dds.security_identity = secure_identity;

  if (validate->parsed()) {
    int bad = 0;
    for (const auto& f : files) {
      const auto load = cf::load_mission_file(f);
      for (const auto& d : load.diagnostics) std::cout << d.str() << "\n";
      if (!load.mission) ++bad;
    }
    return bad == 0 ? 0 : 1;
  }
  if (plan->parsed()) {
    // The mission controller plans with its own configuration: the same plan as a run would fly.
    std::vector<std::string> args{bin_dir(argv[0]) + "/cinefleet-mission-controller", "--mission", plan_mission,
                                  "--plan-only"};
    for (const auto& s : plan_sets) args.insert(args.end(), {"--set", s});
    return exec_component(std::move(args), "plan");
  }
  if (studio->parsed()) {
    // The host file's dashboard and dds sections (a ground host's), then this command's own, then --set:
    // routed as cinefleet run routes them.
    std::vector<std::string> sets;
    if (!dds_host_file.empty()) {
      auto from_file = cf::cli::host_file_settings(dds_host_file);
      if (!from_file) {
        std::cerr << "cinefleet dashboard: " << from_file.error().message << "\n";
        return 2;
      }
      sets = std::move(*from_file);
    }
    if (studio->count("--port") > 0 || dds_host_file.empty())
      sets.push_back("dashboard.port=" + std::to_string(studio_port));
    if (!studio_recordings.empty())
      sets.push_back("dashboard.recordings_dir=" + std::filesystem::absolute(studio_recordings).string());
    sets.insert(sets.end(), studio_sets.begin(), studio_sets.end());
    const auto mission = cf::load_valid_mission(studio_mission);
    if (!mission) {
      std::cerr << "cinefleet dashboard: " << mission.error().message << "\n";
      return 2;
    }
    const auto routed = cf::cli::route_settings(*mission, sets);
    if (!routed) {
      std::cerr << "cinefleet dashboard: " << routed.error().message << "\n";
      return 2;
    }
    std::vector<std::string> args{bin_dir(argv[0]) + "/cinefleet-dashboard", "--mission", studio_mission, "--domain",
                                  std::to_string(dds.domain)};
    for (const auto& a : routed->arguments("dashboard", "")) args.push_back(a);
    return exec_component(std::move(args), "dashboard");
  }
  if (import->parsed()) return cf::cli::import_command(import_file, import_out, import_home, import_options);
  // A command on DDS ends its process without its participant announcing its departure (ADR 0010).
  if (run->parsed()) {
    ro.bin_dir = bin_dir(argv[0]);
    ro.record = !no_record;
    if (dashboard->count() > 0) ro.dashboard_port = dashboard_port.empty() ? 8080 : std::stoi(dashboard_port);
    cf::exit_without_leaving(cf::cli::run_command(ro));
  }
  if (event->parsed()) cf::exit_without_leaving(cf::cli::event_command(dds, event_id, event_timeout));
  if (alarm->parsed())
    cf::exit_without_leaving(cf::cli::alarm_command(dds, alarm_drone, alarm_message, alarm_timeout, alarm_trace));
  if (status->parsed()) cf::exit_without_leaving(cf::cli::status_command(dds, status_seconds));
  if (topics->parsed()) cf::exit_without_leaving(cf::cli::topics_command(dds, topics_seconds));
  if (info->parsed()) return cf::cli::info_command(info_file);
  if (replay->parsed()) cf::exit_without_leaving(cf::cli::replay_command(dds, replay_options));
  if (record->parsed()) {
    if (!recover_from.empty()) return cf::cli::recover_command(recover_from, record_options.output);
    cf::exit_without_leaving(cf::cli::record_command(dds, record_options));
  }
  if (echo->parsed() && !echo_from.empty())
    return cf::cli::echo_recorded(echo_from, echo_topic, echo_drone, echo_count);
  if (echo->parsed())
    cf::exit_without_leaving(cf::cli::echo_command(dds, echo_topic, echo_drone, echo_count, echo_seconds));
  if (report->parsed()) {
    const std::string exe = bin_dir(argv[0]) + "/cinefleet-report";
    std::vector<std::string> args{exe, report_mission, report_source};
    if (!report_out.empty()) args.insert(args.end(), {"--out", report_out});
    std::vector<char*> c_args;
    for (auto& a : args) c_args.push_back(a.data());
    c_args.push_back(nullptr);
    ::execv(c_args[0], c_args.data());
    std::cerr << "cinefleet report: cannot start " << exe << "\n";
    return 1;
  }
  return 0;
}
