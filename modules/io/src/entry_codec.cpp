#include "entry_codec.h"

#include "evermap/core/byte_io.h"
#include "evermap/core/error.h"

namespace evermap::io {
namespace {

constexpr const char* kContext = "rawlog decoder message";
constexpr size_t kMaxText = 1 << 16;

void PutItem(ByteWriter& w, const ItemInfo& item) {
  w.String(item.class_name);
  w.String(item.sensor_label);
  w.I64(item.stamp);
  w.U32(item.image_width);
  w.U32(item.image_height);
  w.U32(item.scan_size);
  w.U8(item.image_external ? 1 : 0);
}

ItemInfo GetItem(ByteReader& r) {
  ItemInfo item;
  item.class_name = r.String(kMaxText);
  item.sensor_label = r.String(kMaxText);
  item.stamp = r.I64();
  item.image_width = r.U32();
  item.image_height = r.U32();
  item.scan_size = r.U32();
  item.image_external = r.U8() != 0;
  return item;
}

}  // namespace

std::vector<uint8_t> EncodeEntry(const EntryInfo& entry) {
  ByteWriter w;
  w.U8(static_cast<uint8_t>(MessageType::kEntry));
  w.U8(static_cast<uint8_t>(entry.kind));
  w.VarU64(entry.index);
  w.VarU64(entry.begin_offset);
  w.VarU64(entry.end_offset);
  w.String(entry.class_name);
  w.VarU64(entry.items.size());
  for (const auto& item : entry.items) PutItem(w, item);
  return w.Take();
}

std::vector<uint8_t> EncodeOutcome(const ScanOutcome& o) {
  ByteWriter w;
  w.U8(static_cast<uint8_t>(MessageType::kOutcome));
  w.U8(static_cast<uint8_t>(o.status));
  w.VarU64(o.entries);
  w.VarU64(o.error_entry);
  w.VarU64(o.error_offset);
  w.VarU64(o.stream_bytes);
  w.VarU64(o.file_bytes);
  w.U8(o.compressed ? 1 : 0);
  w.String(o.message);
  return w.Take();
}

MessageType TypeOf(std::span<const uint8_t> message) {
  if (message.empty()) throw DataError(std::string(kContext) + ": empty message");
  const uint8_t t = message[0];
  if (t != static_cast<uint8_t>(MessageType::kEntry) &&
      t != static_cast<uint8_t>(MessageType::kOutcome)) {
    throw DataError(std::string(kContext) + ": unknown message type " + std::to_string(t));
  }
  return static_cast<MessageType>(t);
}

EntryInfo DecodeEntry(std::span<const uint8_t> message) {
  ByteReader r(message.subspan(1), kContext);
  EntryInfo e;
  const uint8_t kind = r.U8();
  if (kind > static_cast<uint8_t>(EntryKind::kActionCollection)) {
    throw DataError(std::string(kContext) + ": bad entry kind " + std::to_string(kind));
  }
  e.kind = static_cast<EntryKind>(kind);
  e.index = r.VarU64();
  e.begin_offset = r.VarU64();
  e.end_offset = r.VarU64();
  e.class_name = r.String(kMaxText);
  const uint64_t n = r.ReadCount(/*min_bytes_per_element=*/16, "items");
  e.items.reserve(n);
  for (uint64_t i = 0; i < n; ++i) e.items.push_back(GetItem(r));
  r.ExpectEnd();
  return e;
}

ScanOutcome DecodeOutcome(std::span<const uint8_t> message) {
  ByteReader r(message.subspan(1), kContext);
  ScanOutcome o;
  const uint8_t status = r.U8();
  if (status > static_cast<uint8_t>(ScanStatus::kCorrupt)) {
    throw DataError(std::string(kContext) + ": bad status " + std::to_string(status));
  }
  o.status = static_cast<ScanStatus>(status);
  o.entries = r.VarU64();
  o.error_entry = r.VarU64();
  o.error_offset = r.VarU64();
  o.stream_bytes = r.VarU64();
  o.file_bytes = r.VarU64();
  o.compressed = r.U8() != 0;
  o.message = r.String(kMaxText);
  r.ExpectEnd();
  return o;
}

}  // namespace evermap::io
