#pragma once
// tres::image: the one image type tres passes around and its PNG file form.
//
// Conventions, stated once:
//  - An Image is 8-bit RGBA, straight (not premultiplied) alpha, rows top-down, no padding:
//    pixel (x, y) starts at rgba[4 * (y * width + x)].
//  - PNG metadata is a map of keyword -> UTF-8 text. Keywords are 1-79 printable Latin-1
//    characters. A value that is plain ASCII is written as a tEXt chunk, anything else as an
//    uncompressed iTXt chunk (UTF-8), so "°" and "θ" survive. read_png() returns both kinds
//    (and zTXt) in the same map. The map is ordered, so the same image and metadata always
//    give the same bytes; no tIME chunk is ever written.
//  - Writing is atomic: the PNG is encoded in memory, written to a temporary sibling and
//    renamed, so no half-written PNG ever carries its final name.
//  - Compare images by their decoded pixels (pixels_equal, pixel_hash), not by PNG bytes: the
//    bytes also depend on zlib and the encoder settings.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace tres::image {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< 4 * width * height bytes, rows top-down

  Image() = default;
  /// A width x height image filled with one colour (default opaque white).
  Image(int width_px, int height_px, std::uint32_t rgba_fill = 0xFFFFFFFFU);

  [[nodiscard]] bool empty() const noexcept { return width <= 0 || height <= 0; }
  /// Pointer to the 4 bytes of pixel (x, y); no bounds check.
  [[nodiscard]] const std::uint8_t* at(int x, int y) const noexcept {
    return rgba.data() +
           4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
  }
  [[nodiscard]] std::uint8_t* at(int x, int y) noexcept {
    return rgba.data() +
           4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
  }
};

/// Resizes `bytes` to `n` for contents that are about to be written in full (a decoded or
/// rendered page, a diff mask). A page-sized buffer is fresh memory, and on this kind of VM
/// every fresh 4 KiB page costs a fault of about 3.5 us (15 MB: 56 ms, more than drawing the
/// sheet); so for buffers of 4 MiB and more the kernel is first asked for transparent huge
/// pages (madvise, which Debian's kernels honour), which cuts that to about 5 ms. Contents are
/// zero, as with resize().
void resize_for_overwrite(std::vector<std::uint8_t>& bytes, std::size_t n);

/// keyword -> UTF-8 text.
using Metadata = std::map<std::string, std::string>;

enum class PngFilter { kNone, kSub };

struct PngOptions {
  int compression_level = 1;  ///< zlib level 1-9; 1-3 is fast and nearly as small (docs/rendering-stack.md)
  PngFilter filter = PngFilter::kSub;
  double dpi = 0.0;  ///< > 0 writes a pHYs chunk (pixels per metre = dpi / 0.0254)
};

struct DecodedPng {
  Image image;        ///< converted to 8-bit RGBA whatever the file's format
  Metadata metadata;  ///< tEXt, zTXt and iTXt chunks
  double dpi = 0.0;   ///< from pHYs when its unit is the metre, else 0
};

/// Encodes to PNG bytes in memory. Throws std::invalid_argument for an inconsistent image
/// or a keyword that PNG cannot carry.
[[nodiscard]] std::string encode_png(const Image& image, const Metadata& metadata = {}, const PngOptions& options = {});
/// An image of at most 256 colours as palette indices: one byte per pixel instead of three or
/// four, so a third of the bytes to deflate (the compare's diff picture). Decoders hand back
/// the RGBA of palette[index] (decode_png does), opaque.
struct IndexedImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> index;         ///< width * height bytes, rows top-down
  std::vector<std::uint32_t> palette_rgb;  ///< 0xRRGGBB, at most 256, every index < its size
};
/// Encodes an IndexedImage as a palette PNG (colour type 3, 8 bits). Throws std::invalid_argument
/// for an inconsistent image.
[[nodiscard]] std::string encode_png(const IndexedImage& image, const Metadata& metadata = {},
                                     const PngOptions& options = {});
/// Encodes and writes atomically. Throws tres::InputError naming the file if it cannot be written.
void write_png(const std::filesystem::path& path, const Image& image, const Metadata& metadata = {},
               const PngOptions& options = {});
void write_png(const std::filesystem::path& path, const IndexedImage& image, const Metadata& metadata = {},
               const PngOptions& options = {});

/// Decodes PNG bytes; `name` is used in error messages. Throws tres::InputError.
[[nodiscard]] DecodedPng decode_png(std::string_view bytes, const std::string& name = "<memory>");
/// Reads a PNG file. Throws tres::InputError naming the file when it is missing or not a PNG.
[[nodiscard]] DecodedPng read_png(const std::filesystem::path& path);

/// True when both images have the same size and identical RGBA bytes.
[[nodiscard]] bool pixels_equal(const Image& a, const Image& b) noexcept;
/// FNV-1a over width, height and the RGBA bytes, as 16 hex digits: a key for decoded pixels.
[[nodiscard]] std::string pixel_hash(const Image& image);
/// The libpng version string compiled against and running, e.g. "1.6.39".
[[nodiscard]] std::string png_library_version();

}  // namespace tres::image
