// Error types and exit codes shared by every evermap module and command.
//
// Data and configuration problems are reported as exceptions derived from
// evermap::Error whose message names the file, the entry/line or
// section/key, the offending value and what was expected. The command line
// catches them and maps them to exit codes; programmer errors are asserts.
#pragma once

#include <stdexcept>
#include <string>

namespace evermap {

// Process exit codes of the `evermap` command line.
enum class ExitCode : int {
  kOk = 0,
  kRuntimeError = 1,  // bad data, bad configuration, I/O failure
  kUsageError = 2,    // bad command line
};

// Base class of every error evermap reports to a user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A configuration file or option is unknown, missing or invalid.
class ConfigError : public Error {
 public:
  using Error::Error;
};

// Input data is malformed, truncated or corrupt.
class DataError : public Error {
 public:
  using Error::Error;
};

// The operating system refused an I/O operation (open, write, rename...).
class IoError : public Error {
 public:
  using Error::Error;
};

// The command line itself is wrong (exit code 2).
class UsageError : public Error {
 public:
  using Error::Error;
};

// "<what>: <strerror(errno_value)>" for IoError messages.
std::string ErrnoMessage(const std::string& what, int errno_value);

}  // namespace evermap
