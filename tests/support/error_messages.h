// The message of the evermap error a call must throw, for tests that check
// what a user is told. Each helper runs `fn` once; if `fn` throws the
// expected error kind it returns e.what(), otherwise (another exception, or
// nothing thrown) it records a non-fatal GoogleTest failure saying which and
// returns "".
#pragma once

#include <functional>
#include <string>

namespace evermap::testing {

// Expects evermap::DataError (core/error.h).
std::string DataErrorMessage(const std::function<void()>& fn);

// Expects evermap::ConfigError (core/error.h).
std::string ConfigErrorOf(const std::function<void()>& fn);

// Expects evermap::IoError (core/error.h).
std::string IoErrorMessage(const std::function<void()>& fn);

}  // namespace evermap::testing
