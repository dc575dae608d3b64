// Bounded reading of line-based text inputs: the one budget every text
// reader of evermap applies (spectral timelines, INI files, --times files,
// .graph files, route and label lists).
//
// A reader hands over its TextLimits (a line-length and a total-size budget;
// the defaults suit data files, INI files use kIniTextLimits) and a
// TextSource naming what it reads. The file is read in chunks and split into
// lines as it comes (through OpenInputFile, input_file.h, which accepts
// streams), so an endless or huge stream (/dev/zero, a runaway pipe) stops at
// the first line longer than max_line_bytes or once more than max_bytes were
// read, without holding more than one line. Errors are DataErrors naming the
// file and the line:
//   "<file>:<line>: a line longer than <max_line_bytes> bytes; expected <line_form>"
//   "<file>: more than <max_bytes> bytes, the most <noun> may hold (read up to line <line>)"
// Lines are delivered without their '\n' (a '\r' before it is kept: the
// reader's trimming decides); a last line without '\n' is delivered too.
// Line numbers start at 1.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace evermap {

struct TextLimits {
  uint64_t max_bytes = uint64_t{1} << 30;  // 1 GiB: a year at 1 Hz in "t s" lines is ~0.5 GiB
  size_t max_line_bytes = 4096;
};

// INI configuration files: the same lines, a smaller total (16 MiB; the
// shipped files are under 20 KB).
inline constexpr TextLimits kIniTextLimits{uint64_t{16} << 20, 4096};

struct TextSource {
  std::string noun;       // what the file is, for the size message: "a timeline"
  std::string line_form;  // what a line should be, for the line message
  // What the path should be, for OpenInputFile; "" means "<noun> text file".
  std::string file_form;
};

using TextLineVisitor = std::function<void(std::string_view line, size_t line_no)>;

// Splits `text` (already in memory; `source_name` stands in for the file)
// under the same budget.
void ForEachTextLine(std::string_view text, const std::string& source_name, const TextLimits& limits,
                     const TextSource& what, const TextLineVisitor& visit);

// Reads `path` (IoError if it cannot be opened, see input_file.h, with
// TextSource::file_form as the expected form).
void ReadTextLines(const std::string& path, const TextLimits& limits, const TextSource& what,
                   const TextLineVisitor& visit);

// The whole text of `path` under the budget, lines joined with '\n' (for
// readers that parse the text as a whole, like the INI reader).
std::string ReadBoundedText(const std::string& path, const TextLimits& limits, const TextSource& what);

}  // namespace evermap
