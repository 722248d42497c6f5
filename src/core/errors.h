// Error types shared by every layer. Setup errors throw; run outcomes are values (see runner).
#pragma once

#include <stdexcept>
#include <string>

#include "core/text.h"

namespace fb {

// Process exit codes of the forcebench CLI (docs/reference/exit-codes.md).
enum ExitCode : int { kExitOk = 0, kExitRunFailed = 1, kExitBadInput = 2 };

// Bad user input: a scenario, an override, a missing file, an unwritable folder. The message
// names what and where (a JSON pointer or a file path) and, where it applies, the allowed range.
// Every message is one line of bounded length: user text in it is escaped (core/text.h).
class InputError : public std::runtime_error {
 public:
  static constexpr std::size_t kMaxBytes = 2000;
  explicit InputError(const std::string& what) : std::runtime_error(OneLine(what, kMaxBytes)) {}
};

// An input error located at a JSON pointer inside a scenario: "<source>: <ptr>: <message>".
inline InputError InputErrorAt(const std::string& source, const std::string& ptr,
                               const std::string& message) {
  std::string where = source.empty() ? ptr : source + ": " + ptr;
  return InputError(where + ": " + message);
}

}  // namespace fb
