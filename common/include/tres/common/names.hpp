#pragma once
// "Did you mean" hints for every reader of names (scenario keys, parameters, sweep variables).
#include <span>
#include <string>
#include <string_view>

namespace tres {

/// Nearest of `candidates` to `word` by edit distance (case-insensitive), for "did you mean"
/// hints; empty if none is close (within max(2, |word| / 3)).
[[nodiscard]] std::string nearest_name(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace tres
