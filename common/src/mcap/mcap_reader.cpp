#include "cf/common/mcap/mcap_reader.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

#include "cf/common/mcap/mcap_writer.hpp"

namespace cf::mcap {
namespace {

constexpr std::size_t kMagicSize = sizeof(kMagic);
constexpr std::size_t kRecordHead = 9;  // opcode + uint64 length
constexpr std::size_t kFooterRecord = kRecordHead + 20;

struct Record {
  Opcode op;
  std::span<const std::uint8_t> content;
  std::size_t end;  // offset just past it
};

// The record at `at` in `b`, or nothing if it does not fit.
std::optional<Record> record_at(std::span<const std::uint8_t> b, std::size_t at) {
  if (b.size() < at + kRecordHead) return std::nullopt;
  ByteReader r(b.subspan(at));
  const auto op = r.u8();
  const auto length = r.u64();
  if (!op || !length || *length > b.size() - at - kRecordHead) return std::nullopt;
  return Record{static_cast<Opcode>(*op), b.subspan(at + kRecordHead, static_cast<std::size_t>(*length)),
                at + kRecordHead + static_cast<std::size_t>(*length)};
}

// A schema or channel seen in the data section: known by its id from then on, listed the first time.
template <typename T>
std::optional<std::string> define(Result<T> parsed, std::map<std::uint16_t, T>& known, std::vector<T>& listed) {
  if (!parsed) return parsed.error().message;
  if (known.count(parsed->id) == 0) listed.push_back(*parsed);
  known[parsed->id] = std::move(*parsed);
  return std::nullopt;
}

// A summary record appended to its list.
template <typename T>
Status append(Result<T> parsed, std::vector<T>& list) {
  if (!parsed) return parsed.error();
  list.push_back(std::move(*parsed));
  return {};
}

// The records inside a chunk, decompressed and checked.
Result<std::vector<std::uint8_t>> chunk_records(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  const auto start = r.u64(), end = r.u64(), size = r.u64();
  const auto crc = r.u32();
  const auto compression = r.string();
  const auto length = r.u64();
  if (!start || !end || !size || !crc || !compression || !length) return make_error("chunk record: truncated");
  const auto records = r.bytes(*length);
  if (!records) return make_error("chunk record: its records are cut short");
  std::vector<std::uint8_t> out;
  if (compression->empty()) {
    out.assign(records->begin(), records->end());
  } else if (*compression == "zstd") {
    auto d = zstd_decompress(*records, *size);
    if (!d) return d.error();
    out = std::move(*d);
  } else {
    return make_error("chunk record: compression '" + *compression + "' is not supported (zstd or none)");
  }
  if (out.size() != *size) return make_error("chunk record: size differs from its uncompressed_size");
  if (*crc != 0 && crc32(out) != *crc) return make_error("chunk record: uncompressed CRC mismatch");
  return out;
}

}  // namespace

Result<Reader> Reader::open(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path + ": cannot open");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kMagicSize || !std::equal(std::begin(kMagic), std::end(kMagic), bytes.begin()))
    return make_error(path + ": not an MCAP file (no magic at its start)");
  return Reader(std::move(bytes), path);
}

Reader Reader::from_bytes(std::vector<std::uint8_t> bytes, std::string name) {
  return Reader(std::move(bytes), std::move(name));
}

Result<Summary> Reader::summary() const {
  const std::span<const std::uint8_t> b(bytes_);
  if (b.size() < 2 * kMagicSize + kFooterRecord ||
      !std::equal(std::begin(kMagic), std::end(kMagic), b.end() - static_cast<std::ptrdiff_t>(kMagicSize)))
    return make_error(name_ + ": no footer (the file does not end with the magic: cut short? try --recover)");
  const std::size_t footer_at = b.size() - kMagicSize - kFooterRecord;
  const auto footer = record_at(b, footer_at);
  if (!footer || footer->op != Opcode::Footer) return make_error(name_ + ": no footer record before the magic");
  ByteReader f(footer->content);
  const auto summary_start = f.u64(), summary_offset_start = f.u64();
  const auto crc = f.u32();
  if (!summary_start || !summary_offset_start || !crc) return make_error(name_ + ": footer truncated");
  if (*summary_start == 0) return make_error(name_ + ": no summary section");
  if (*summary_start > footer_at) return make_error(name_ + ": footer's summary_start is past the footer");
  if (*crc != 0) {
    const auto covered = b.subspan(static_cast<std::size_t>(*summary_start),
                                   footer_at + kRecordHead + 16 - static_cast<std::size_t>(*summary_start));
    if (crc32(covered) != *crc) return make_error(name_ + ": summary CRC mismatch");
  }
  const std::size_t end = *summary_offset_start != 0 ? static_cast<std::size_t>(*summary_offset_start) : footer_at;
  Summary s;
  for (std::size_t at = static_cast<std::size_t>(*summary_start); at < end;) {
    const auto r = record_at(b, at);
    if (!r || r->end > end) return make_error(name_ + ": summary record at " + std::to_string(at) + " cut short");
    Status st;
    switch (r->op) {
      case Opcode::Schema:
        st = append(parse_schema(r->content), s.schemas);
        break;
      case Opcode::Channel:
        st = append(parse_channel(r->content), s.channels);
        break;
      case Opcode::ChunkIndex:
        st = append(parse_chunk_index(r->content), s.chunk_indexes);
        break;
      case Opcode::Statistics: {
        auto x = parse_statistics(r->content);
        if (!x) return x.error();
        s.statistics = std::move(*x);
        break;
      }
      default:
        break;  // records it may also hold (attachment and metadata indexes) are not cinefleet's
    }
    if (!st) return st.error();
    at = r->end;
  }
  return s;
}

