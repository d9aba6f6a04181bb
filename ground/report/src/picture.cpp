// report.png: a top view of the mission (like the paper's Figs. 8a/9a) over a timeline of every drone's
// actions (Figs. 8b/9b).
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cf/report/report.hpp"

namespace cf::report {
namespace {

using nlohmann::json;

const cv::Scalar kDroneColours[] = {{200, 90, 30}, {40, 40, 210},  {40, 150, 40},
                                    {0, 140, 255}, {160, 40, 160}, {120, 120, 0}};
const cv::Scalar kBlack(30, 30, 30), kGrey(150, 150, 150), kLight(225, 225, 225), kWhite(255, 255, 255);

cv::Scalar colour(std::size_t i) {
  return kDroneColours[i % std::size(kDroneColours)];
}

cv::Scalar lighter(const cv::Scalar& c, double f) {
  return {c[0] + (255 - c[0]) * f, c[1] + (255 - c[1]) * f, c[2] + (255 - c[2]) * f};
}

void text(cv::Mat& img, const std::string& s, cv::Point p, double scale, const cv::Scalar& c, int thick = 1) {
  cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, c, thick, cv::LINE_AA);
}

void dashed(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& c, int thick, int dash = 8) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  for (double s = 0; s < len; s += 2 * dash) {
    const double e = std::min(s + dash, len);
    cv::line(img, a + (b - a) * (s / len), a + (b - a) * (e / len), c, thick, cv::LINE_AA);
  }
}

// Metres (ENU) to pixels of the top view.
struct View {
  double x0, y0, scale;
  int left, top, height;
  cv::Point operator()(const Vec3& p) const {
    return {left + static_cast<int>((p.x() - x0) * scale), top + height - static_cast<int>((p.y() - y0) * scale)};
  }
};

