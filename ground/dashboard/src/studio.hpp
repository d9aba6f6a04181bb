#pragma once
// The page's design desk and player: a mission opened in the page checked as `cinefleet validate` does
// (errors with their lines) and planned as the mission controller plans it (its --plan-only, on its own
// configuration); edited in its text; previewed: flown in simulation by `cinefleet run` at preview speed
// on a domain of its own (nothing of it reaches the live run's), its recording then played in the page.
// And the recordings in `recordings_dir` (the run's run.mcap), played in the page. Runs on the HTTP
// threads: one design and one preview at a time, under its lock.
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cf/common/mission/mission.hpp"
#include "web_server.hpp"

namespace cf::dashboard {

struct StudioSettings {
  std::string bin_dir;         // the cinefleet executables
  std::string work_dir;        // the designed missions and their previews ("" : a new folder in /tmp)
  std::string recordings_dir;  // "" : none offered
  double preview_speed = 8.0;
  double preview_timeout = 900.0;  // mission s
};

class Studio {
 public:
  Studio(StudioSettings settings, const Mission& live);
  ~Studio();
  Studio(const Studio&) = delete;
  Studio& operator=(const Studio&) = delete;

  // POST /api/design/check {"name", "text"}, /api/design/edit {"name", "text", "edits"}, /api/design/preview
  // {"name", "text"}; who: for the log.
  WebReply post(const std::string& path, const std::string& body, const std::string& who);
  // GET /api/replays, /api/replay?file=F, /api/design/preview (its state; with ?replay=1 its replay).
  WebReply get(const std::string& path, const std::map<std::string, std::string>& params);

 private:
  nlohmann::json check(const std::string& name, const std::string& text);
  WebReply start_preview(const std::string& name, const std::string& text, const std::string& who);
  WebReply preview_state(bool replay);
  WebReply recording(const std::string& file);
  std::string design_file(const std::string& name) const;

  StudioSettings settings_;
  const Mission& live_;
  std::mutex mutex_;
  struct Preview {
    int pid = -1;
    std::string out;
    Mission mission;
    double started_wall = 0.0;
    std::optional<int> exit_code;
    std::optional<nlohmann::json> replay;
  };
  std::optional<Preview> preview_;
  int previews_ = 0;                                                       // numbers their folders
  std::map<std::string, std::pair<std::string, nlohmann::json>> replays_;  // file -> (its stamp, document)
};

}  // namespace cf::dashboard
