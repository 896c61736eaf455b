#include "tres/common/error.hpp"

#include <cstring>

#include <fmt/format.h>

namespace tres {
namespace {
std::string compose(const std::string& where, const std::string& field, const std::string& message) {
  std::string out;
  if (!where.empty()) out += where + ": ";
  if (!field.empty()) out += field + ": ";
  return out + message;
}
}  // namespace

InputError::InputError(std::string where, std::string field, std::string message)
    : std::runtime_error(compose(where, field, message)),
      where_(std::move(where)), field_(std::move(field)), message_(std::move(message)) {}

InputError::InputError(std::string message) : std::runtime_error(message), message_(std::move(message)) {}

EnvironmentError::EnvironmentError(const std::string& path, const std::string& doing, int errno_value)
    : EnvironmentError(path, doing, std::string(std::strerror(errno_value))) {}

EnvironmentError::EnvironmentError(const std::string& path, const std::string& doing, const std::string& reason)
    : std::runtime_error(fmt::format("{}: {}: {}", path, doing, reason)), path_(path), doing_(doing), reason_(reason) {}

std::string location(const std::string& file, int line) {
  return line > 0 ? fmt::format("{}:{}", file, line) : file;
}
}  // namespace tres
