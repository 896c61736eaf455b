#pragma once
// What the report's pages need to know of an appendix sweep (without the sweep library).
#include <cstdint>
#include <string>

namespace tres::report::detail {

/// What the report needs to know of a sweep file.
struct SweepInfo {
  std::string title;
  std::string sampling;  ///< "grid", "latin_hypercube", "monte_carlo", "one_at_a_time"
  std::int64_t runs = 0;
  /// Everything the results depend on: the sweep file's text, the base scenario as resolved
  /// and the tres version (tres::sweep::sweep_fingerprint; sweep.json's "fingerprint").
  std::string fingerprint;
  std::string reference_outcome;  ///< the base scenario's meta.reference_outcome, or ""
};

}  // namespace tres::report::detail
