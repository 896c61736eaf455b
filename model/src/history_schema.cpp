#include "tres/model/history_schema.hpp"

namespace tres::model {

std::optional<Column> column_named(std::string_view n) noexcept {
  for (std::size_t i = 0; i < kColumnCount; ++i) {
    if (kColumnNames[i] == n) return static_cast<Column>(i);
  }
  return std::nullopt;
}

std::string_view meaning(LineCode c) noexcept {
  switch (c) {
    case LineCode::payout:
      return "paying out";
    case LineCode::deployed:
      return "deployed";
    case LineCode::released:
      return "released";
  }
  return "";
}

std::string_view meaning(CrewCode c) noexcept {
  switch (c) {
    case CrewCode::seated:
      return "seated";
    case CrewCode::rail:
      return "on the rail";
    case CrewCode::free:
      return "free";
  }
  return "";
}

}  // namespace tres::model
