// PNG encoding and decoding with libpng. libpng reports errors by longjmp; every function that
// calls it sets its jump point before any libpng call and keeps the objects it owns outside the
// region between setjmp and longjmp, so nothing with a destructor is skipped.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "png_idat.hpp"
#include "tres/common/atomic_file.hpp"
#include "tres/common/error.hpp"
#include "tres/common/hash.hpp"
#include "tres/common/huge_page_heap.hpp"
#include "tres/image/image.hpp"

namespace tres::image {
namespace {

constexpr double kMetresPerInch = 0.0254;

/// Where libpng's error text lands; the error callback copies it here, then jumps.
struct ErrorSink {
  char message[256] = {};
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  if (sink != nullptr && message != nullptr) {
    std::strncpy(sink->message, message, sizeof(sink->message) - 1);
  }
  png_longjmp(png, 1);
}

void on_png_warning(png_structp /*png*/, png_const_charp /*message*/) {}

struct MemoryReader {
  std::string_view bytes;
  std::size_t offset = 0;
};

void read_from_memory(png_structp png, png_bytep out, png_size_t length) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (reader->bytes.size() - reader->offset < length) png_error(png, "file truncated");
  std::memcpy(out, reader->bytes.data() + reader->offset, length);
  reader->offset += length;
}

void write_to_string(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void flush_nothing(png_structp /*png*/) {}

bool is_ascii(std::string_view text) noexcept {
  return std::all_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
}

/// A PNG keyword: 1-79 printable Latin-1 characters, no leading, trailing or double spaces.
bool valid_keyword(std::string_view key) noexcept {
  if (key.empty() || key.size() > 79 || key.front() == ' ' || key.back() == ' ') return false;
  if (key.find("  ") != std::string_view::npos) return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u >= 32 && u <= 126);  // ASCII printable only: keeps keywords identical in UTF-8
  });
}

/// tEXt carries Latin-1; turn it into UTF-8 so the map holds one encoding.
std::string latin1_to_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x80) {
      out.push_back(c);
    } else {
      out.push_back(static_cast<char>(0xC0 | (u >> 6)));
      out.push_back(static_cast<char>(0x80 | (u & 0x3F)));
    }
  }
  return out;
}

}  // namespace

void resize_for_overwrite(std::vector<std::uint8_t>& bytes, std::size_t n) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;  // x86-64 transparent huge page
  if (n >= 2 * kHuge && bytes.capacity() < n) {
    bytes.clear();
    bytes.shrink_to_fit();
    bytes.reserve(n);  // untouched yet: the advice applies before the first fault
    advise_huge_pages(bytes.data(), n);
  }
  bytes.resize(n);
}

Image::Image(int width_px, int height_px, std::uint32_t rgba_fill) : width(width_px), height(height_px) {
  if (width_px < 0 || height_px < 0) throw std::invalid_argument("Image: negative size");
  const std::size_t n = static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px);
  const std::uint8_t px[4] = {static_cast<std::uint8_t>(rgba_fill >> 24), static_cast<std::uint8_t>(rgba_fill >> 16),
                              static_cast<std::uint8_t>(rgba_fill >> 8), static_cast<std::uint8_t>(rgba_fill)};
  resize_for_overwrite(rgba, 4 * n);
  if (px[0] == px[1] && px[1] == px[2] && px[2] == px[3]) {
    if (px[0] != 0) std::memset(rgba.data(), px[0], rgba.size());  // white: one memset, not a store per pixel
    return;
  }
  for (std::size_t i = 0; i < n; ++i) std::memcpy(rgba.data() + 4 * i, px, 4);
}

