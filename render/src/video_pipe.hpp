#pragma once
// The ffmpeg command line as a video encoder (docs/rendering-stack.md, "Video"): a child process whose
// stdin is a pipe we write raw RGBA frames into while they are rendered. RAII: the destructor
// closes the pipe and reaps the child, so an exception mid-run leaves no zombie behind.
// Private to tres::render (src/).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tres::render {

/// `name` itself when it contains a '/' and is executable, else the first executable
/// PATH entry/name; nullopt when there is none.
[[nodiscard]] std::optional<std::filesystem::path> find_executable(const std::string& name);

class FfmpegPipe {
 public:
  /// Starts `exe args...` with stdin from a pipe and stdout/stderr appended to `log_file`.
  /// Throws tres::InternalError when the process cannot be started.
  FfmpegPipe(const std::filesystem::path& exe, const std::vector<std::string>& args,
             const std::filesystem::path& log_file);
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;
  ~FfmpegPipe();

  /// Writes all `n` bytes; false when ffmpeg has gone away (its log says why).
  [[nodiscard]] bool write(const std::uint8_t* data, std::size_t n);
  /// Closes the pipe and waits; the exit status (0: the output is complete), or -1 when it
  /// was killed by a signal.
  [[nodiscard]] int finish();

 private:
  int fd_ = -1;
  int pid_ = -1;
};

/// The last `max_chars` characters of a text file ("" when unreadable), for error messages.
[[nodiscard]] std::string file_tail(const std::filesystem::path& file, std::size_t max_chars = 400);

}  // namespace tres::render
