// cinefleet-wire-fuzzer: a foreign participant that writes bad bytes on every topic of the table (the
// wire fuzz test). For each topic it registers a raw type under the table's type name, so its
// writers match cinefleet's readers, and sends, from a seeded generator:
//   random bytes; a valid sample with bytes flipped; a valid sample cut short; lengths of 0xffffffff;
//   invalid booleans and enumerators and NaNs in a valid sample; and one sample larger than the type's
//   bound (components/include/cf/components/participant.hpp).
// The valid samples it starts from are default ones (no drone, no mission), so that a mutation that
// still decodes names nobody and commands nothing. It also announces a topic that is not in the table
// and a table topic with another type. Prints one JSON line: per topic, the readers matched and the
// samples sent.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstring>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "cf/components/participant.hpp"
#include "cf/components/raw_endpoints.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using nlohmann::json;
using Bytes = cf::SerializedBytes;

// The serialized bytes of a default sample of the type.
template <typename PubSub, typename Msg>
Bytes default_sample() {
  PubSub type;
  Msg m;
  rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  type.serialize(&m, &payload);
  return Bytes(payload.data, payload.data + payload.length);
}

class Mutator {
 public:
  explicit Mutator(unsigned seed) : rng_(seed) {}

  // The n-th bad sample made from `valid` (kinds in turn, contents random).
  Bytes make(int n, const Bytes& valid) {
    Bytes b = valid;
    switch (n % 6) {
      case 0:
        b = random_bytes(pick(0, 300));
        break;
      case 1:
        for (auto i = static_cast<int>(pick(1, 4)); i > 0 && !b.empty(); --i)
          b[pick(0, b.size() - 1)] ^= static_cast<unsigned char>(pick(1, 255));
        break;
      case 2:
        b.resize(pick(0, b.size()));
        break;
      case 3:
        b.assign(4 + 4 * pick(1, 512), 0xff);
        b[0] = 0x00, b[1] = 0x01, b[2] = 0x00, b[3] = 0x00;  // CDR little endian: every length 0xffffffff
        break;
      case 4:  // an invalid boolean (fastcdr throws BadParam) or an enumerator past the last one
        for (auto i = static_cast<int>(pick(1, 3)); i > 0 && b.size() > 8; --i) {
          const std::size_t at = 4 + 4 * pick(0, (b.size() - 8) / 4);
          const std::uint32_t v = pick(0, 1) ? 0x02 : 0x7fffffff;
          std::memcpy(&b[at], &v, 4);
        }
        break;
      default:  // NaN where a double may be
        for (auto i = static_cast<int>(pick(1, 3)); i > 0 && b.size() > 12; --i) {
          const std::size_t at = 4 + 8 * pick(0, (b.size() - 12) / 8);
          const double nan = std::numeric_limits<double>::quiet_NaN();
          std::memcpy(&b[at], &nan, 8);
        }
    }
    return b;
  }
  Bytes random_bytes(std::size_t n) {
    Bytes b(n);
    for (auto& c : b) c = static_cast<unsigned char>(pick(0, 255));
    return b;
  }

 private:
  std::size_t pick(std::size_t lo, std::size_t hi) { return std::uniform_int_distribution<std::size_t>(lo, hi)(rng_); }
  std::mt19937 rng_;
};

struct Target {
  std::string topic;
  Bytes valid;
  std::size_t max_bytes;
  fdds::DataWriter* writer = nullptr;
  int sent = 0;
};