namespace {

/// What one PNG encoding needs besides the pixels' rows: everything libpng reads is prepared
/// before its jump point.
struct EncodeJob {
  int width = 0, height = 0;
  int color_type = PNG_COLOR_TYPE_RGBA;
  bool strip_filler = false;  ///< RGBA rows written as RGB (opaque images)
  std::vector<png_bytep> rows{};
  std::vector<png_color> palette{};  ///< colour type PALETTE only
};

void check_options(const Metadata& metadata, const PngOptions& options) {
  if (options.compression_level < 0 || options.compression_level > 9) {
    throw std::invalid_argument("encode_png: compression level must be 0-9");
  }
  for (const auto& [key, value] : metadata) {
    if (!valid_keyword(key)) throw std::invalid_argument(fmt::format("encode_png: '{}' is not a PNG keyword", key));
  }
}

std::string encode_job(EncodeJob& job, const Metadata& metadata, const PngOptions& options) {
  std::vector<png_text> texts;
  texts.reserve(metadata.size());
  for (const auto& [key, value] : metadata) {
    png_text t{};
    t.compression = is_ascii(value) ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
    t.key = const_cast<png_charp>(key.c_str());
    t.text = const_cast<png_charp>(value.c_str());
    if (t.compression == PNG_TEXT_COMPRESSION_NONE) {
      t.text_length = value.size();
    } else {
      t.itxt_length = value.size();
    }
    texts.push_back(t);
  }
  const int in_bytes = job.color_type == PNG_COLOR_TYPE_PALETTE ? 1 : 4;
  const std::string image_data = detail::png_image_data({.rows = job.rows,
                                                         .width = static_cast<std::size_t>(job.width),
                                                         .in_bytes = in_bytes,
                                                         .out_bytes = job.strip_filler ? 3 : in_bytes},
                                                        options.filter, options.compression_level);
  std::string out;
  out.reserve(image_data.size() + 4096);
  ErrorSink sink;

  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
  if (png == nullptr) throw std::bad_alloc();
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::bad_alloc();
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(std::string("encode_png: libpng: ") + sink.message);
  }
  png_set_write_fn(png, &out, write_to_string, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(job.width), static_cast<png_uint_32>(job.height), 8, job.color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!job.palette.empty()) png_set_PLTE(png, info, job.palette.data(), static_cast<int>(job.palette.size()));
  if (options.dpi > 0.0) {
    const auto ppm = static_cast<png_uint_32>(std::lround(options.dpi / kMetresPerInch));
    png_set_pHYs(png, info, ppm, ppm, PNG_RESOLUTION_METER);
  }
  if (!texts.empty()) png_set_text(png, info, texts.data(), static_cast<int>(texts.size()));
  png_write_info(png, info);  // signature, header, palette, pHYs and the text chunks
  // The image data is deflated already (png_idat.hpp), so it goes in as one IDAT chunk, and
  // IEND after it: png_write_end would refuse a stream whose IDAT it did not write itself.
  png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), reinterpret_cast<png_const_bytep>(image_data.data()),
                  image_data.size());
  png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace

std::string encode_png(const Image& image, const Metadata& metadata, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != 4 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw std::invalid_argument(
        fmt::format("encode_png: {}x{} image with {} bytes", image.width, image.height, image.rgba.size()));
  }
  check_options(metadata, options);
  // Opaque images are written as RGB (png_idat.cpp drops the alpha byte): a quarter less to
  // filter and deflate, and decoders hand back the same RGBA.
  const bool opaque = [&] {
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) {
      if (image.rgba[i] != 255) return false;
    }
    return true;
  }();
  EncodeJob job{.width = image.width,
                .height = image.height,
                .color_type = opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA,
                .strip_filler = opaque,
                .rows = {},
                .palette = {}};
  job.rows.resize(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    job.rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(image.at(0, y));  // png_bytep: not const, never written
  }
  return encode_job(job, metadata, options);
}

