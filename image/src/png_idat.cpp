// PNG image data deflated in bands on several threads (png_idat.hpp). Joining independently
// deflated pieces into one zlib stream is what pigz does: every piece but the last ends on a
// byte boundary with an empty stored block (Z_SYNC_FLUSH) and without the final-block bit, so
// an inflater reads them as one stream; the stream's Adler-32 is adler32_combine of the pieces'.
#include "png_idat.hpp"

#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace tres::image::detail {
namespace {

constexpr std::size_t kBandBytes = std::size_t{1} << 20;  // a piece's filtered rows, about

struct Band {
  std::size_t first_row = 0, rows = 0;
  std::string deflated;
  uLong adler = 1;  // of the filtered rows
  std::size_t raw_bytes = 0;
  bool failed = false;
  std::exception_ptr error{};  // what deflate_band threw (out of memory)
};

/// One row as PNG stores it: the filter type, then the pixels' first `out_bytes` bytes, Sub
/// taking away the byte one pixel to the left (mod 256).
void filter_row(const std::uint8_t* in, const PngRows& r, PngFilter filter, std::uint8_t* out) {
  const auto n = static_cast<std::size_t>(r.out_bytes);
  const auto step = static_cast<std::size_t>(r.in_bytes);
  *out++ = filter == PngFilter::kSub ? 1 : 0;
  if (n == step) {
    std::copy(in, in + r.width * n, out);
  } else if (n == 3 && step == 4) {  // RGBA to RGB, spelt out: a copy of a run-time 3 is a memmove call a pixel
    for (std::size_t x = 0; x < r.width; ++x) {
      out[3 * x] = in[4 * x];
      out[3 * x + 1] = in[4 * x + 1];
      out[3 * x + 2] = in[4 * x + 2];
    }
  } else {
    for (std::size_t x = 0; x < r.width; ++x) std::copy(in + x * step, in + x * step + n, out + x * n);
  }
  if (filter == PngFilter::kSub) {
    for (std::size_t i = r.width * n; i-- > n;) out[i] = static_cast<std::uint8_t>(out[i] - out[i - n]);
  }
}

/// Filters and deflates one band a row at a time: only a row of scratch and the deflated bytes
/// are written, since every fresh page costs a fault here (11 MB of filtered rows held whole
/// cost more than the deflating).
void deflate_band(const PngRows& r, PngFilter filter, int level, bool last, Band& band) {
  const std::size_t row_bytes = 1 + r.width * static_cast<std::size_t>(r.out_bytes);
  band.raw_bytes = row_bytes * band.rows;
  z_stream z{};
  // Raw deflate (negative window bits): the one zlib header and trailer are written by the caller.
  // [choice] memLevel 6, not zlib's default 8: its hash table of 8 K entries instead of 32 K is
  // slid every 32 KiB of input (at level 1 on a sheet, that sliding was the most of deflate's
  // time) and misses the cache less; the report's 40 figures deflate 14 % faster into 0.1 %
  // fewer bytes (docs/performance.md, "Report").
  constexpr int kMemLevel = 6;
  if (deflateInit2(&z, level, Z_DEFLATED, -15, kMemLevel, Z_DEFAULT_STRATEGY) != Z_OK) {
    band.failed = true;
    return;
  }
  // Left uninitialised: the pages a bound-sized buffer would zero are mostly never written.
  const std::size_t capacity = deflateBound(&z, static_cast<uLong>(band.raw_bytes)) + 16;  // + the sync flush
  const std::unique_ptr<Bytef[]> deflated(new Bytef[capacity]);
  std::vector<std::uint8_t> row(row_bytes);
  z.next_out = deflated.get();
  z.avail_out = static_cast<uInt>(capacity);
  int rc = Z_OK;
  for (std::size_t y = 0; y < band.rows && rc == Z_OK; ++y) {
    filter_row(r.rows[band.first_row + y], r, filter, row.data());
    band.adler = adler32_z(band.adler, row.data(), row.size());
    z.next_in = row.data();
    z.avail_in = static_cast<uInt>(row.size());
    rc = deflate(&z, Z_NO_FLUSH);
    if (z.avail_in != 0) rc = Z_BUF_ERROR;  // the bound was not enough: never, by zlib's promise
  }
  if (rc == Z_OK) rc = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
  // A sync flush that filled the buffer may not have finished: the band would be cut short.
  band.failed = last ? rc != Z_STREAM_END : (rc != Z_OK || z.avail_out == 0);
  band.deflated.assign(reinterpret_cast<const char*>(deflated.get()), z.total_out);
  deflateEnd(&z);
}

/// zlib's header for a 32 KiB window at `level` (FLEVEL as zlib itself writes it).
std::string zlib_header(int level) {
  const unsigned cmf = 0x78;
  const unsigned flevel = level <= 1 ? 0 : level <= 5 ? 1 : level == 6 ? 2 : 3;
  unsigned flg = flevel << 6;
  flg += 31 - (cmf * 256 + flg) % 31;
  return {static_cast<char>(cmf), static_cast<char>(flg)};
}

}  // namespace

std::string png_image_data(const PngRows& r, PngFilter filter, int level) {
  if (r.rows.empty() || r.width == 0) throw std::invalid_argument("encode_png: an image without pixels");
  const std::size_t row_bytes = 1 + r.width * static_cast<std::size_t>(r.out_bytes);
  const std::size_t rows_per_band = std::max<std::size_t>(1, kBandBytes / row_bytes);
  std::vector<Band> bands;
  for (std::size_t y = 0; y < r.rows.size(); y += rows_per_band) {
    Band band;
    band.first_row = y;
    band.rows = std::min(rows_per_band, r.rows.size() - y);
    bands.push_back(std::move(band));
  }
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < bands.size(); i = next++) {
      try {
        deflate_band(r, filter, level, i + 1 == bands.size(), bands[i]);
      } catch (...) {  // out of memory on a helper thread: rethrown below, on the caller's
        bands[i].error = std::current_exception();
      }
    }
  };
  const std::size_t helpers =
      std::min<std::size_t>(bands.size(), std::max(1U, std::thread::hardware_concurrency())) - 1;
  std::vector<std::jthread> threads;
  for (std::size_t i = 0; i < helpers; ++i) threads.emplace_back(work);
  work();
  threads.clear();  // joined

  std::string out = zlib_header(level);
  uLong adler = adler32_z(0, nullptr, 0);
  for (const Band& b : bands) {
    if (b.error) std::rethrow_exception(b.error);
    if (b.failed) throw std::runtime_error("encode_png: zlib could not deflate the image");
    out += b.deflated;
    adler = adler32_combine(adler, b.adler, static_cast<z_off_t>(b.raw_bytes));
  }
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((adler >> shift) & 0xFF));
  return out;
}

}  // namespace tres::image::detail