double nice_step(double span) {
  for (double s : {1.0, 2.0, 5.0, 10.0, 20.0, 25.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) {
    if (span / s <= 12) return s;
  }
  return 2000.0;
}

// Draws into the panel `area` of img; everything outside the panel (a large geofence) is clipped.
void top_view(cv::Mat& full, const cv::Rect& area, const Mission& mission, const json& log, const Truth& truth) {
  // Extent: everything drawn.
  std::vector<Vec3> pts;
  for (const auto& d : mission.drones) pts.push_back(d.home);
  for (const auto& s : mission.shots) pts.insert(pts.end(), s.rt_path.begin(), s.rt_path.end());
  for (const auto& [id, track] : truth.drones) {
    for (const auto& s : track) pts.push_back(s.p);
  }
  for (const auto& z : mission.map.no_fly_zones) pts.insert(pts.end(), z.polygon.begin(), z.polygon.end());
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const auto& p : pts) {
    xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x()), ymin = std::min(ymin, p.y()),
    ymax = std::max(ymax, p.y());
  }
  if (pts.empty()) xmin = ymin = -10, xmax = ymax = 10;
  const double margin = 0.08 * std::max(xmax - xmin, ymax - ymin) + 5;
  xmin -= margin, xmax += margin, ymin -= margin, ymax += margin;
  const double scale = std::min(area.width / (xmax - xmin), area.height / (ymax - ymin));
  const int w = static_cast<int>((xmax - xmin) * scale);
  const int h = static_cast<int>((ymax - ymin) * scale);
  cv::Mat img = full(cv::Rect(area.x, area.y, w, h));
  const View v{xmin, ymin, scale, 0, 0, h};
  cv::rectangle(img, cv::Rect(0, 0, w, h), kWhite, cv::FILLED);
  // Grid every nice step, labelled in metres.
  const double step = nice_step(std::max(xmax - xmin, ymax - ymin));
  for (double x = std::ceil(xmin / step) * step; x <= xmax; x += step) {
    cv::line(img, v({x, ymin, 0}), v({x, ymax, 0}), kLight, 1);
    text(img, std::to_string(static_cast<int>(x)), v({x, ymin, 0}) + cv::Point(2, -4), 0.35, kGrey);
  }
  for (double y = std::ceil(ymin / step) * step; y <= ymax; y += step) {
    cv::line(img, v({xmin, y, 0}), v({xmax, y, 0}), kLight, 1);
    text(img, std::to_string(static_cast<int>(y)), v({xmin, y, 0}) + cv::Point(3, -3), 0.35, kGrey);
  }
  cv::rectangle(img, cv::Rect(0, 0, w, h), kGrey, 1);
  text(full, "x east (m)", cv::Point(area.x + w - 80, area.y + h + 16), 0.4, kBlack);
  text(full, "y north (m)", cv::Point(area.x + 4, area.y - 6), 0.4, kBlack);
  // Map: geofence, no-fly zones.
  auto polyline = [&](const std::vector<Vec3>& poly) {
    std::vector<cv::Point> p;
    p.reserve(poly.size());
    for (const auto& q : poly) p.push_back(v(q));
    return p;
  };
  if (mission.map.geofence.size() >= 3) {
    const auto p = polyline(mission.map.geofence);
    for (std::size_t i = 0; i < p.size(); ++i) dashed(img, p[i], p[(i + 1) % p.size()], kGrey, 1, 5);
  }
  for (const auto& z : mission.map.no_fly_zones) {
    cv::Mat overlay = img.clone();
    std::vector<std::vector<cv::Point>> polys{polyline(z.polygon)};
    cv::fillPoly(overlay, polys, cv::Scalar(120, 120, 255));
    cv::addWeighted(overlay, 0.35, img, 0.65, 0, img);
    cv::polylines(img, polys, true, cv::Scalar(30, 30, 200), 2, cv::LINE_AA);
    text(img, "no-fly: " + z.id, polys[0][0] + cv::Point(4, 14), 0.4, cv::Scalar(30, 30, 200));
  }
  // RT paths (dashed, with the shot's name) and the targets' true paths.
  for (const auto& s : mission.shots) {
    for (std::size_t i = 0; i + 1 < s.rt_path.size(); ++i)
      dashed(img, v(s.rt_path[i]), v(s.rt_path[i + 1]), kBlack, 1, 6);
    if (s.rt_path.size() >= 2) {
      cv::arrowedLine(img, v(s.rt_path[s.rt_path.size() - 2]), v(s.rt_path.back()), kBlack, 1, cv::LINE_AA, 0,
                      0.5 * 12 / std::max(12.0, cv::norm(v(s.rt_path.back()) - v(s.rt_path[s.rt_path.size() - 2]))));
    }
    if (!s.rt_path.empty()) cv::circle(img, v(s.rt_path.front()), 3, kBlack, cv::FILLED);
  }
  for (const auto& [id, track] : truth.targets) {
    for (std::size_t i = 1; i < track.size(); i += 1)
      cv::line(img, v(track[i - 1].p), v(track[i].p), cv::Scalar(140, 60, 140), 1, cv::LINE_AA);
    if (!track.empty()) text(img, "target " + id, v(track.back().p) + cv::Point(5, 12), 0.4, cv::Scalar(140, 60, 140));
  }
  // Drone paths: thin in transit, thick while shooting; homes as squares.
  for (std::size_t di = 0; di < mission.drones.size(); ++di) {
    const auto& d = mission.drones[di];
    const auto it = truth.drones.find(d.id);
    const cv::Scalar c = colour(di);
    if (it != truth.drones.end()) {
      std::vector<std::pair<double, double>> shots;
      for (const auto& a : log.value("actions", json::array())) {
        if (a["drone"] == d.id && a["kind"] == "shoot" && a["start"].get<double>() >= 0) {
          shots.emplace_back(a["start"].get<double>(), a["end"].get<double>() < 0 ? 1e9 : a["end"].get<double>());
        }
      }
      const auto& track = it->second;
      for (std::size_t i = 1; i < track.size(); ++i) {
        const bool shooting = std::any_of(
            shots.begin(), shots.end(), [&](const auto& s) { return track[i].t >= s.first && track[i].t <= s.second; });
        cv::line(img, v(track[i - 1].p), v(track[i].p), shooting ? c : lighter(c, 0.45), shooting ? 4 : 1, cv::LINE_AA);
      }
    }
    const cv::Point home = v(d.home);
    cv::rectangle(img, cv::Rect(home.x - 5, home.y - 5, 10, 10), c, cv::FILLED);
    text(img, d.id, home + cv::Point(-20, di % 2 == 0 ? 20 : -10), 0.45, c,
         1);  // alternate sides: homes are often close
  }
  // Shot labels at the start of each shot's flown segment.
  for (const auto& a : log.value("actions", json::array())) {
    if (a["kind"] != "shoot" || a["start"].get<double>() < 0) continue;
    const auto it = truth.drones.find(a["drone"].get<std::string>());
    if (it == truth.drones.end()) continue;
    for (const auto& s : it->second) {
      if (s.t >= a["start"].get<double>()) {
        text(img, a["id"].get<std::string>(), v(s.p) + cv::Point(6, -6), 0.42, kBlack, 1);
        break;
      }
    }
  }
}

