#include "evermap/memory/feature_memory.h"

#include <algorithm>
#include <string>

#include "evermap/core/error.h"
#include "evermap/core/options.h"

namespace evermap::memory {

namespace {

// `ids` sorted ascending, or DataError naming the first repeated identity.
std::vector<FeatureId> SortedUnique(std::span<const FeatureId> ids, const char* what) {
  std::vector<FeatureId> sorted(ids.begin(), ids.end());
  std::sort(sorted.begin(), sorted.end());
  const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
  if (repeat != sorted.end()) {
    throw DataError(std::string("feature memory: ") + what + ": feature id " +
                    std::to_string(*repeat) + " appears more than once");
  }
  return sorted;
}

bool ById(const MemoryEntry& e, FeatureId id) { return e.id < id; }

}  // namespace

FeatureMemory::FeatureMemory(MemoryOptions options) : options_(options) {
  config::ThrowIfInvalid(options_, "feature memory");
}

void FeatureMemory::SeedLongTerm(std::span<const FeatureId> ids) {
  const std::vector<FeatureId> sorted = SortedUnique(ids, "seed");
  for (FeatureId id : sorted) {
    if (Contains(id)) {
      throw DataError("feature memory: seed: feature id " + std::to_string(id) +
                      " is already stored");
    }
  }
  std::vector<MemoryEntry> merged;
  merged.reserve(entries_.size() + sorted.size());
  auto old = entries_.begin();
  for (FeatureId id : sorted) {
    while (old != entries_.end() && old->id < id) merged.push_back(*old++);
    merged.push_back({id, {Store::kLongTerm, 1}});
  }
  merged.insert(merged.end(), old, entries_.end());
  entries_ = std::move(merged);
}

UpdateReport FeatureMemory::Update(std::span<const FeatureId> view) {
  const std::vector<FeatureId> seen = SortedUnique(view, "update");
  const auto n = static_cast<uint8_t>(options_.stm_stages);
  const auto r = static_cast<uint8_t>(options_.ltm_stages);
  UpdateReport report;
  std::vector<MemoryEntry> next;
  next.reserve(entries_.size() + seen.size());

  // One merge pass over two ascending sequences: stored entries and seen ids.
  auto s = seen.begin();
  for (const MemoryEntry& e : entries_) {
    for (; s != seen.end() && *s < e.id; ++s) {
      next.push_back({*s, {Store::kShortTerm, 1}});
      ++report.added;
    }
    const bool detected = s != seen.end() && *s == e.id;
    if (detected) ++s;
    MemoryEntry out = e;
    if (e.state.store == Store::kLongTerm) {
      if (detected) {
        out.state.stage = 1;
        ++report.rehearsed;
      } else if (e.state.stage >= r) {
        report.forgotten_ids.push_back(e.id);
        ++report.forgotten_ltm;
        continue;
      } else {
        ++out.state.stage;
        ++report.decayed;
      }
    } else if (detected) {
      if (e.state.stage >= n) {
        out.state = {Store::kLongTerm, 1};
        ++report.promoted;
      } else {
        ++out.state.stage;
        ++report.advanced;
      }
    } else if (e.state.stage > 1) {
      out.state.stage = 1;
      ++report.reset;
    } else {
      report.forgotten_ids.push_back(e.id);
      ++report.forgotten_stm;
      continue;
    }
    next.push_back(out);
  }
  for (; s != seen.end(); ++s) {
    next.push_back({*s, {Store::kShortTerm, 1}});
    ++report.added;
  }
  entries_ = std::move(next);
  ++updates_;
  return report;
}

std::vector<FeatureId> FeatureMemory::Recall(std::span<const FeatureId> view) const {
  std::vector<FeatureId> out;
  for (FeatureId id : view) {
    const auto state = Find(id);
    if (!state || state->store != Store::kLongTerm) out.push_back(id);
  }
  return out;
}

std::optional<FeatureState> FeatureMemory::Find(FeatureId id) const {
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), id, ById);
  if (it == entries_.end() || it->id != id) return std::nullopt;
  return it->state;
}

std::vector<FeatureId> FeatureMemory::Ids(Store store) const {
  std::vector<FeatureId> out;
  for (const MemoryEntry& e : entries_) {
    if (e.state.store == store) out.push_back(e.id);
  }
  return out;
}

size_t FeatureMemory::Count(Store store) const {
  return static_cast<size_t>(std::count_if(entries_.begin(), entries_.end(),
                                           [store](const MemoryEntry& e) { return e.state.store == store; }));
}

FeatureMemory FeatureMemory::FromEntries(MemoryOptions options, std::vector<MemoryEntry> entries,
                                         uint64_t updates) {
  FeatureMemory memory(options);
  for (size_t i = 0; i < entries.size(); ++i) {
    const MemoryEntry& e = entries[i];
    if (i > 0 && entries[i - 1].id >= e.id) {
      throw DataError("feature memory: entry " + std::to_string(i) + ": id " +
                      std::to_string(e.id) + " is not above the previous id " +
                      std::to_string(entries[i - 1].id));
    }
    const bool ltm = e.state.store == Store::kLongTerm;
    if (!ltm && e.state.store != Store::kShortTerm) {
      throw DataError("feature memory: entry " + std::to_string(i) + ": unknown store " +
                      std::to_string(static_cast<int>(e.state.store)));
    }
    const int stages = ltm ? options.ltm_stages : options.stm_stages;
    if (e.state.stage < 1 || e.state.stage > stages) {
      throw DataError("feature memory: entry " + std::to_string(i) + " (id " +
                      std::to_string(e.id) + "): " + (ltm ? "LTM" : "STM") + " stage " +
                      std::to_string(e.state.stage) + " outside 1.." + std::to_string(stages));
    }
  }
  memory.entries_ = std::move(entries);
  memory.updates_ = updates;
  return memory;
}

}  // namespace evermap::memory