// A writer of raw bytes on `topic` registered as `type_name`, in `partitions`, with the topic's profile.
fdds::DataWriter* raw_writer(cf::Participant& p, const std::string& topic, const std::string& type_name, bool keyed,
                             std::size_t max_bytes, const std::vector<std::string>& partitions,
                             const std::string& profile) {
  auto* participant = p.dds();
  if (participant->find_type(type_name).empty()) {
    fdds::TypeSupport(new cf::RawType(type_name, keyed, static_cast<std::uint32_t>(max_bytes)))
        .register_type(participant);
  }
  fdds::Topic* t = participant->create_topic(topic, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) return nullptr;
  return p.publisher(partitions)->create_datawriter_with_profile(t, profile);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("cinefleet-wire-fuzzer: bad samples on every topic, from a foreign participant (a test tool)",
               "cinefleet-wire-fuzzer");
  cf::Participant::Options o;
  o.name = "wire-fuzzer";
  std::string drone = "drone1";
  unsigned seed = 1;
  int rounds = 60;
  double match_wait = 3.0;
  app.add_option("--domain", o.domain)->required();
  app.add_option("--drone", drone, "the drone partition its samples of the drones' topics are written in");
  app.add_option("--seed", seed, "of the generator: the same seed sends the same bytes");
  app.add_option("--rounds", rounds, "bad samples per topic (and one oversized)");
  app.add_option("--match-wait", match_wait, "wall s it waits for readers to match before it writes");
  CLI11_PARSE(app, argc, argv);
  cf::init_logging("wire-fuzzer", "warn");  // stderr: stdout is the JSON result

  // It leaves with its process, as the components do: the mission's processes never hear a departure
  // (ADR 0010).
  o.leave_with_process = true;
  auto participant = cf::Participant::create(o);
  cf::Participant::Options types_o{o.domain, "wire-fuzzer-types", "", "cinefleet_participant"};
  types_o.leave_with_process = true;
  auto other = cf::Participant::create(types_o);
  if (!participant || !other) {
    std::cerr << "cinefleet-wire-fuzzer: " << (participant ? other.error() : participant.error()).message << "\n";
    return 1;
  }
  std::vector<Target> targets;
  cf::topics::for_each_topic([&](const auto& spec) {
    using Msg = typename std::decay_t<decltype(spec)>::MsgType;
    using Traits = cf::MsgTraits<Msg>;
    const typename Traits::PubSub type;
    const std::vector<std::string> partitions = spec.scope == cf::TopicScope::Vehicle
                                                    ? std::vector<std::string>{cf::vehicle_partition(drone)}
                                                    : std::vector<std::string>{};
    Target t{std::string(spec.name), default_sample<typename Traits::PubSub, Msg>(), Traits::max_bytes};
    t.writer = raw_writer(**participant, t.topic, type.getName(), type.m_isGetKeyDefined, Traits::max_bytes, partitions,
                          std::string(spec.qos_profile));
    targets.push_back(std::move(t));
  });
  // Foreign endpoints: a topic the table does not have, and a table topic with another type.
  auto* unknown =
      raw_writer(**participant, "cinefleet/not_in_the_table", "cinefleet::msg::Plan", true, 1024, {}, "mission_state");
  auto* wrong_type = raw_writer(**other, "cinefleet/plan", "fuzz::NotAPlan", true, 1024, {}, "mission_state");

  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(match_wait);
  auto all_matched = [&] {
    for (const auto& t : targets) {
      fdds::PublicationMatchedStatus st;
      if (t.writer == nullptr || t.writer->get_publication_matched_status(st) != ReturnCode_t::RETCODE_OK ||
          st.current_count == 0)
        return false;
    }
    return true;
  };
  while (std::chrono::steady_clock::now() < until && !all_matched()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }

  Mutator mutate(seed);
  for (int n = 0; n < rounds; ++n) {
    for (auto& t : targets) {
      if (t.writer == nullptr) continue;
      Bytes b = mutate.make(n, t.valid);
      if (t.writer->write(&b)) ++t.sent;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  for (auto& t : targets) {  // larger than the type's bound, its start a valid sample's
    if (t.writer == nullptr) continue;
    Bytes b = t.valid;
    const Bytes tail = mutate.random_bytes(t.max_bytes + 1024 - std::min(t.max_bytes, b.size()));
    b.insert(b.end(), tail.begin(), tail.end());
    if (t.writer->write(&b)) ++t.sent;
  }
  for (auto* w : {unknown, wrong_type}) {
    if (w == nullptr) continue;
    Bytes b = targets.front().valid;
    w->write(&b);
  }
  json out{{"topics", json::object()}, {"sent", 0}, {"unmatched", json::array()}};
  for (auto& t : targets) {
    if (t.writer != nullptr) t.writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(3, 0));
    fdds::PublicationMatchedStatus st;
    if (t.writer != nullptr) t.writer->get_publication_matched_status(st);
    out["topics"][t.topic] = {
        {"created", t.writer != nullptr}, {"matched", t.writer ? st.current_count : 0}, {"sent", t.sent}};
    out["sent"] = out["sent"].get<int>() + t.sent;
    if (t.writer == nullptr || st.current_count == 0) out["unmatched"].push_back(t.topic);
  }
  out["foreign_writers"] = {{"unknown_topic", unknown != nullptr}, {"wrong_type", wrong_type != nullptr}};
  std::this_thread::sleep_for(std::chrono::seconds(1));  // discovery of the foreign writers reaches everyone
  std::cout << out.dump() << std::endl;
  participant->reset();
  other->reset();
  cf::exit_without_leaving(0);
}
