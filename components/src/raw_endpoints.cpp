#include "cf/components/raw_endpoints.hpp"

#include <algorithm>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "cf/components/endpoints.hpp"

namespace cf {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

RawType::RawType(const std::string& name, bool keyed, std::uint32_t max_bytes, RawKey key) : key_(std::move(key)) {
  setName(name.c_str());
  m_typeSize = max_bytes + 4;
  m_isGetKeyDefined = keyed;
}

bool RawType::serialize(void* data, rtps::SerializedPayload_t* payload) {
  const auto& b = *static_cast<SerializedBytes*>(data);
  if (payload->max_size < b.size()) payload->reserve(static_cast<std::uint32_t>(b.size()));
  std::memcpy(payload->data, b.data(), b.size());
  payload->length = static_cast<std::uint32_t>(b.size());
  return true;
}

bool RawType::deserialize(rtps::SerializedPayload_t* payload, void* data) {
  auto& b = *static_cast<SerializedBytes*>(data);
  b.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> RawType::getSerializedSizeProvider(void* data) {
  return [data] { return static_cast<std::uint32_t>(static_cast<SerializedBytes*>(data)->size()); };
}

bool RawType::getKey(void* data, rtps::InstanceHandle_t* handle, bool /*force_md5*/) {
  const auto& b = *static_cast<SerializedBytes*>(data);
  if (key_ && key_(b, handle)) return true;
  const std::uint64_t h = std::hash<std::string>{}(std::string(b.begin(), b.end()));
  for (int i = 0; i < 16; ++i) handle->value[i] = static_cast<rtps::octet>(h >> (8 * (i % 8)));
  return true;
}

std::vector<RawTopic> raw_topics() {
  std::vector<RawTopic> out;
  topics::for_each_topic([&](const auto& spec) {
    using Msg = typename std::decay_t<decltype(spec)>::MsgType;
    using Traits = MsgTraits<Msg>;
    const typename Traits::PubSub type;
    RawKey key = [](const SerializedBytes& b, rtps::InstanceHandle_t* handle) {
      Msg m;
      typename Traits::PubSub pubsub;
      return decode_raw(b, m) && pubsub.getKey(&m, handle, false);
    };
    out.push_back({std::string(spec.name), type.getName(), type.m_isGetKeyDefined, Traits::max_bytes,
                   std::string(spec.qos_profile), spec.scope, std::move(key)});
  });
  return out;
}

namespace {
dds::Topic* raw_topic(Participant& p, const RawTopic& t, std::string& error) {
  auto* participant = p.dds();
  if (participant->find_type(t.type_name).empty()) {
    dds::TypeSupport type(new RawType(t.type_name, t.keyed, static_cast<std::uint32_t>(t.max_bytes), t.key));
    if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
      error = "cannot register the raw type " + t.type_name;
      return nullptr;
    }
  }
  if (auto* found = dynamic_cast<dds::Topic*>(participant->lookup_topicdescription(t.name))) return found;
  dds::Topic* topic = participant->create_topic(t.name, t.type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) error = "cannot create topic " + t.name;
  return topic;
}
}  // namespace

RawReader::RawReader(Participant& participant, const RawTopic& topic, const std::vector<std::string>& partitions,
                     std::function<void(RawSample&&)> on_sample, std::int32_t keep)
    : participant_(participant), on_sample_(std::move(on_sample)) {
  dds::Topic* t = raw_topic(participant, topic, error_);
  if (t == nullptr) return;
  subscriber_ = participant.subscriber(partitions);
  if (subscriber_ == nullptr) {
    error_ = "cannot create a subscriber for " + topic.name;
    return;
  }
  dds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(topic.qos_profile, qos) != ReturnCode_t::RETCODE_OK) {
    error_ = "no QoS profile " + topic.qos_profile + " for a reader of " + topic.name;
    return;
  }
  if (keep > 0) {
    qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = std::max(qos.history().depth, keep);
    auto& limits = qos.resource_limits();
    limits.max_samples_per_instance = std::max(limits.max_samples_per_instance, keep);
    // Unlimited (-1) stays so; otherwise room for every instance's `keep`.
    if (limits.max_samples > 0)
      limits.max_samples = limits.max_instances > 0 ? std::max(limits.max_samples, limits.max_instances * keep) : -1;
  }
  reader_ = subscriber_->create_datareader(t, qos, this);
  if (reader_ == nullptr)
    error_ = "cannot create a raw reader for " + topic.name + " with QoS profile " + topic.qos_profile;
}

RawReader::~RawReader() {
  if (reader_ != nullptr) {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
  }
}

void RawReader::on_data_available(dds::DataReader* reader) {
  SerializedBytes bytes;
  dds::SampleInfo info;
  while (reader->take_next_sample(&bytes, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    ++received_;
    RawSample s;
    s.bytes = std::move(bytes);
    const auto partitions = participant_.writer_partitions(info.publication_handle);
    if (partitions && !partitions->empty()) s.partition = partitions->front();
    s.source_time = static_cast<std::int64_t>(info.source_timestamp.to_ns());
    s.writer_sequence = info.sample_identity.sequence_number().to64long();
    on_sample_(std::move(s));
    bytes = {};
  }
}

RawWriter::RawWriter(Participant& participant, const RawTopic& topic, const std::vector<std::string>& partitions) {
  dds::Topic* t = raw_topic(participant, topic, error_);
  if (t == nullptr) return;
  publisher_ = participant.publisher(partitions);
  if (publisher_ != nullptr) writer_ = publisher_->create_datawriter_with_profile(t, topic.qos_profile);
  if (writer_ == nullptr)
    error_ = "cannot create a raw writer for " + topic.name + " with QoS profile " + topic.qos_profile;
}

RawWriter::~RawWriter() {
  if (writer_ != nullptr) publisher_->delete_datawriter(writer_);
}

bool RawWriter::write(const SerializedBytes& bytes) {
  if (writer_ == nullptr) return false;
  SerializedBytes copy = bytes;  // Fast DDS 2.9 takes a non-const pointer
  return writer_->write(&copy);
}

}  // namespace cf
