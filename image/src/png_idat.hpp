#pragma once
// A PNG's image data (the zlib stream its IDAT chunks carry), made in bands on several threads.
// libpng filters and deflates on the calling thread only, and a 1700 x 2200 sheet is 11 MB to
// deflate: about 21 ms at level 1, the last step of a cold `tres plot sheet` after drawing.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "tres/image/image.hpp"

namespace tres::image::detail {

/// What one encoding's rows are: `rows[y]` points at `width` pixels of `in_bytes` bytes each, of
/// which the first `out_bytes` are written (4 -> 3 drops RGBA's opaque alpha).
struct PngRows {
  std::span<const std::uint8_t* const> rows;
  std::size_t width = 0;
  int in_bytes = 4;
  int out_bytes = 4;
};

/// The zlib stream of the filtered rows (PNG's filter method 0: a filter-type byte, then the
/// row; None or Sub). Rows are deflated in bands of about 1 MiB, each with a fresh dictionary,
/// on up to hardware_concurrency() threads; a band ends with a sync flush so the bands join into
/// one stream, the last with the final block, and the Adler-32 of all is combined from the
/// bands'. The bands depend only on the image, so the bytes do not depend on the thread count.
/// Throws std::invalid_argument for no rows or no width, std::runtime_error if zlib fails, and
/// std::bad_alloc (from whichever thread ran out) when memory does.
[[nodiscard]] std::string png_image_data(const PngRows& rows, PngFilter filter, int level);

}  // namespace tres::image::detail
