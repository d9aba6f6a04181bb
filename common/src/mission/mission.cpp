#include "cf/common/mission/mission.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace cf {
namespace {

template <typename T>
const T* find_by_id(const std::vector<T>& items, const std::string& id) {
  const auto it = std::find_if(items.begin(), items.end(), [&](const T& x) { return x.id == id; });
  return it == items.end() ? nullptr : &*it;
}

template <typename E, std::size_t N>
const char* name_of(const std::array<std::pair<E, const char*>, N>& table, E v) {
  for (const auto& [e, n] : table) {
    if (e == v) return n;
  }
  return "?";
}

template <typename E, std::size_t N>
std::optional<E> parse(const std::array<std::pair<E, const char*>, N>& table, const std::string& s) {
  for (const auto& [e, n] : table) {
    if (s == n) return e;
  }
  return std::nullopt;
}

constexpr std::array<std::pair<ShotType, const char*>, 9> kShotTypes{{{ShotType::Static, "static"},
                                                                      {ShotType::FlyThrough, "fly-through"},
                                                                      {ShotType::Elevator, "elevator"},
                                                                      {ShotType::Chase, "chase"},
                                                                      {ShotType::Lead, "lead"},
                                                                      {ShotType::Flyby, "flyby"},
                                                                      {ShotType::Lateral, "lateral"},
                                                                      {ShotType::Establish, "establish"},
                                                                      {ShotType::Orbit, "orbit"}}};
constexpr std::array<std::pair<RtMode, const char*>, 3> kRtModes{{{RtMode::VirtualTraj, "virtual-traj"},
                                                                  {RtMode::VirtualPath, "virtual-path"},
                                                                  {RtMode::ActualTarget, "actual-target"}}};
constexpr std::array<std::pair<StType, const char*>, 3> kStTypes{
    {{StType::None, "none"}, {StType::Virtual, "virtual"}, {StType::Real, "real"}}};
constexpr std::array<std::pair<Framing, const char*>, 7> kFramings{{{Framing::ExtremeLong, "extreme-long"},
                                                                    {Framing::VeryLong, "very-long"},
                                                                    {Framing::Long, "long"},
                                                                    {Framing::Medium, "medium"},
                                                                    {Framing::MediumCloseUp, "medium-close-up"},
                                                                    {Framing::CloseUp, "close-up"},
                                                                    {Framing::OverTheShoulder, "over-the-shoulder"}}};

}  // namespace

const ShotSpec* Mission::shot(const std::string& key) const {
  return find_by_id(shots, key);
}
const EventSpec* Mission::event(const std::string& key) const {
  return find_by_id(events, key);
}
const TargetSpec* Mission::target(const std::string& key) const {
  return find_by_id(targets, key);
}
const DroneSpec* Mission::drone(const std::string& key) const {
  return find_by_id(drones, key);
}

const char* to_string(ShotType t) {
  return name_of(kShotTypes, t);
}
const char* to_string(RtMode m) {
  return name_of(kRtModes, m);
}
const char* to_string(StType t) {
  return name_of(kStTypes, t);
}
const char* to_string(Framing f) {
  return name_of(kFramings, f);
}
std::optional<ShotType> shot_type_from_string(const std::string& s) {
  return parse(kShotTypes, s);
}
std::optional<RtMode> rt_mode_from_string(const std::string& s) {
  return parse(kRtModes, s);
}
std::optional<StType> st_type_from_string(const std::string& s) {
  return parse(kStTypes, s);
}
std::optional<Framing> framing_from_string(const std::string& s) {
  return parse(kFramings, s);
}

}  // namespace cf
