#include "tres/common/verify.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <xxhash.h>
#include <nlohmann/json.hpp>

#include "tres/common/error.hpp"

namespace fs = std::filesystem;

namespace tres {

std::string xxh3_hex(std::string_view bytes) {
  return fmt::format("{:016x}", static_cast<std::uint64_t>(XXH3_64bits(bytes.data(), bytes.size())));
}

FileRecord file_record(std::string_view name, std::string_view content) {
  FileRecord r;
  r.bytes = content.size();
  r.hash = xxh3_hex(content);
  if (name.ends_with(".csv")) {
    // memchr from line to line: a CSV's lines are long, and memchr is a vector scan where
    // std::count goes byte by byte (a sixth of writing history.csv's text).
    std::uint64_t lines = 0;
    for (const char *p = content.data(), *end = p + content.size();
         p != end && (p = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)))) != nullptr;
         ++p)
      ++lines;
    r.rows = lines > 0 ? lines - 1 : 0;  // the header is not a row
  }
  return r;
}

std::string record_problem(const fs::path& root, std::string_view name, const StatedRecord& stated,
                           std::string_view index, std::string* found_hash) {
  const fs::path file = root / name;
  const auto content = read_bytes_if_any(file);
  if (!content) {
    std::error_code ec;
    return fs::exists(file, ec) ? fmt::format("{}: cannot be read", name)
                                : fmt::format("{}: missing ({} lists it): deleted", name, index);
  }
  const FileRecord found = file_record(name, *content);
  if (found_hash) *found_hash = found.hash;
  if (found.bytes == 0 && stated.bytes.value_or(0) != 0)
    return fmt::format("{}: empty, {} says {} bytes: emptied", name, index, *stated.bytes);
  if (found.rows && stated.rows && *found.rows != *stated.rows)
    return fmt::format("{}: {} rows, {} says {}: truncated or edited", name, *found.rows, index, *stated.rows);
  if (stated.bytes && found.bytes != *stated.bytes)
    return fmt::format("{}: {} bytes, {} says {}: truncated or edited", name, found.bytes, index, *stated.bytes);
  if (found.hash != stated.hash) {
    return fmt::format("{}: content does not match its hash in {} ({} vs {}): damaged or edited", name, index,
                       found.hash, stated.hash);
  }
  return "";
}

namespace {
constexpr std::string_view kSelfKey = "\"self_hash\": \"";

/// Where the 16 hex digits of the self hash start, or npos unless the key occurs exactly once.
std::size_t self_hash_at(std::string_view text) {
  const std::size_t at = text.find(kSelfKey);
  if (at == std::string_view::npos || text.find(kSelfKey, at + 1) != std::string_view::npos)
    return std::string_view::npos;
  const std::size_t digits = at + kSelfKey.size();
  if (digits + kZeroHash.size() + 1 > text.size() || text[digits + kZeroHash.size()] != '"')
    return std::string_view::npos;
  return digits;
}
}  // namespace

std::string seal_self_hash(std::string text) {
  const std::size_t at = self_hash_at(text);
  if (at == std::string::npos || text.compare(at, kZeroHash.size(), kZeroHash) != 0) {
    throw InternalError("summary.json: the self_hash placeholder is not there exactly once");
  }
  const std::string h = xxh3_hex(text);
  text.replace(at, kZeroHash.size(), h);
  return text;
}

std::optional<std::string> read_bytes_if_any(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return ss.str();
}

std::string RunCheck::text() const {
  if (status == Status::kUnverified) return "unverified (" + unverified_why + ")";
  std::string out;
  for (const auto& p : problems) out += (out.empty() ? "" : "; ") + p;
  return out;
}

RunCheck check_run_directory(const fs::path& dir) {
  RunCheck c;
  const auto damaged = [&](std::string why) {
    c.status = RunCheck::Status::kDamaged;
    c.problems.push_back(std::move(why));
  };
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    damaged(fs::exists(dir, ec) ? "not a folder" : "not found");
    return c;
  }
  const auto text = read_bytes_if_any(dir / "summary.json");
  if (!text) {
    if (fs::exists(dir / "summary.json", ec)) {
      damaged("summary.json: cannot be read");
    } else if (fs::exists(dir / "history.units.json", ec) || fs::exists(dir / "scenario.resolved.yaml", ec)) {
      damaged("summary.json: missing: the folder cannot be checked");  // tres writes the four together
    } else {
      c.status = RunCheck::Status::kUnverified;  // a history alone: made by hand or by another program
      c.unverified_why = "no summary.json";
    }
    return c;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception&) {
    damaged(fmt::format("summary.json: not valid JSON ({} bytes): truncated or damaged", text->size()));
    return c;
  }
  if (!j.is_object()) {
    damaged("summary.json: not a JSON object: damaged");
    return c;
  }
  if (!j.contains("files") && !j.contains("self_hash")) {
    c.status = RunCheck::Status::kUnverified;
    c.unverified_why = "format 1";
    return c;
  }
  // The self hash: the bytes as read with its 16 digits put back to zeros.
  const std::size_t at = self_hash_at(*text);
  if (at == std::string::npos || !j.contains("self_hash") || !j["self_hash"].is_string()) {
    damaged("summary.json: no self_hash of 16 hex digits: damaged or edited");
  } else {
    std::string zeroed = *text;
    const std::string stated = zeroed.substr(at, kZeroHash.size());
    zeroed.replace(at, kZeroHash.size(), kZeroHash);
    const std::string actual = xxh3_hex(zeroed);
    c.hashes["summary.json"] = stated;
    if (actual != stated)
      damaged(fmt::format("summary.json: its content does not match its self_hash ({} vs {}): damaged or edited",
                          actual, stated));
  }
  if (!j.contains("files") || !j["files"].is_object() || j["files"].empty()) {
    damaged("summary.json: no list of files: damaged or edited");
    return c;
  }
  for (const auto& [name, rec] : j["files"].items()) {
    if (name.empty() || name.find('/') != std::string::npos || name == "." || name == ".." || !rec.is_object() ||
        !rec.contains("bytes") || !rec["bytes"].is_number_unsigned() || !rec.contains("hash") ||
        !rec["hash"].is_string()) {
      damaged(fmt::format("summary.json: files: entry '{}' is malformed: damaged or edited", name));
      continue;
    }
    StatedRecord stated{rec["bytes"].get<std::uint64_t>(), std::nullopt, rec["hash"].get<std::string>()};
    if (rec.contains("rows") && rec["rows"].is_number_unsigned()) stated.rows = rec["rows"].get<std::uint64_t>();
    std::string found_hash;
    if (std::string why = record_problem(dir, name, stated, "summary.json", &found_hash); !why.empty())
      damaged(std::move(why));
    if (!found_hash.empty()) c.hashes[name] = found_hash;
  }
  return c;
}

}  // namespace tres
