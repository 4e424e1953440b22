#pragma once
// Errors caused by what the user gave us (flags, configs, input files). The CLI turns
// every one of them into a message and exit code 2; anything else is a bug.
#include <stdexcept>
#include <string>

namespace testbed {

class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A bad command line: unknown flag, missing or malformed value.
class UsageError : public UserError {
 public:
  using UserError::UserError;
};

// A bad config value or key; the message names the source (file or --set), key and
// what is allowed.
class ConfigError : public UserError {
 public:
  using UserError::UserError;
};

// A file we were asked to read or write: missing, unreadable, malformed, unwritable.
class FileError : public UserError {
 public:
  using UserError::UserError;
};

}  // namespace testbed
