#pragma once
// Endpoints of serialized samples (the recorder, replay, the wire fuzzer): a sample is its CDR bytes as
// on the wire (encapsulation header included), under the real type's name, keyed as it is; nothing here
// decodes them. A participant holds one type per name: one with the typed endpoints of a topic cannot
// also have raw ones, so a recorder or a replay has its own participant.
#include <atomic>
#include <cstdint>
#include <cstring>
#include <exception>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <functional>
#include <string>
#include <vector>

#include "cf/components/participant.hpp"
#include "cf/components/topic_table.hpp"

namespace cf {

using SerializedBytes = std::vector<std::uint8_t>;

// A sample's bytes decoded with its generated type (false: they are not one).
template <typename Msg>
bool decode_raw(const SerializedBytes& bytes, Msg& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  typename MsgTraits<Msg>::PubSub type;
  try {
    return type.deserialize(&payload, &out);
  } catch (const std::exception&) {  // fastcdr throws on some bad bytes (a bad encapsulation) instead of failing
    return false;
  }
}

// The instance of a sample from its bytes, as its own type would key it (false: they do not decode).
using RawKey = std::function<bool(const SerializedBytes&, eprosima::fastrtps::rtps::InstanceHandle_t*)>;

// Writes whatever bytes it is given and reads what came as it came. Keyed types keep their keys (DDS
// does not match a keyed reader with an unkeyed writer, and a reader's history holds a sample per
// instance): by the type's own key where the bytes decode, else by a hash of the bytes.
class RawType final : public eprosima::fastdds::dds::TopicDataType {
 public:
  RawType(const std::string& name, bool keyed, std::uint32_t max_bytes, RawKey key = {});
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override { return new SerializedBytes(); }
  void deleteData(void* data) override { delete static_cast<SerializedBytes*>(data); }
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) override;

 private:
  RawKey key_;
};

// What a topic's raw endpoints take from the table: its name, type name, key and size, its profile.
struct RawTopic {
  std::string name;
  std::string type_name;
  bool keyed = true;
  std::size_t max_bytes = 0;
  std::string qos_profile;
  TopicScope scope = TopicScope::Fleet;
  RawKey key;
};
std::vector<RawTopic> raw_topics();  // every topic of the table

struct RawSample {
  SerializedBytes bytes;
  std::string partition;         // the writer's first partition ("" for the default one)
  std::int64_t source_time = 0;  // ns, the writer's source timestamp
  std::uint64_t writer_sequence = 0;
};

class RawReader final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // `on_sample` runs on the middleware's thread. `keep` > 0: each instance's last `keep` samples held
  // until taken, whatever the profile keeps (a recorder must not lose one to its listener's turn coming
  // late on a loaded host; a component wants only the latest).
  RawReader(Participant& participant, const RawTopic& topic, const std::vector<std::string>& partitions,
            std::function<void(RawSample&&)> on_sample, std::int32_t keep = 0);
  ~RawReader() override;
  RawReader(const RawReader&) = delete;
  RawReader& operator=(const RawReader&) = delete;
  [[nodiscard]] Status status() const { return error_.empty() ? Status{} : Status(make_error(error_)); }
  [[nodiscard]] std::uint64_t received() const { return received_.load(); }
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

 private:
  Participant& participant_;
  std::function<void(RawSample&&)> on_sample_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::string error_;
  std::atomic<std::uint64_t> received_{0};
};

class RawWriter {
 public:
  RawWriter(Participant& participant, const RawTopic& topic, const std::vector<std::string>& partitions);
  ~RawWriter();
  RawWriter(const RawWriter&) = delete;
  RawWriter& operator=(const RawWriter&) = delete;
  [[nodiscard]] Status status() const { return error_.empty() ? Status{} : Status(make_error(error_)); }
  bool write(const SerializedBytes& bytes);
  [[nodiscard]] eprosima::fastdds::dds::DataWriter* dds() { return writer_; }

 private:
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::string error_;
};

}  // namespace cf
