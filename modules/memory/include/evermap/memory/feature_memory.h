// FeatureMemory: the short-term / long-term memory of one map node, over
// feature identities (Dayoub, Cielniak and Duckett, "Long-term experiments
// with an adaptive spherical view representation for navigation in changing
// environments", §3; mission.md Part 1).
//
// Every stored feature is in exactly one store and at one stage:
//   STM stages S1..Sn: detected -> next stage; detected at Sn -> promoted to
//                      LTM at S1; missed -> back to S1, or forgotten if it
//                      was already at S1.
//   LTM stages S1..Sr: detected -> S1 (rehearsal); missed -> next stage;
//                      missed at Sr -> forgotten.
// Recall: the features of the current view that are not in LTM; they enter
// (or stay in) STM. The LTM is the node's reference view.
//
// One Update() is one sleep phase: it is given the identities of the
// features in the day's chosen view, where a feature that matched a stored
// one carries that stored identity and every other feature a fresh one. A
// fresh identity enters STM at S1; it is first promoted after n further
// detections, so a change seen every day is in LTM on the (n+1)-th update.
//
// Sizes stay bounded: a feature never seen again leaves STM within two
// updates (a miss resets it to S1, the next forgets it) and LTM within r, so
// the memory holds at most what the last r + n views brought in.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "evermap/memory/memory_options.h"

namespace evermap {
class ByteReader;
class ByteWriter;
}  // namespace evermap

namespace evermap::memory {

using FeatureId = uint64_t;

enum class Store : uint8_t { kShortTerm = 0, kLongTerm = 1 };

struct FeatureState {
  Store store = Store::kShortTerm;
  uint8_t stage = 1;  // 1-based: S1..Sn in STM, S1..Sr in LTM
  friend bool operator==(const FeatureState&, const FeatureState&) = default;
};

struct MemoryEntry {
  FeatureId id = 0;
  FeatureState state;
  friend bool operator==(const MemoryEntry&, const MemoryEntry&) = default;
};

// What one Update() did, per transition. Every stored feature and every
// identity of the view is counted exactly once.
struct UpdateReport {
  size_t rehearsed = 0;      // LTM, detected: back to S1
  size_t decayed = 0;        // LTM, missed: next stage
  size_t forgotten_ltm = 0;  // LTM, missed at Sr
  size_t advanced = 0;       // STM, detected: next stage
  size_t promoted = 0;       // STM, detected at Sn: now LTM S1
  size_t reset = 0;          // STM, missed at S2..Sn: back to S1
  size_t forgotten_stm = 0;  // STM, missed at S1
  size_t added = 0;          // fresh identities: STM S1
  // Identities that left the memory, ascending (the owner drops their data).
  std::vector<FeatureId> forgotten_ids;

  size_t forgotten() const { return forgotten_ltm + forgotten_stm; }
  size_t detected() const { return rehearsed + advanced + promoted; }
};

class FeatureMemory {
 public:
  // ConfigError if the options are invalid.
  explicit FeatureMemory(MemoryOptions options = {});

  // The teach view: the identities go straight into LTM at S1. DataError if
  // one is already stored or repeated.
  void SeedLongTerm(std::span<const FeatureId> ids);

  // One sleep phase (see the header comment). `view` may be in any order;
  // DataError if an identity repeats.
  UpdateReport Update(std::span<const FeatureId> view);

  // The identities of `view` that are not in LTM, in the order given.
  std::vector<FeatureId> Recall(std::span<const FeatureId> view) const;

  std::optional<FeatureState> Find(FeatureId id) const;
  bool Contains(FeatureId id) const { return Find(id).has_value(); }
  // Identities of one store, ascending.
  std::vector<FeatureId> Ids(Store store) const;
  size_t size() const { return entries_.size(); }
  size_t Count(Store store) const;
  // Every stored feature, ascending by identity.
  const std::vector<MemoryEntry>& entries() const { return entries_; }
  const MemoryOptions& options() const { return options_; }
  // Number of Update() calls this memory has seen (persisted).
  uint64_t updates() const { return updates_; }

  // Rebuilds a memory from stored parts; DataError naming the problem if
  // entries are not strictly ascending or a stage is outside its store's
  // range for `options`.
  static FeatureMemory FromEntries(MemoryOptions options, std::vector<MemoryEntry> entries,
                                   uint64_t updates);

  friend bool operator==(const FeatureMemory&, const FeatureMemory&) = default;

 private:
  MemoryOptions options_;
  std::vector<MemoryEntry> entries_;  // strictly ascending by id
  uint64_t updates_ = 0;
};

// --- Persistence -----------------------------------------------------------
// Payload (version kMemoryFormatVersion): u8 n, u8 r, VarU64 updates,
// VarU64 count, then per entry, ascending: VarU64 id delta (first: the id),
// u8 (store << 7 | stage). Embeds in any evermap container chunk.
inline constexpr uint32_t kMemoryFormatVersion = 1;
void EncodeMemory(const FeatureMemory& memory, ByteWriter& out);
// DataError (naming the reader's context and byte) on truncation or any
// invalid field. Does not require the reader to be at its end.
FeatureMemory DecodeMemory(ByteReader& in);

}  // namespace evermap::memory
