#include "ancat/core/error.hpp"

#include <utility>

namespace ancat::core {

namespace {
/// `text` on one line: line breaks and other control characters (which a library's message may
/// quote from the input) written as escapes, so every error stays the one line the CLI promises.
std::string one_line(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += ' ';
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      out += '?';
    else
      out += c;
  }
  return out;
}

std::string format_config_message(const std::string& file, int line, const std::string& key,
                                  const std::string& reason) {
  std::string message = file;
  if (line > 0) message += ":" + std::to_string(line);
  message += ": ";
  if (!key.empty()) message += key + ": ";
  message += reason;
  return one_line(message);
}
}  // namespace

IoError::IoError(const std::string& message) : std::runtime_error(one_line(message)) {}

NumericalError::NumericalError(const std::string& message) : std::runtime_error(one_line(message)) {}

ConfigError::ConfigError(std::string file, int line, std::string key, std::string reason)
    : std::runtime_error(format_config_message(file, line, key, reason)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

}  // namespace ancat::core