ScanResult Reader::scan(const OnMessage& on_message) const {
  const std::span<const std::uint8_t> b(bytes_);
  ScanResult out;
  std::map<std::uint16_t, Channel> channels;
  std::map<std::uint16_t, Schema> schemas;
  auto take_definitions_and_message = [&](const Record& r) -> std::optional<std::string> {
    switch (r.op) {
      case Opcode::Schema:
        return define(parse_schema(r.content), schemas, out.schemas);
      case Opcode::Channel:
        return define(parse_channel(r.content), channels, out.channels);
      case Opcode::Message: {
        auto m = parse_message(r.content);
        if (!m) return m.error().message;
        const auto c = channels.find(m->channel_id);
        if (c == channels.end()) return "message on channel " + std::to_string(m->channel_id) + " before its channel";
        ++out.messages;
        const auto s = schemas.find(c->second.schema_id);
        if (on_message) on_message(s == schemas.end() ? nullptr : &s->second, c->second, *m);
        return std::nullopt;
      }
      default:
        return std::nullopt;
    }
  };
  // Past the magic, the header; then the data section.
  const auto header = record_at(b, kMagicSize);
  if (!header || header->op != Opcode::Header) {
    out.stopped = "no header record";
    return out;
  }
  std::size_t at = header->end;
  out.good_bytes = at;
  while (at < b.size()) {
    const auto r = record_at(b, at);
    if (!r) {
      out.stopped = "record at byte " + std::to_string(at) + " cut short";
      return out;
    }
    if (r->op == Opcode::DataEnd) {
      ByteReader d(r->content);
      const auto crc = d.u32();
      if (crc && *crc != 0 && crc32(b.subspan(0, at)) != *crc) {
        out.stopped = "data section CRC mismatch";
        return out;
      }
      out.data_end = true;
      out.good_bytes = r->end;
      return out;
    }
    if (r->op == Opcode::Chunk) {
      auto records = chunk_records(r->content);
      if (!records) {
        out.stopped = records.error().message + " (at byte " + std::to_string(at) + ")";
        return out;
      }
      const std::span<const std::uint8_t> inner(*records);
      for (std::size_t k = 0; k < inner.size();) {
        const auto ir = record_at(inner, k);
        if (!ir) {
          out.stopped = "chunk at byte " + std::to_string(at) + ": a record inside is cut short";
          return out;
        }
        if (auto why = take_definitions_and_message(*ir)) {
          out.stopped = *why;
          return out;
        }
        k = ir->end;
      }
      ++out.chunks;
    } else if (auto why = take_definitions_and_message(*r)) {
      out.stopped = *why;
      return out;
    }
    at = r->end;
    out.good_bytes = at;
  }
  out.stopped = "the file ends without a data end record";
  return out;
}

Result<ScanResult> recover(const std::string& from, const std::string& to) {
  auto reader = Reader::open(from);
  if (!reader) return reader.error();
  auto writer = Writer::create(to);
  if (!writer) return writer.error();
  std::map<std::uint16_t, std::uint16_t> schema_ids, channel_ids;  // theirs -> the new file's
  Status failed;
  const ScanResult scan = reader->scan([&](const Schema* s, const Channel& c, const MessageView& m) {
    if (!failed) return;
    if (channel_ids.count(c.id) == 0) {
      std::uint16_t schema = 0;
      if (s != nullptr) {
        if (schema_ids.count(s->id) == 0) schema_ids[s->id] = (*writer)->add_schema(s->name, s->encoding, s->data);
        schema = schema_ids[s->id];
      }
      channel_ids[c.id] = (*writer)->add_channel(schema, c.topic, c.message_encoding, c.metadata);
    }
    MessageView copy = m;
    copy.channel_id = channel_ids[c.id];
    failed = (*writer)->write(copy);
  });
  if (!failed) return failed.error();
  if (auto st = (*writer)->close(); !st) return st.error();
  return scan;
}

}  // namespace cf::mcap
