#include "tres/common/input_file.hpp"

#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "tres/common/error.hpp"

namespace fs = std::filesystem;

namespace tres {

bool is_utf8(std::string_view text) noexcept {
  // The well-formed byte sequences of Unicode 15, table 3-7: the second byte's range depends on
  // the first byte (E0, ED, F0 and F4 narrow it, to rule out overlong forms, surrogates and
  // code points above U+10FFFF); every other continuation byte is 80..BF.
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const auto* const end = p + text.size();
  while (p < end) {
    const unsigned char b0 = *p;
    if (b0 < 0x80) {
      ++p;
      continue;
    }
    int n = 0;  // continuation bytes
    unsigned char lo = 0x80, hi = 0xBF;
    if (b0 >= 0xC2 && b0 <= 0xDF)
      n = 1;
    else if (b0 == 0xE0) {
      n = 2;
      lo = 0xA0;
    } else if (b0 == 0xED) {
      n = 2;
      hi = 0x9F;
    } else if (b0 >= 0xE1 && b0 <= 0xEF)
      n = 2;
    else if (b0 == 0xF0) {
      n = 3;
      lo = 0x90;
    } else if (b0 >= 0xF1 && b0 <= 0xF3)
      n = 3;
    else if (b0 == 0xF4) {
      n = 3;
      hi = 0x8F;
    } else
      return false;  // 80..C1 (a continuation or an overlong lead), F5..FF
    if (end - p <= n) return false;
    if (p[1] < lo || p[1] > hi) return false;
    for (int i = 2; i <= n; ++i)
      if (p[i] < 0x80 || p[i] > 0xBF) return false;
    p += n + 1;
  }
  return true;
}

void check_input_text(std::string_view text, const std::string& file, std::string_view what) {
  if (text.size() > kMaxInputFileBytes)
    throw InputError(location(file, 1), "",
                     fmt::format("the file is {} bytes; expected at most 16 MiB (README \"Limits\")", text.size()));
  if (!is_utf8(text))
    throw InputError(location(file, 1), "",
                     fmt::format("the file is not valid UTF-8 text; expected {} in UTF-8", what));
}

std::string input_file_problem(const fs::path& file, FileKinds kinds) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);  // follows symbolic links
  if (st.type() == fs::file_type::not_found) return "not found";
  if (ec || !fs::status_known(st)) return "cannot be read: " + ec.message();  // e.g. a name too long
  if (fs::is_directory(st)) return "is a folder";
  if (kinds == FileKinds::regular_only && !fs::is_regular_file(st))
    return "is not a regular file (a device, a pipe or a socket)";
  return {};
}

std::string read_input_file(const fs::path& file, const std::string& field, FileKinds kinds) {
  const std::string name = file.string();
  if (const std::string problem = input_file_problem(file, kinds); !problem.empty())
    throw InputError(name, field, problem == "not found" ? "file not found" : problem + "; expected a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, field, "cannot read the file");
  // Read in blocks up to one byte past the limit: a file's size as reported (0 for a pipe or
  // a /proc file, or one that grows) is not trusted.
  std::string text;
  char block[1 << 16];
  while (in && text.size() <= kMaxInputFileBytes) {
    in.read(block, sizeof block);
    text.append(block, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(name, field, "cannot read the file");
  if (text.size() > kMaxInputFileBytes)
    throw InputError(name, field, "the file is more than 16 MiB; expected at most 16 MiB (README \"Limits\")");
  return text;
}

}  // namespace tres
