#include "tres/common/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <system_error>

#include <fmt/format.h>

#include "tres/common/error.hpp"

namespace fs = std::filesystem;

namespace tres {

fs::path temporary_sibling(const fs::path& path) {
  static std::atomic<unsigned> counter{0};  // uniqueness within the process; pid across processes
  const auto name = fmt::format(".{}.tmp-{}-{}", path.filename().string(), ::getpid(), counter++);
  return path.parent_path() / name;
}

namespace {
/// Closes the descriptor and removes the temporary unless released (RAII for the failure paths).
struct TemporaryFile {
  fs::path path;
  int fd = -1;
  ~TemporaryFile() {
    if (fd >= 0) ::close(fd);
    if (!path.empty()) {
      std::error_code ec;
      fs::remove(path, ec);
    }
  }
};
}  // namespace

// POSIX calls rather than std::ofstream so that a failure carries its errno (ENOSPC, EFBIG with
// SIGXFSZ ignored, ENOTDIR, EACCES) into the message: the file's final name and the reason.
void write_file_atomic(const fs::path& path, std::string_view content) {
  TemporaryFile tmp{temporary_sibling(path)};
  tmp.fd = ::open(tmp.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (tmp.fd < 0) {
    const int e = errno;
    tmp.path.clear();  // nothing was created
    throw EnvironmentError(path.string(), "cannot create", e);
  }
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ::ssize_t n = ::write(tmp.fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw EnvironmentError(path.string(), "cannot write", n < 0 ? errno : ENOSPC);
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  const int fd = tmp.fd;
  tmp.fd = -1;
  if (::close(fd) != 0) throw EnvironmentError(path.string(), "cannot write", errno);
  if (::rename(tmp.path.c_str(), path.c_str()) != 0) {
    throw EnvironmentError(path.string(), "cannot rename the temporary file into place", errno);
  }
  tmp.path.clear();
}

StagedDirectory::StagedDirectory(fs::path final_path) : final_(std::move(final_path)) {
  if (final_.filename().empty()) final_ = final_.parent_path();  // "out/" -> "out"
  const fs::path parent = final_.parent_path().empty() ? fs::path(".") : final_.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw EnvironmentError(parent.string(), "cannot create the output folder", ec.message());
  staging_ = temporary_sibling(parent / final_.filename());
  fs::create_directory(staging_, ec);
  if (ec) throw EnvironmentError(final_.string(), "cannot create its staging folder", ec.message());
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void StagedDirectory::commit() {
  std::error_code ec;
  if (fs::exists(final_)) {
    // Move the old one aside first so that the final name is never half old, half new.
    const fs::path old = temporary_sibling(final_);
    fs::rename(final_, old, ec);
    if (ec) throw EnvironmentError(final_.string(), "cannot replace the existing output", ec.message());
    fs::rename(staging_, final_, ec);
    std::error_code ignored;
    if (ec)
      fs::rename(old, final_, ignored);  // put the old one back
    else
      fs::remove_all(old, ignored);
  } else {
    fs::rename(staging_, final_, ec);
  }
  if (ec) throw EnvironmentError(final_.string(), "cannot move the output into place", ec.message());
  committed_ = true;
}

}  // namespace tres
