// Decodes rawlog entries with MRPT's deserialiser and summarises each one.
// Runs inside the sandboxed decoder process (see rawlog_scan.cpp); it may
// throw or even crash on hostile input, which is why it lives there.
#pragma once

#include <functional>

#include "byte_source.h"
#include "evermap/io/rawlog_scan.h"

namespace evermap::io {

// Registers MRPT's serialisable classes (Debian links with --as-needed, so
// the libraries' static registration alone cannot be relied on).
void RegisterRawlogClasses();

// Decodes entries from `source` until its end or the first failure, calling
// `on_entry` for each decoded entry, and returns the outcome. Never throws for
// bad data: a failure is described in the returned outcome.
ScanOutcome DecodeEntries(ByteSource& source, const std::string& path,
                          const std::function<void(const EntryInfo&)>& on_entry);

}  // namespace evermap::io
