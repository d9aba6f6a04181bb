#include "cf/common/mavlink/message.hpp"

#include "cf/common/mavlink/payload.hpp"

namespace cf::mavlink {

Result<Frame> make_frame(std::string_view name, std::initializer_list<FieldValue> fields) {
  const MessageInfo* info = find_message(name);
  if (info == nullptr) return make_error("MAVLink message " + std::string(name) + " is not in cinefleet's table");
  PayloadWriter w(*info);
  for (const auto& f : fields) {
    if (auto st = w.set(f.name, f.value, f.index); !st) return st.error();
  }
  Frame frame;
  frame.message_id = info->id;
  frame.payload = w.bytes();
  return frame;
}

Message::Message(const Frame& frame) : frame_(frame), info_(find_message(frame.message_id)) {}

std::string_view Message::name() const {
  return info_ == nullptr ? std::string_view("?") : info_->name;
}

double Message::get(std::string_view field, std::size_t index) const {
  if (info_ == nullptr) return 0.0;
  const auto v = PayloadReader(*info_, frame_.payload).get(field, index);
  return v ? *v : 0.0;
}

std::string Message::text(std::string_view field) const {
  if (info_ == nullptr) return {};
  const auto v = PayloadReader(*info_, frame_.payload).text(field);
  return v ? *v : std::string();
}

}  // namespace cf::mavlink
