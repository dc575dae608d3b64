#include "error_messages.h"

#include <gtest/gtest.h>

#include <exception>

#include "evermap/core/error.h"

namespace evermap::testing {
namespace {

// Runs `fn` and returns the message of the `E` it throws.
template <class E>
std::string MessageOf(const std::function<void()>& fn, const char* expected) {
  try {
    fn();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected " << expected << ", got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected " << expected << ", nothing was thrown";
  return {};
}

}  // namespace

std::string DataErrorMessage(const std::function<void()>& fn) {
  return MessageOf<DataError>(fn, "DataError");
}

std::string ConfigErrorOf(const std::function<void()>& fn) {
  return MessageOf<ConfigError>(fn, "ConfigError");
}

std::string IoErrorMessage(const std::function<void()>& fn) { return MessageOf<IoError>(fn, "IoError"); }

}  // namespace evermap::testing