void timeline(cv::Mat& img, const cv::Rect& area, const Mission& mission, const json& log) {
  const auto actions = log.value("actions", json::array());
  double t_end = 10;
  for (const auto& a : actions) t_end = std::max({t_end, a["end"].get<double>(), a["start"].get<double>()});
  for (const auto& e : log.value("events", json::array())) t_end = std::max(t_end, e["time"].get<double>());
  t_end *= 1.03;
  const int label_w = 90;
  const int x0 = area.x + label_w, x1 = area.x + area.width - 10;
  auto tx = [&](double t) { return x0 + static_cast<int>((x1 - x0) * t / t_end); };
  const int rows = static_cast<int>(mission.drones.size());
  const int row_h = std::min(46, (area.height - 40) / std::max(1, rows));
  const int axis_y = area.y + rows * row_h + 8;
  const double step = nice_step(t_end);
  for (double t = 0; t <= t_end; t += step) {
    cv::line(img, {tx(t), area.y}, {tx(t), axis_y}, kLight, 1);
    text(img, std::to_string(static_cast<int>(t)), {tx(t) - 8, axis_y + 14}, 0.38, kBlack);
  }
  text(img, "mission time (s)", {x1 - 110, axis_y + 30}, 0.4, kBlack);
  for (int r = 0; r < rows; ++r) {
    const auto& d = mission.drones[static_cast<std::size_t>(r)];
    const cv::Scalar c = colour(static_cast<std::size_t>(r));
    const int y = area.y + r * row_h;
    text(img, d.id, {area.x + 4, y + row_h / 2 + 5}, 0.5, c, 1);
    double prev_end = -1;
    for (const auto& a : actions) {
      if (a["drone"] != d.id) continue;
      const double s = a["start"].get<double>();
      double e = a["end"].get<double>();
      if (s < 0) continue;
      if (e < 0) e = t_end;
      const std::string kind = a["kind"];
      // Between arriving and the shot's start: a chained shot's run-up (light, in the drone's colour), or
      // the wait at the start pose for the event (hatched).
      if (kind == "shoot" && prev_end >= 0 && s > prev_end + 0.5) {
        const cv::Rect gap(tx(prev_end), y + 10, std::max(1, tx(s) - tx(prev_end)), row_h - 20);
        const ShotSpec* spec = mission.shot(a["id"].get<std::string>());
        if (spec != nullptr && !spec->after.empty()) {
          cv::rectangle(img, gap, 0.35 * c + 0.65 * cv::Scalar(255, 255, 255), cv::FILLED);
          cv::rectangle(img, gap, c, 1);
        } else {
          cv::rectangle(img, gap, cv::Scalar(190, 240, 250), cv::FILLED);
          for (int hx = gap.x; hx < gap.x + gap.width; hx += 6)
            cv::line(img, {hx, gap.y + gap.height}, {std::min(hx + 6, gap.x + gap.width), gap.y},
                     cv::Scalar(60, 170, 210), 1);
          if (gap.width > 30) text(img, "wait", {gap.x + 2, gap.y + gap.height - 3}, 0.33, kBlack);
        }
      }
      const cv::Rect bar(tx(s), y + (kind == "shoot" ? 4 : 10), std::max(2, tx(e) - tx(s)),
                         row_h - (kind == "shoot" ? 8 : 20));
      const cv::Scalar fill = kind == "shoot"                        ? c
                              : kind == "take-off" || kind == "land" ? cv::Scalar(110, 110, 110)
                                                                     : cv::Scalar(185, 185, 185);
      cv::rectangle(img, bar, a["state"] == "failed" ? cv::Scalar(0, 0, 200) : fill, cv::FILLED);
      cv::rectangle(img, bar, kBlack, 1);
      std::string label = kind == "shoot"      ? a["id"].get<std::string>()
                          : kind == "take-off" ? "T/O"
                          : kind == "land"     ? "L"
                                               : "";
      if (!label.empty() && bar.width > 8 * static_cast<int>(label.size()) / 2) {
        text(img, label, {bar.x + 3, bar.y + bar.height / 2 + 5}, 0.4, kind == "shoot" ? kWhite : kBlack,
             kind == "shoot" ? 2 : 1);
      }
      prev_end = e;
    }
  }
  // Contingencies: a red mark in the drone's row at the time it happened (re-plans: on the axis).
  for (const auto& c : log.value("contingencies", json::array())) {
    const int x = tx(c["time"].get<double>());
    const auto row = std::find_if(mission.drones.begin(), mission.drones.end(),
                                  [&](const DroneSpec& d) { return d.id == c["drone"]; });
    const int y =
        row == mission.drones.end() ? axis_y - 4 : area.y + static_cast<int>(row - mission.drones.begin()) * row_h + 2;
    const std::vector<cv::Point> mark{{x, y + 10}, {x - 6, y}, {x + 6, y}};
    cv::fillConvexPoly(img, mark, cv::Scalar(0, 0, 230));
    text(img, c["kind"].get<std::string>(), {x + 7, y + 9}, 0.36, cv::Scalar(0, 0, 230));
  }
  // Conflicts: an orange line under each of the pair's rows while their avoidance worked on it.
  for (const auto& c : log.value("conflicts", json::array())) {
    for (const auto& drone : c["drones"]) {
      const auto row =
          std::find_if(mission.drones.begin(), mission.drones.end(), [&](const DroneSpec& d) { return d.id == drone; });
      if (row == mission.drones.end()) continue;
      const int y = area.y + static_cast<int>(row - mission.drones.begin() + 1) * row_h - 3;
      cv::line(img, {tx(c["start"].get<double>()), y}, {std::max(tx(c["end"].get<double>()), tx(c["start"]) + 2), y},
               cv::Scalar(0, 140, 255), 3);
    }
  }
  for (const auto& e : log.value("events", json::array())) {
    const int x = tx(e["time"].get<double>());
    dashed(img, {x, area.y - 6}, {x, axis_y}, cv::Scalar(0, 0, 220), 2, 5);
    text(img, e["id"].get<std::string>() + " t=" + std::to_string(static_cast<int>(e["time"].get<double>())),
         {x + 4, area.y - 8}, 0.42, cv::Scalar(0, 0, 220), 1);
  }
}

}  // namespace

