#include <gtest/gtest.h>

#include <cstring>
#include <fastcdr/exceptions/BadParamException.h>

#include "cf/components/participant.hpp"

namespace cf {
namespace {

using Payload = eprosima::fastrtps::rtps::SerializedPayload_t;
using GuardedState = GuardedPubSubType<cinefleet::msg::DroneStatePubSubType>;

Payload serialized(const msg::DroneState& s) {
  cinefleet::msg::DroneStatePubSubType type;
  Payload p(type.getSerializedSizeProvider(const_cast<msg::DroneState*>(&s))());
  type.serialize(const_cast<msg::DroneState*>(&s), &p);
  return p;
}

msg::DroneState state() {
  msg::DroneState s;
  s.drone_id("drone1");
  s.position().x(12.5);
  s.setpoint_fresh(true);
  return s;
}

TEST(WireGuard, AValidSampleDecodesAndBadOnesAreCountedByKindWithoutAnException) {
  // Arrange: a guard for DroneState with a 200-byte bound; a valid sample (about 170 bytes), the same
  // cut in half, the same with its boolean set to 2 (fastcdr throws BadParamException, which the
  // generated code does not catch), and 300 bytes.
  WireGuard guard(std::map<std::string, std::string>{{"cinefleet/fleet_state", "cinefleet::msg::DroneState"}});
  GuardedState type(guard, 200);
  Payload valid = serialized(state());
  ASSERT_LT(valid.length, 200u);
  Payload cut = serialized(state());
  cut.length /= 2;
  Payload bad_bool = serialized(state());
  std::uint32_t last_true = bad_bool.length - 1;  // setpoint_fresh: the last member, the last byte 1
  while (bad_bool.data[last_true] != 1) --last_true;
  bad_bool.data[last_true] = 2;
  Payload big(300);
  big.length = 300;
  std::memset(big.data, 0, 300);
  msg::DroneState out;
  // Act
  cinefleet::msg::DroneStatePubSubType generated;
  bool generated_threw = false;
  try {
    generated.deserialize(&bad_bool, &out);
  } catch (const eprosima::fastcdr::exception::BadParamException&) {
    generated_threw = true;  // into Fast DDS's receive thread, which would end the process
  }
  const bool valid_ok = type.deserialize(&valid, &out);
  const std::string id = out.drone_id();
  const bool cut_ok = type.deserialize(&cut, &out);
  const bool bool_ok = type.deserialize(&bad_bool, &out);
  const bool big_ok = type.deserialize(&big, &out);
  // Assert
  EXPECT_TRUE(generated_threw);
  EXPECT_TRUE(valid_ok);
  EXPECT_EQ(id, "drone1");
  EXPECT_FALSE(cut_ok);
  EXPECT_FALSE(bool_ok);
  EXPECT_FALSE(big_ok);
  EXPECT_EQ(guard.undecodable(), 2u);
  EXPECT_EQ(guard.oversized(), 1u);
  EXPECT_EQ(guard.summary(), "cinefleet::msg::DroneState: 2 undecodable, 1 oversized");
}

TEST(WireGuard, EndpointsOnTopicsNotInTheTableOrWithAnotherTypeAreCountedOncePerEndpoint) {
  // Arrange
  WireGuard guard(std::map<std::string, std::string>{{"cinefleet/plan", "cinefleet::msg::Plan"}});
  // Act: a table endpoint, two on an unknown topic, one on the plan topic with another type.
  guard.remote_endpoint("cinefleet/plan", "cinefleet::msg::Plan", "writer");
  guard.remote_endpoint("chat", "std_msgs::String", "writer");
  guard.remote_endpoint("chat", "std_msgs::String", "reader");
  guard.remote_endpoint("cinefleet/plan", "fuzz::NotAPlan", "writer");
  // Assert
  EXPECT_EQ(guard.foreign_endpoints(), 3u);
  EXPECT_EQ(guard.summary(),
            "foreign endpoints on chat (std_msgs::String): 2, foreign endpoints on cinefleet/plan (fuzz::NotAPlan): 1");
}

}  // namespace
}  // namespace cf
