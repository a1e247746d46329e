#include "ancat/core/error.hpp"

#include <utility>

namespace ancat::core {

namespace {
std::string format_config_message(const std::string& file, int line, const std::string& key,
                                  const std::string& reason) {
  std::string message = file;
  if (line > 0) message += ":" + std::to_string(line);
  message += ": ";
  if (!key.empty()) message += key + ": ";
  message += reason;
  return message;
}
}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key, std::string reason)
    : std::runtime_error(format_config_message(file, line, key, reason)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

}  // namespace ancat::core
