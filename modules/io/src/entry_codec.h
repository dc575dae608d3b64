// Encoding of decoder-process messages (entries and the final outcome) for
// the pipe between the sandboxed decoder and its parent.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "evermap/io/rawlog_scan.h"

namespace evermap::io {

enum class MessageType : uint8_t { kEntry = 1, kOutcome = 2 };

std::vector<uint8_t> EncodeEntry(const EntryInfo& entry);
std::vector<uint8_t> EncodeOutcome(const ScanOutcome& outcome);

// The type byte of a message; throws DataError on an empty or unknown one.
MessageType TypeOf(std::span<const uint8_t> message);
EntryInfo DecodeEntry(std::span<const uint8_t> message);
ScanOutcome DecodeOutcome(std::span<const uint8_t> message);

}  // namespace evermap::io