// One drone's camera, as the visual detector kept it (its best frame, the detection drawn), in the right
// column under the tables when there is room: what the vision path saw.
void camera_frame(cv::Mat& img, const Mission& mission, const std::string& dir, int top) {
  const cv::Rect area(img.cols - 380, std::max(top, 430), 320, 240);
  if (area.y + 16 + area.height > 725) return;
  for (const auto& d : mission.drones) {
    const std::string file = dir + "/camera-" + d.id + ".png";
    if (!std::filesystem::exists(file)) continue;
    const cv::Mat frame = cv::imread(file);
    if (frame.empty()) continue;
    text(img, "camera of " + d.id + ": its best frame, detection drawn", {area.x, area.y}, 0.42, kBlack);
    const cv::Rect at(area.x, area.y + 8, area.width, area.height);
    cv::resize(frame, img(at), at.size(), 0, 0, cv::INTER_AREA);
    cv::rectangle(img, at, kGrey, 1);
    return;
  }
}

Status draw_report(const Mission& mission, const json& log, const json& report, const Truth& truth,
                   const std::string& png_file) {
  const int W = 1400, H = 1050;
  cv::Mat img(H, W, CV_8UC3, kWhite);
  const bool ok = report.value("completed", false);
  text(img, "cinefleet  mission " + mission.id + ": " + report.value("final_state", std::string("?")), {20, 32}, 0.8,
       ok ? cv::Scalar(30, 130, 30) : cv::Scalar(0, 0, 200), 2);
  std::string sub = report.value("message", std::string(""));
  if (report.contains("min_separation_m") && report["min_separation_m"].is_number()) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "   min separation %.1f m", report["min_separation_m"].get<double>());
    sub += buf;
  }
  text(img, sub, {20, 58}, 0.5, kBlack);
  text(img, "Top view (ENU): drone paths thin in transit, thick while shooting; dashed: RT paths; squares: homes",
       {20, 84}, 0.45, kGrey);
  top_view(img, cv::Rect(40, 100, W - 440, 600), mission, log, truth);
  // Shot table on the right.
  int y = 120;
  text(img, "shots", {W - 380, y}, 0.55, kBlack, 2);
  for (const auto& s : report.value("shots", json::array())) {
    y += 22;
    char line[160];
    const double pe = s.value("position_error_rms_settled_m", -1.0);
    const double pt = s.value("pointing_error_rms_settled_deg", -1.0);
    std::snprintf(line, sizeof line, "%s (%s) %s", s["id"].get<std::string>().c_str(),
                  s["type"].get<std::string>().c_str(), s["status"].get<std::string>().c_str());
    text(img, line, {W - 380, y}, 0.45, s["status"] == "done" ? kBlack : cv::Scalar(0, 0, 200));
    if (pe >= 0) {
      y += 18;
      std::snprintf(line, sizeof line, "   after 2 s: pos %.2f m rms, pointing %.2f deg rms", pe, pt);
      text(img, line, {W - 380, y}, 0.36, kGrey);
    }
  }
  y += 40;
  text(img, "drones", {W - 380, y}, 0.55, kBlack, 2);
  std::size_t di = 0;
  for (const auto& d : report.value("drones", json::array())) {
    y += 22;
    char line[160];
    std::snprintf(line, sizeof line, "%s  %s  battery %.0f%%  %.0f m", d["id"].get<std::string>().c_str(),
                  d.value("landed", false) ? "landed" : "NOT landed",
                  d["battery_end"].is_number() ? d["battery_end"].get<double>() * 100 : 0.0,
                  d.value("distance_m", 0.0));
    text(img, line, {W - 380, y}, 0.42, colour(di++));
  }
  const auto contingencies = report.value("contingencies", json::array());
  if (!contingencies.empty()) {
    y += 34;
    text(img, "contingencies", {W - 380, y}, 0.55, cv::Scalar(0, 0, 200), 2);
    for (const auto& c : contingencies) {
      y += 18;
      char line[200];
      std::snprintf(line, sizeof line, "t=%.1f %s %s: %s", c["time"].get<double>(),
                    c["drone"].get<std::string>().c_str(), c["kind"].get<std::string>().c_str(),
                    c["message"].get<std::string>().c_str());
      std::string shown = line;
      if (shown.size() > 62) shown = shown.substr(0, 59) + "...";
      text(img, shown, {W - 380, y}, 0.34, kBlack);
    }
  }
  const auto conflicts = report.value("conflicts", json::array());
  if (!conflicts.empty()) {
    y += 34;
    text(img, "conflicts (orange on the timeline)", {W - 380, y}, 0.55, cv::Scalar(0, 110, 230), 2);
    constexpr std::size_t kShown = 6;
    for (std::size_t i = 0; i < std::min(kShown, conflicts.size()); ++i) {
      const auto& c = conflicts[i];
      y += 18;
      char line[200];
      std::snprintf(line, sizeof line, "t=%.1f-%.1f %s/%s closest %.1f m%s", c["start"].get<double>(),
                    c["end"].get<double>(), c["drones"][0].get<std::string>().c_str(),
                    c["drones"][1].get<std::string>().c_str(), c.value("min_distance_m", -1.0),
                    c.value("avoided", true) ? "" : " (not avoided)");
      text(img, line, {W - 380, y}, 0.34, kBlack);
    }
    if (conflicts.size() > kShown) {
      y += 18;
      text(img, "... and " + std::to_string(conflicts.size() - kShown) + " more in report.json", {W - 380, y}, 0.34,
           kGrey);
    }
  }
  camera_frame(img, mission, std::filesystem::path(png_file).parent_path().string(), y + 30);
  text(img,
       "Timeline: grey = navigation (T/O take-off, L land), colour = shots, light = run-up, hatched = waiting for the "
       "event",
       {20, 745}, 0.45, kGrey);
  timeline(img, cv::Rect(40, 775, W - 80, 250), mission, log);
  if (!cv::imwrite(png_file, img)) return make_error("cannot write " + png_file);
  return {};
}

}  // namespace cf::report
