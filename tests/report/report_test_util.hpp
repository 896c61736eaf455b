#pragma once
// Comparing whole output trees in the report tests: the final files (not temporaries), their
// modification times, and byte-for-byte equality of two trees.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "../cli/cli_harness.hpp"

namespace tres::test {

inline nlohmann::json read_json(const std::filesystem::path& p) { return nlohmann::json::parse(slurp(p)); }

/// Final files (not temporaries: no path component starting with '.') under `root`, by relative path.
inline std::map<std::string, std::filesystem::path> final_files(const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  std::map<std::string, fs::path> out;
  if (!fs::exists(root)) return out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    if (it->path().filename().string().front() == '.') {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) out[fs::relative(it->path(), root).string()] = it->path();
  }
  return out;
}

inline std::map<std::string, std::filesystem::file_time_type> mtimes(const std::filesystem::path& root) {
  std::map<std::string, std::filesystem::file_time_type> out;
  for (const auto& [rel, p] : final_files(root)) out[rel] = std::filesystem::last_write_time(p);
  return out;
}

/// The same final files in both trees, with the same bytes.
inline void expect_same_bytes(const std::filesystem::path& a, const std::filesystem::path& b) {
  const auto fa = final_files(a), fb = final_files(b);
  std::set<std::string> na, nb;
  for (const auto& [k, v] : fa) na.insert(k);
  for (const auto& [k, v] : fb) nb.insert(k);
  ASSERT_EQ(na, nb);
  for (const auto& [rel, p] : fa) EXPECT_TRUE(slurp(p) == slurp(fb.at(rel))) << rel << " differs";
}

}  // namespace tres::test
