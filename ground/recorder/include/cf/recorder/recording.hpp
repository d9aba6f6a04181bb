#pragma once
// A flight's recording: every sample of every topic, as the CDR it arrived in, on a channel
// per topic and partition of an MCAP file, with the topic's OMG IDL as its schema; and the channels
// Foxglove's Map and 3D panels draw, derived from the drones' and targets' positions (JSON schema
// encoding). Pure logic: samples in, an MCAP writer out; the recorder's DDS side feeds it.
#include <map>
#include <memory>
#include <string>

#include "cf/common/geometry.hpp"
#include "cf/common/mcap/mcap_writer.hpp"

namespace cf::recorder {

// One sample as it came off the wire.
// The views only need to outlive the call that records it.
struct RecordedSample {
  std::string_view topic;      // the DDS topic, "onboard/vehicle_state"
  std::string_view type_name;  // "cinefleet::msg::DroneState"
  std::string_view partition;  // "" or "cinefleet.vehicle.drone1"
  std::span<const std::uint8_t> cdr;
  std::uint64_t log_time = 0;      // ns since the epoch: when the recorder received it
  std::uint64_t publish_time = 0;  // ns: the writer's source timestamp
  std::uint32_t sequence = 0;
};

// Where a drone or a target is, for the derived channels.
struct Position {
  std::string id;
  bool target = false;
  double lat = 0.0, lon = 0.0, alt = 0.0;
  Vec3 enu = Vec3::Zero();
  double yaw = 0.0;             // rad, CCW from east (drones)
  double horizontal_sigma = 0;  // m (target estimates)
  std::uint64_t time = 0;       // ns
};

// The MCAP channel's topic of a DDS topic in a partition: "/cinefleet/plan", "/drone1/onboard/vehicle_state".
std::string channel_topic(const std::string& topic, const std::string& partition);

class Recording {
 public:
  // `idl_text`: the OMG IDL of every type (idl/*.idl as one text), each channel's schema.
  Recording(std::unique_ptr<mcap::Writer> writer, std::string idl_text);
  Status record(const RecordedSample& s);
  Status record_position(const Position& p);
  Status flush() { return writer_->flush(); }
  Status close() { return writer_->close(); }
  // Samples written per channel topic.
  [[nodiscard]] const std::map<std::string, std::uint64_t>& counts() const { return counts_; }
  [[nodiscard]] std::uint64_t bytes_written() const { return writer_->bytes_written(); }

 private:
  Status write_json(const std::string& topic, const std::string& schema, const std::string& json, std::uint64_t t);
  std::unique_ptr<mcap::Writer> writer_;
  std::string idl_text_;
  struct ChannelSlot {
    std::uint16_t id = 0;
    std::uint64_t* count = nullptr;  // its entry of counts_
  };
  // topic -> partition -> channel: found without building a key per sample (thousands a second).
  std::map<std::string, std::map<std::string, ChannelSlot, std::less<>>, std::less<>> channels_;
  std::map<std::string, std::uint16_t> json_channels_;
  std::map<std::string, std::uint64_t> counts_;
  std::map<std::string, Position> scene_;  // every entity's latest, drawn together
  std::uint64_t last_scene_ = 0;
};

}  // namespace cf::recorder
