#pragma once
// Random planning instances for the planner's optimality test and its benchmark: drones with random
// homes and batteries (3-100 %), events 70 s apart, static and lateral shots spread over 300 m on the
// events with random delays, one in five chained after the one before, one in four pinned.
#include <random>
#include <string>

namespace cf::planner {

// `spread`: homes and shots within +-spread metres of the origin (small: drones in each other's way).
inline std::string random_mission_text(std::mt19937& rng, int drones, int shots, int events, double spread = 150.0) {
  std::uniform_real_distribution<double> pos(-spread, spread), u(0, 1);
  auto num = [](double v) { return std::to_string(v); };
  std::string text = "cinefleet: 1\nmission: {id: random}\norigin: {lat: 54.17, lon: 10.13, alt: 0}\ndrones:\n";
  for (int i = 0; i < drones; ++i) {
    text += "  - {id: d" + std::to_string(i) + ", home: {x: " + num(pos(rng)) + ", y: " + num(pos(rng)) +
            "}, battery: " + num(0.03 + 0.97 * u(rng)) + "}\n";
  }
  text += "events:\n";
  for (int i = 0; i < events; ++i) {
    text += "  - {id: E" + std::to_string(i) + ", expected_at: " + num(30 + 70 * i + 40 * u(rng)) + "}\n";
  }
  text += "shots:\n";
  for (int i = 0; i < shots; ++i) {
    const bool chained = i > 0 && u(rng) < 0.2;
    const std::string start = chained ? "{after: s" + std::to_string(i - 1) + "}"
                                      : "{event: E" + std::to_string(rng() % static_cast<unsigned>(events)) +
                                            ", delay: " + std::to_string(static_cast<int>(40 * u(rng))) + "}";
    // A pin only on a sequence's first shot (pins along a chain must agree).
    const std::string pin =
        !chained && u(rng) < 0.25 ? ", drone: d" + std::to_string(rng() % static_cast<unsigned>(drones)) : "";
    const double x = pos(rng), y = pos(rng);
    const std::string head = "  - {id: s" + std::to_string(i) + ", start: " + start + ", ";
    if (u(rng) < 0.5) {
      text += head + "type: static, duration: " + num(10 + 50 * u(rng)) +
              ", rt: {mode: virtual-traj, path: [{x: " + num(x) + ", y: " + num(y) +
              "}], heading: 0}, st: {type: virtual}, params: {z_0: 8}" + pin + "}\n";
    } else {
      text += head + "type: lateral, duration: " + num(10 + 30 * u(rng)) +
              ", rt: {mode: virtual-traj, path: [{x: " + num(x) + ", y: " + num(y) + "}, {x: " + num(x + 40) +
              ", y: " + num(y) + "}], speed: 2}, st: {type: virtual}, params: {y_0: -10, z_0: 5}" + pin + "}\n";
    }
  }
  return text;
}

}  // namespace cf::planner
