#include "studio.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cf/common/mission/mission_loader.hpp"
#include "cf/dashboard/fleet_view.hpp"
#include "cf/dashboard/mission_text_edit.hpp"
#include "replay_loader.hpp"

extern char** environ;

namespace cf::dashboard {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

WebReply reply(int status, const json& body) {
  return {status, body.dump()};
}

WebReply refuse(int status, const std::string& why) {
  return reply(status, {{"error", why}});
}

// A process started with its output into `log`; its pid, or -1.
int spawn(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  return rc == 0 ? pid : -1;
}

// Runs to its end (at most `timeout` s): its exit code and output, or why not.
Result<std::pair<int, std::string>> run_to_end(const std::vector<std::string>& args, const std::string& log,
                                               double timeout) {
  const int pid = spawn(args, log);
  if (pid < 0) return make_error("cannot start " + args.front());
  const double until = wall_seconds() + timeout;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (wall_seconds() > until) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return make_error(args.front() + " did not finish within " + std::to_string(static_cast<int>(timeout)) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return std::make_pair(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), text.str());
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The body's "name" and "text", or why not.
Result<std::pair<std::string, std::string>> name_and_text(const json& body) {
  if (!body.is_object()) return make_error("the body must be a JSON object");
  if (!body.contains("text") || !body["text"].is_string())
    return make_error("the field 'text' (the mission file) is missing");
  const std::string name = body.value("name", "mission.yaml");
  return std::make_pair(name, body["text"].get<std::string>());
}

Result<std::vector<MissionTextEdit>> edits_of(const json& body) {
  if (!body.contains("edits") || !body["edits"].is_array()) return make_error("the field 'edits' (a list) is missing");
  std::vector<MissionTextEdit> out;
  for (const auto& e : body["edits"]) {
    if (!e.is_object() || !e.contains("shot") || !e["shot"].is_string())
      return make_error("each edit names its 'shot': " + e.dump());
    MissionTextEdit edit;
    edit.shot = e["shot"];
    const auto number = [&](const char* key) -> std::optional<double> {
      if (!e.contains(key)) return std::nullopt;
      if (!e[key].is_number()) return std::nullopt;
      return e[key].get<double>();
    };
    edit.duration = number("duration");
    edit.delay = number("delay");
    if (e.contains("rail_point")) {
      if (!e["rail_point"].is_number_unsigned() || !number("x") || !number("y"))
        return make_error("a rail point edit has 'rail_point' (its index), 'x' and 'y': " + e.dump());
      edit.rail_point = e["rail_point"].get<std::size_t>();
      edit.x = *number("x");
      edit.y = *number("y");
    }
    out.push_back(edit);
  }
  return out;
}

}  // namespace

Studio::Studio(StudioSettings settings, const Mission& live) : settings_(std::move(settings)), live_(live) {
  if (settings_.work_dir.empty()) {
    std::string dir = (fs::temp_directory_path() / "cinefleet-studio-XXXXXX").string();
    if (mkdtemp(dir.data()) != nullptr) settings_.work_dir = dir;
  }
}

Studio::~Studio() {
  const std::lock_guard lock(mutex_);
  if (!preview_ || preview_->exit_code || preview_->pid <= 0) return;
  kill(preview_->pid, SIGTERM);  // cinefleet run stops its processes on it
  int status = 0;
  for (int i = 0; i < 200 && waitpid(preview_->pid, &status, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

std::string Studio::design_file(const std::string& name) const {
  std::string base = fs::path(name).filename().string();
  const bool plain = !base.empty() && std::all_of(base.begin(), base.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '-';
  });
  if (!plain || !(base.ends_with(".yaml") || base.ends_with(".yml"))) base = "mission.yaml";
  return settings_.work_dir + "/" + base;
}

json Studio::check(const std::string& name, const std::string& text) {
  json out = {{"name", name}, {"text", text}, {"errors", json::array()}};
  const MissionLoad load = load_mission_text(text, name);
  for (const auto& d : load.diagnostics)
    out["errors"].push_back({{"line", d.line}, {"path", d.path}, {"message", d.message}, {"text", d.str()}});
  out["ok"] = load.mission.has_value();
  if (!load.mission) return out;
  out["map"] = mission_map(*load.mission);
  // Planned as the mission controller plans it, with its configuration.
  const std::string file = design_file(name);
  std::ofstream(file) << text;
  const auto planned = run_to_end(
      {settings_.bin_dir + "/cinefleet-mission-controller", "--mission", file, "--plan-only", "--plan-format", "json"},
      file + ".plan.log", 60.0);
  if (!planned || planned->first != 0) {
    out["ok"] = false;
    out["plan_error"] = planned ? planned->second : planned.error().message;
    return out;
  }
  // Its last line that opens a JSON object (its log lines come before).
  const std::string& said = planned->second;
  std::size_t at = said.rfind("\n{");
  at = at == std::string::npos ? (said.rfind('{', 0) == 0 ? 0 : std::string::npos) : at + 1;
  json plan =
      at == std::string::npos ? json(nullptr) : json::parse(said.substr(at, said.find('\n', at) - at), nullptr, false);
  if (!plan.is_object()) plan = json::value_t::discarded;
  if (plan.is_discarded()) {
    out["ok"] = false;
    out["plan_error"] = "the mission controller's plan is not JSON: " + planned->second.substr(0, 400);
    return out;
  }
  out["plan"] = std::move(plan);
  return out;
}

WebReply Studio::post(const std::string& path, const std::string& body_text, const std::string& who) {
  const json body = json::parse(body_text, nullptr, false);
  if (body.is_discarded()) return refuse(400, "the body is not JSON");
  auto input = name_and_text(body);
  if (!input) return refuse(400, input.error().message);
  const auto& [name, text] = *input;
  const std::lock_guard lock(mutex_);
  if (path == "/api/design/check") return reply(200, check(name, text));
  if (path == "/api/design/edit") {
    const auto edits = edits_of(body);
    if (!edits) return refuse(400, edits.error().message);
    const auto edited = edit_mission_text(text, *edits);
    if (!edited) return refuse(409, edited.error().message);
    spdlog::info("design {} edited by {} ({} edits)", name, who, edits->size());
    return reply(200, check(name, *edited));
  }
  if (path == "/api/design/preview") return start_preview(name, text, who);
  return refuse(404, "no command " + path);
}

WebReply Studio::start_preview(const std::string& name, const std::string& text, const std::string& who) {
  if (preview_ && !preview_->exit_code) {
    int status = 0;
    if (waitpid(preview_->pid, &status, WNOHANG) == 0) return refuse(409, "a preview runs already: wait for its end");
  }
  json checked = check(name, text);
  if (!checked["ok"].get<bool>()) return reply(400, checked);
  Preview p;
  p.mission = *load_mission_text(text, name).mission;
  p.out = settings_.work_dir + "/preview-" + std::to_string(++previews_);
  fs::create_directories(p.out);
  const std::string file = design_file(name);
  // On a free domain of its own (cinefleet run picks one), at preview speed, in one process, recorded.
  p.pid = spawn({settings_.bin_dir + "/cinefleet", "run", file, "--speed", std::to_string(settings_.preview_speed),
                 "--layout", "single", "--timeout", std::to_string(settings_.preview_timeout), "--out", p.out},
                p.out + "/preview.log");
  if (p.pid < 0) return refuse(500, "cannot start " + settings_.bin_dir + "/cinefleet run");
  p.started_wall = wall_seconds();
  spdlog::info("preview of {} for {}: cinefleet run at {}x into {} (pid {})", name, who, settings_.preview_speed, p.out,
               p.pid);
  preview_ = std::move(p);
  checked["preview"] = {{"state", "running"}, {"out", preview_->out}, {"speed", settings_.preview_speed}};
  return reply(200, checked);
}

WebReply Studio::preview_state(bool replay) {
  if (!preview_) return refuse(404, "no preview yet: check a mission, then preview it");
  auto& p = *preview_;
  if (!p.exit_code) {
    int status = 0;
    if (waitpid(p.pid, &status, WNOHANG) == p.pid)
      p.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  json out = {{"out", p.out}, {"speed", settings_.preview_speed}, {"mission", p.mission.id}};
  if (!p.exit_code) {
    out["state"] = "running";
    out["mission_time"] = (wall_seconds() - p.started_wall) * settings_.preview_speed;  // roughly: start-up included
    return reply(replay ? 409 : 200, out);
  }
  const json report = json::parse(read_text(p.out + "/report.json"), nullptr, false);
  out["state"] = "done";
  out["exit_code"] = *p.exit_code;
  if (!report.is_discarded()) {
    out["final_state"] = report.value("final_state", "");
    out["message"] = report.value("message", "");
  } else {
    out["log"] = read_text(p.out + "/preview.log").substr(0, 4000);
  }
  if (!replay) return reply(200, out);
  if (!p.replay) {
    auto doc = replay_document(p.out + "/run.mcap", p.mission);
    if (!doc) return refuse(500, doc.error().message);
    p.replay = std::move(*doc);
  }
  json doc = *p.replay;
  doc["preview"] = out;
  return reply(200, doc);
}

WebReply Studio::recording(const std::string& file) {
  if (settings_.recordings_dir.empty()) return refuse(404, "no recordings folder (dashboard.recordings_dir)");
  if (file.empty() || file.find('/') != std::string::npos || !file.ends_with(".mcap"))
    return refuse(400, "file: '" + file + "' is not the name of a recording (NAME.mcap) in the recordings folder");
  const std::string path = settings_.recordings_dir + "/" + file;
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) return refuse(404, "no recording " + path);
  const std::string stamp =
      std::to_string(size) + "@" + std::to_string(fs::last_write_time(path, ec).time_since_epoch().count());
  auto& cached = replays_[file];
  if (cached.first != stamp) {
    auto doc = replay_document(path, live_);
    if (!doc) {
      replays_.erase(file);
      return refuse(409, doc.error().message);
    }
    cached = {stamp, std::move(*doc)};
  }
  return reply(200, cached.second);
}

WebReply Studio::get(const std::string& path, const std::map<std::string, std::string>& params) {
  const std::lock_guard lock(mutex_);
  if (path == "/api/design/preview") return preview_state(params.count("replay") != 0);
  if (path == "/api/replay") {
    const auto f = params.find("file");
    return recording(f == params.end() ? "" : f->second);
  }
  json list = json::array();
  std::error_code ec;
  if (!settings_.recordings_dir.empty()) {
    for (const auto& e : fs::directory_iterator(settings_.recordings_dir, ec)) {
      if (e.path().extension() != ".mcap") continue;
      list.push_back({{"file", e.path().filename().string()}, {"bytes", e.file_size(ec)}});
    }
  }
  return reply(200, {{"mission", live_.id}, {"recordings", list}});
}

}  // namespace cf::dashboard
