#include "tres/common/error.hpp"

#include <cstring>

#include <fmt/format.h>

namespace tres {
namespace {
std::string compose(const std::string& where, const std::vector<Problem>& problems) {
  std::string out;
  if (!where.empty()) out += where + ": ";
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (i > 0) out += "; ";
    if (!problems[i].field.empty()) out += problems[i].field + ": ";
    out += problems[i].message;
  }
  return out;
}

std::vector<Problem> at_least_one(std::vector<Problem> problems) {
  if (problems.empty()) problems.push_back({"", "invalid input"});  // a caller's slip; still a message
  return problems;
}
}  // namespace

InputError::InputError(std::string where, std::string field, std::string message)
    : InputError(std::move(where), std::vector<Problem>{{std::move(field), std::move(message)}}) {}

InputError::InputError(std::string message) : InputError("", "", std::move(message)) {}

InputError::InputError(std::string where, std::vector<Problem> problems)
    : std::runtime_error(""), where_(std::move(where)), problems_(at_least_one(std::move(problems))) {
  static_cast<std::runtime_error&>(*this) = std::runtime_error(compose(where_, problems_));
}

EnvironmentError::EnvironmentError(const std::string& path, const std::string& doing, int errno_value)
    : EnvironmentError(path, doing, std::string(std::strerror(errno_value))) {}

EnvironmentError::EnvironmentError(const std::string& path, const std::string& doing, const std::string& reason)
    : std::runtime_error(fmt::format("{}: {}: {}", path, doing, reason)), path_(path), doing_(doing), reason_(reason) {}

std::string location(const std::string& file, int line) { return line > 0 ? fmt::format("{}:{}", file, line) : file; }
}  // namespace tres
