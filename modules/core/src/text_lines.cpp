#include "evermap/core/text_lines.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/input_file.h"

namespace evermap {
namespace {

[[noreturn]] void LineTooLong(const std::string& source, size_t line_no, const TextLimits& limits,
                              const TextSource& what) {
  throw DataError(source + ":" + std::to_string(line_no) + ": a line longer than " +
                  std::to_string(limits.max_line_bytes) + " bytes; expected " + what.line_form);
}

}  // namespace

void ForEachTextLine(std::string_view text, const std::string& source_name, const TextLimits& limits,
                     const TextSource& what, const TextLineVisitor& visit) {
  if (text.size() > limits.max_bytes) {
    throw DataError(source_name + ": " + std::to_string(text.size()) + " bytes, more than the " +
                    std::to_string(limits.max_bytes) + " " + what.noun + " may hold");
  }
  size_t line_no = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ++line_no;
    if (end - pos > limits.max_line_bytes) LineTooLong(source_name, line_no, limits, what);
    visit(text.substr(pos, end - pos), line_no);
    pos = end + 1;
  }
}

void ReadTextLines(const std::string& path, const TextLimits& limits, const TextSource& what,
                   const TextLineVisitor& visit) {
  const std::string expected = what.file_form.empty() ? what.noun + " text file" : what.file_form;
  const InputFile file = OpenInputFile(path, {.expected = expected, .streams_allowed = true, .empty_allowed = true});
  std::string line;  // the line being read (without '\n')
  size_t line_no = 1;
  uint64_t total = 0;
  std::vector<char> chunk(size_t{1} << 16);
  for (;;) {
    const ssize_t r = ::read(file.fd(), chunk.data(), chunk.size());
    if (r < 0) {
      if (errno == EINTR) continue;
      throw IoError(path + ": read error: " + std::strerror(errno));
    }
    if (r == 0) break;
    const size_t got = static_cast<size_t>(r);
    total += got;
    if (total > limits.max_bytes) {
      throw DataError(path + ": more than " + std::to_string(limits.max_bytes) + " bytes, the most " + what.noun +
                      " may hold (read up to line " + std::to_string(line_no) + ")");
    }
    size_t pos = 0;
    while (pos < got) {
      const char* begin = chunk.data() + pos;
      const void* nl = std::memchr(begin, '\n', got - pos);
      const size_t n = nl ? static_cast<size_t>(static_cast<const char*>(nl) - begin) : got - pos;
      if (line.size() + n > limits.max_line_bytes) LineTooLong(path, line_no, limits, what);
      line.append(begin, n);
      pos += n;
      if (nl) {
        visit(line, line_no++);
        line.clear();
        ++pos;
      }
    }
  }
  if (!line.empty()) visit(line, line_no);
}

std::string ReadBoundedText(const std::string& path, const TextLimits& limits, const TextSource& what) {
  std::string text;
  ReadTextLines(path, limits, what, [&](std::string_view line, size_t) {
    text.append(line);
    text.push_back('\n');
  });
  return text;
}

}  // namespace evermap