std::string encode_png(const IndexedImage& image, const Metadata& metadata, const PngOptions& options) {
  const auto w = static_cast<std::size_t>(std::max(image.width, 0)),
             h = static_cast<std::size_t>(std::max(image.height, 0));
  if (w == 0 || h == 0 || image.index.size() != w * h || image.palette_rgb.empty() || image.palette_rgb.size() > 256) {
    throw std::invalid_argument(fmt::format("encode_png: {}x{} indexed image with {} bytes and {} colours", image.width,
                                            image.height, image.index.size(), image.palette_rgb.size()));
  }
  const std::uint8_t top = *std::max_element(image.index.begin(), image.index.end());
  if (top >= image.palette_rgb.size()) throw std::invalid_argument("encode_png: a palette index beyond the palette");
  check_options(metadata, options);
  EncodeJob job{.width = image.width,
                .height = image.height,
                .color_type = PNG_COLOR_TYPE_PALETTE,
                .strip_filler = false,
                .rows = {},
                .palette = {}};
  for (const std::uint32_t c : image.palette_rgb) {
    job.palette.push_back({static_cast<png_byte>(c >> 16), static_cast<png_byte>(c >> 8), static_cast<png_byte>(c)});
  }
  job.rows.resize(h);
  for (std::size_t y = 0; y < h; ++y) job.rows[y] = const_cast<png_bytep>(image.index.data() + y * w);
  return encode_job(job, metadata, options);
}

void write_png(const std::filesystem::path& path, const Image& image, const Metadata& metadata,
               const PngOptions& options) {
  write_file_atomic(path, encode_png(image, metadata, options));
}

void write_png(const std::filesystem::path& path, const IndexedImage& image, const Metadata& metadata,
               const PngOptions& options) {
  write_file_atomic(path, encode_png(image, metadata, options));
}

DecodedPng decode_png(std::string_view bytes, const std::string& name) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0) {
    throw InputError(name, "", "not a PNG file (bad signature)");
  }
  DecodedPng result;
  std::vector<png_bytep> rows;
  MemoryReader reader{bytes, 0};
  ErrorSink sink;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
  if (png == nullptr) throw std::bad_alloc();
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::bad_alloc();
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(name, "", std::string("corrupt PNG: ") + sink.message);
  }
  png_set_read_fn(png, &reader, read_from_memory);
  png_read_info(png, info);
  // Whatever the stored format, hand back 8-bit RGBA.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const auto width = png_get_image_width(png, info);
  const auto height = png_get_image_height(png, info);
  if (png_get_rowbytes(png, info) != 4 * static_cast<std::size_t>(width)) png_error(png, "unexpected row size");
  result.image.width = static_cast<int>(width);
  result.image.height = static_cast<int>(height);
  resize_for_overwrite(result.image.rgba, 4 * static_cast<std::size_t>(width) * height);
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = result.image.rgba.data() + 4 * static_cast<std::size_t>(width) * y;
  png_read_image(png, rows.data());
  png_read_end(png, info);  // text after the image data lands in the same info
  png_textp texts = nullptr;
  int n_texts = 0;
  png_get_text(png, info, &texts, &n_texts);
  for (int i = 0; i < n_texts; ++i) {
    const png_text& t = texts[i];
    const bool utf8 = t.compression == PNG_ITXT_COMPRESSION_NONE || t.compression == PNG_ITXT_COMPRESSION_zTXt;
    const std::string_view text(t.text, utf8 ? t.itxt_length : t.text_length);
    result.metadata[t.key] = utf8 ? std::string(text) : latin1_to_utf8(text);
  }
  png_uint_32 ppm_x = 0;
  png_uint_32 ppm_y = 0;
  int unit = 0;
  if (png_get_pHYs(png, info, &ppm_x, &ppm_y, &unit) != 0 && unit == PNG_RESOLUTION_METER) {
    result.dpi = std::round(ppm_x * kMetresPerInch * 100.0) / 100.0;
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return result;
}

DecodedPng read_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path.string(), "", "cannot open the PNG file (missing or unreadable)");
  const std::streamoff size = in.tellg();
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in) throw InputError(path.string(), "", "cannot read the PNG file");
  return decode_png(bytes, path.string());
}

bool pixels_equal(const Image& a, const Image& b) noexcept {
  return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

std::string pixel_hash(const Image& image) {
  const std::string header = fmt::format("{}x{}:", image.width, image.height);
  const std::uint64_t seed = fnv1a64(header);
  const std::string_view pixels(reinterpret_cast<const char*>(image.rgba.data()), image.rgba.size());
  return fmt::format("{:016x}", fnv1a64(pixels, seed));
}

std::string png_library_version() { return png_get_libpng_ver(nullptr); }

}  // namespace tres::image
