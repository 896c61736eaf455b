#pragma once
#include <cstddef>
#include <string>

namespace tres {
/// The shortest decimal text that reads back to exactly `x`, laid out as std::to_chars(double)
/// does (%f or %e, whichever is shorter), so files compare byte for byte and lose nothing. -0 is
/// written as 0; NaN or infinity throws InternalError.
[[nodiscard]] std::string shortest(double x);
/// Room shortest() needs at most: "-2.2250738585072014e-308" is 24 characters.
inline constexpr std::size_t kShortestMaxChars = 32;
/// Writes shortest(x) at `out`, which has room for kShortestMaxChars; returns the end.
char* write_shortest(char* out, double x);
/// Appends shortest(x) to `out` without a temporary string.
void append_shortest(std::string& out, double x);
/// shortest(x) through std::to_chars alone: the definition that shortest() is tested against.
[[nodiscard]] std::string shortest_reference(double x);
}  // namespace tres
