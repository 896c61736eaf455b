#include "tres/compare/image_diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "tres/common/error.hpp"

namespace tres::compare {
namespace {

using image::Image;

// pixelmatch's constants: YIQ from RGB, and 35215 = the largest possible delta (black/white).
constexpr double kMaxYiqDelta = 35215.0;

double blend_white(double c, double alpha) { return 255.0 + (c - 255.0) * alpha; }

/// Squared YIQ delta of pixelmatch (colorDelta without the sign), alpha composited over white.
double yiq_delta2(const std::uint8_t* a, const std::uint8_t* b) noexcept {
  double r1 = a[0], g1 = a[1], b1 = a[2];
  double r2 = b[0], g2 = b[1], b2 = b[2];
  if (a[3] < 255) {
    const double al = a[3] / 255.0;
    r1 = blend_white(r1, al);
    g1 = blend_white(g1, al);
    b1 = blend_white(b1, al);
  }
  if (b[3] < 255) {
    const double al = b[3] / 255.0;
    r2 = blend_white(r2, al);
    g2 = blend_white(g2, al);
    b2 = blend_white(b2, al);
  }
  const double dr = r1 - r2, dg = g1 - g2, db = b1 - b2;
  const double y = dr * 0.29889531 + dg * 0.58662247 + db * 0.11448223;
  const double i = dr * 0.59597799 - dg * 0.27417610 - db * 0.32180189;
  const double q = dr * 0.21147017 - dg * 0.52261711 + db * 0.31114694;
  return 0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q;
}

/// How far below white an unchanged pixel is drawn in a diff picture, 0-25: its luma over white,
/// faded to 10 %, as pixelmatch draws the unchanged pixels.
unsigned faded_darkness(const std::uint8_t* p) noexcept {
  const unsigned a = p[3];
  const unsigned luma = (77U * p[0] + 150U * p[1] + 29U * p[2] + 128U) >> 8;
  const unsigned over_white = 255U - ((255U - luma) * a + 127U) / 255U;
  return (255U - over_white) / 10U;
}

/// Calls put(x, y) for each pixel, inside the width x height picture, of a 2-pixel frame just
/// outside `box` (3 px out), so that the red pixels within stay visible.
template <class Put>
void for_each_frame_pixel(const Box& box, int width, int height, Put&& put) {
  const int x0 = box.x0 - 3, x1 = box.x1 + 3, y0 = box.y0 - 3, y1 = box.y1 + 3;
  const auto at = [&](int x, int y) {
    if (x >= 0 && y >= 0 && x < width && y < height) put(x, y);
  };
  for (int t = 0; t < 2; ++t) {
    for (int x = x0; x <= x1; ++x) {
      at(x, y0 + t);
      at(x, y1 - t);
    }
    for (int y = y0; y <= y1; ++y) {
      at(x0 + t, y);
      at(x1 - t, y);
    }
  }
}

std::uint32_t load32(const std::uint8_t* p) noexcept {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

/// 8-bit luma of one row of `n` pixels, BT.601 weights in 8.8 fixed point, alpha over white.
void luma_row(const std::uint8_t* p, std::size_t n, std::uint8_t* out) {
  for (std::size_t k = 0; k < n; ++k, p += 4) {
    unsigned r = p[0], g = p[1], b = p[2];
    const unsigned a = p[3];
    if (a < 255) {  // c' = 255 - (255 - c) a / 255
      r = 255 - ((255 - r) * a + 127) / 255;
      g = 255 - ((255 - g) * a + 127) / 255;
      b = 255 - ((255 - b) * a + 127) / 255;
    }
    out[k] = static_cast<std::uint8_t>((77 * r + 150 * g + 29 * b + 128) >> 8);
  }
}

/// Largest 8-connected cluster of nonzero mask bytes: runs of differing pixels per row, joined
/// with a union-find to the runs of the row above that touch them (overlap or diagonal), so the
/// cost grows with the number of runs, not of pixels.
void largest_cluster(const std::vector<std::uint8_t>& mask, int w, int h, PixelDiff& d) {
  struct Run {
    int y, x0, x1;  // inclusive
  };
  std::vector<Run> runs;
  std::vector<std::int32_t> parent;
  const auto find = [&](std::int32_t i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      auto& p = parent[static_cast<std::size_t>(i)];
      p = parent[static_cast<std::size_t>(p)];  // path halving
      i = p;
    }
    return i;
  };
  std::size_t prev_begin = 0, prev_end = 0;  // the previous row's runs
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = mask.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    const std::size_t row_begin = runs.size();
    std::size_t j = prev_begin;
    for (int x = 0; x < w;) {
      if (row[x] == 0) {
        const void* next = std::memchr(row + x, 1, static_cast<std::size_t>(w - x));
        if (next == nullptr) break;
        x = static_cast<int>(static_cast<const std::uint8_t*>(next) - row);
      }
      int x1 = x;
      while (x1 + 1 < w && row[x1 + 1] != 0) ++x1;
      const auto id = static_cast<std::int32_t>(runs.size());
      runs.push_back({y, x, x1});
      parent.push_back(id);
      // Runs above touching [x - 1, x1 + 1]; the previous row's runs are sorted by x.
      while (j < prev_end && runs[j].x1 < x - 1) ++j;
      for (std::size_t k = j; k < prev_end && runs[k].x0 <= x1 + 1; ++k) {
        const std::int32_t ra = find(id), rb = find(static_cast<std::int32_t>(k));
        if (ra != rb) parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
      }
      x = x1 + 1;
    }
    prev_begin = row_begin;
    prev_end = runs.size();
  }
  std::vector<std::int64_t> size(runs.size(), 0);
  std::vector<Box> box(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto r = static_cast<std::size_t>(find(static_cast<std::int32_t>(i)));
    size[r] += runs[i].x1 - runs[i].x0 + 1;
    box[r].add(runs[i].x0, runs[i].y);
    box[r].add(runs[i].x1, runs[i].y);
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (size[i] > d.largest_cluster) {
      d.largest_cluster = size[i];
      d.cluster_bbox = box[i];
    }
  }
}

}  // namespace

void Box::add(int x, int y) noexcept {
  if (empty()) {
    x0 = x1 = x;
    y0 = y1 = y;
    return;
  }
  x0 = std::min(x0, x);
  x1 = std::max(x1, x);
  y0 = std::min(y0, y);
  y1 = std::max(y1, y);
}

double yiq_distance(const std::uint8_t* rgba_a, const std::uint8_t* rgba_b) noexcept {
  return std::sqrt(yiq_delta2(rgba_a, rgba_b) / kMaxYiqDelta);
}

SsimResult min_ssim(const Image& a, const Image& b, int window) {
  if (a.width != b.width || a.height != b.height) throw InternalError("min_ssim: images of different sizes");
  SsimResult result;
  if (a.empty()) return result;
  const int w = a.width, h = a.height;
  const int wx = std::clamp(window, 1, w), wy = std::clamp(window, 1, h);
  const auto W = static_cast<std::size_t>(w);
  // Rows whose pixels differ anywhere: a band of rows without one has SSIM 1 everywhere. (A
  // row whose RGBA differs but whose luma does not is counted too; its windows are then found
  // to hold no differing luma and skipped below, so the result is the same.)
  std::vector<std::uint8_t> row_diff(static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y)
    row_diff[static_cast<std::size_t>(y)] = std::memcmp(a.at(0, y), b.at(0, y), 4 * W) != 0 ? 1 : 0;
  // Luma only for the rows of the bands that hold a differing row: a page with a few changed
  // pixels converts a few rows, not 2 x 3.7 Mpx. The planes are left uninitialised elsewhere
  // (never read there), so their untouched pages cost nothing.
  std::vector<std::uint8_t> needed(static_cast<std::size_t>(h), 0);
  for (int y = 0; y < h; ++y) {
    if (row_diff[static_cast<std::size_t>(y)] == 0) continue;
    for (int k = std::max(0, y - wy + 1); k <= std::min(h - 1, y + wy - 1); ++k)
      needed[static_cast<std::size_t>(k)] = 1;
  }
  const std::unique_ptr<std::uint8_t[]> la(new std::uint8_t[W * static_cast<std::size_t>(h)]);
  const std::unique_ptr<std::uint8_t[]> lb(new std::uint8_t[W * static_cast<std::size_t>(h)]);
  for (int y = 0; y < h; ++y) {
    if (needed[static_cast<std::size_t>(y)] == 0) continue;
    luma_row(a.at(0, y), W, la.get() + static_cast<std::size_t>(y) * W);
    luma_row(b.at(0, y), W, lb.get() + static_cast<std::size_t>(y) * W);
  }
  // Column sums over the current band of wy rows: x, y, x^2, y^2, xy and "differs" counts.
  // int32 is enough: 64 x 65025 for 8 x 8 (and up to 33000 pixels per column band).
  std::vector<std::int32_t> sx(W), sy(W), sxx(W), syy(W), sxy(W), sd(W);
  auto add_row = [&](int y, int sign) {
    const std::uint8_t* pa = la.get() + static_cast<std::size_t>(y) * W;
    const std::uint8_t* pb = lb.get() + static_cast<std::size_t>(y) * W;
    for (std::size_t x = 0; x < W; ++x) {
      const std::int32_t va = pa[x], vb = pb[x];
      sx[x] += sign * va;
      sy[x] += sign * vb;
      sxx[x] += sign * va * va;
      syy[x] += sign * vb * vb;
      sxy[x] += sign * va * vb;
      sd[x] += sign * (va != vb ? 1 : 0);
    }
  };
  constexpr double kC1 = (0.01 * 255) * (0.01 * 255), kC2 = (0.03 * 255) * (0.03 * 255);
  const double inv_n = 1.0 / (static_cast<double>(wx) * static_cast<double>(wy));
  int band_diff_rows = 0;
  for (int y = 0; y < wy; ++y) band_diff_rows += row_diff[static_cast<std::size_t>(y)];
  bool sums_valid = false;
  for (int top = 0; top + wy <= h; ++top) {
    if (top > 0) {
      band_diff_rows += row_diff[static_cast<std::size_t>(top + wy - 1)] - row_diff[static_cast<std::size_t>(top - 1)];
    }
    if (band_diff_rows == 0) {
      sums_valid = false;  // skipped: rebuild the sums when a differing band comes
      continue;
    }
    if (!sums_valid) {
      std::fill(sx.begin(), sx.end(), 0);
      std::fill(sy.begin(), sy.end(), 0);
      std::fill(sxx.begin(), sxx.end(), 0);
      std::fill(syy.begin(), syy.end(), 0);
      std::fill(sxy.begin(), sxy.end(), 0);
      std::fill(sd.begin(), sd.end(), 0);
      for (int y = top; y < top + wy; ++y) add_row(y, 1);
      sums_valid = true;
    } else {
      add_row(top - 1, -1);
      add_row(top + wy - 1, 1);
    }
    std::int64_t hx = 0, hy = 0, hxx = 0, hyy = 0, hxy = 0, hd = 0;
    for (int x = 0; x < w; ++x) {
      const auto ux = static_cast<std::size_t>(x);
      hx += sx[ux];
      hy += sy[ux];
      hxx += sxx[ux];
      hyy += syy[ux];
      hxy += sxy[ux];
      hd += sd[ux];
      if (x >= wx) {
        const auto ox = static_cast<std::size_t>(x - wx);
        hx -= sx[ox];
        hy -= sy[ox];
        hxx -= sxx[ox];
        hyy -= syy[ox];
        hxy -= sxy[ox];
        hd -= sd[ox];
      }
      if (x < wx - 1 || hd == 0) continue;
      const double mx = static_cast<double>(hx) * inv_n, my = static_cast<double>(hy) * inv_n;
      const double vx = static_cast<double>(hxx) * inv_n - mx * mx;
      const double vy = static_cast<double>(hyy) * inv_n - my * my;
      const double cxy = static_cast<double>(hxy) * inv_n - mx * my;
      const double s = ((2 * mx * my + kC1) * (2 * cxy + kC2)) / ((mx * mx + my * my + kC1) * (vx + vy + kC2));
      if (s < result.min_ssim) {
        result.min_ssim = s;
        result.x = x - wx + 1;
        result.y = top;
      }
    }
  }
  return result;
}

PixelDiff diff_pixels(const Image& base, const Image& next, const PixelDiffOptions& options,
                      std::vector<std::uint8_t>* mask) {
  PixelDiff d;
  if (mask != nullptr) mask->clear();
  if (base.width != next.width || base.height != next.height) {
    d.size_mismatch = true;
    return d;
  }
  const int w = base.width, h = base.height;
  d.pixels = static_cast<std::int64_t>(w) * h;
  std::vector<std::uint8_t> local;
  std::vector<std::uint8_t>& m = mask != nullptr ? *mask : local;
  m.clear();
  image::resize_for_overwrite(m, static_cast<std::size_t>(d.pixels));  // zeros
  if (d.pixels == 0) {
    d.identical = true;
    return d;
  }
  const double max_delta2 = kMaxYiqDelta * options.threshold * options.threshold;
  const auto row_bytes = 4 * static_cast<std::size_t>(w);
  double max_d2 = 0.0;
  d.identical = true;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* pa = base.at(0, y);
    const std::uint8_t* pb = next.at(0, y);
    if (std::memcmp(pa, pb, row_bytes) == 0) continue;  // most rows of a figure are unchanged
    d.identical = false;
    std::uint8_t* mrow = m.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x, pa += 4, pb += 4) {
      if (load32(pa) == load32(pb)) continue;
      const double d2 = yiq_delta2(pa, pb);
      max_d2 = std::max(max_d2, d2);
      const bool differs = options.level == PixelLevel::kExact || d2 > max_delta2;
      if (!differs) continue;
      mrow[x] = 1;
      ++d.differing;
      d.bbox.add(x, y);
    }
  }
  d.max_yiq = std::sqrt(max_d2 / kMaxYiqDelta);
  d.fraction = static_cast<double>(d.differing) / static_cast<double>(d.pixels);
  if (d.differing > 0) largest_cluster(m, w, h, d);
  if (max_d2 > 0.0 || !d.identical) {
    const SsimResult s = min_ssim(base, next, std::max(2, options.ssim_window));
    d.min_ssim = s.min_ssim;
    d.ssim_x = s.x;
    d.ssim_y = s.y;
  }
  return d;
}

image::Image diff_image(const Image& base, std::span<const std::uint8_t> mask, const Box& highlight) {
  const std::size_t n = static_cast<std::size_t>(base.width) * static_cast<std::size_t>(base.height);
  if (base.empty() || mask.size() != n) return Image(base.width, base.height);
  // Every pixel is written below: no white fill first.
  Image out;
  out.width = base.width;
  out.height = base.height;
  image::resize_for_overwrite(out.rgba, 4 * n);
  const std::uint8_t* p = base.rgba.data();
  std::uint8_t* q = out.rgba.data();
  for (std::size_t k = 0; k < n; ++k, p += 4, q += 4) {
    if (mask[k] != 0) {
      q[0] = 255;
      q[1] = 0;
      q[2] = 0;
      q[3] = 255;
      continue;
    }
    if (load32(p) == 0xFFFFFFFFU) {  // opaque white, most of a page: stays white (255 below)
      std::memset(q, 0xFF, 4);
      continue;
    }
    const auto v = static_cast<std::uint8_t>(255U - faded_darkness(p));
    q[0] = q[1] = q[2] = v;
    q[3] = 255;
  }
  if (!highlight.empty()) {
    for_each_frame_pixel(highlight, base.width, base.height, [&](int x, int y) {
      std::uint8_t* px = out.at(x, y);
      px[0] = 255;
      px[1] = 140;
      px[2] = 0;
      px[3] = 255;
    });
  }
  return out;
}

image::IndexedImage diff_image_indexed(const Image& base, std::span<const std::uint8_t> mask, const Box& highlight) {
  const std::size_t n = static_cast<std::size_t>(base.width) * static_cast<std::size_t>(base.height);
  if (base.empty() || mask.size() != n) throw InternalError("diff_image_indexed: the mask does not fit the image");
  // Indices 0-25: grey 255 - i (the faded luma is 230-255); 26: red; 27: orange.
  constexpr std::uint8_t kRed = 26, kOrange = 27;
  image::IndexedImage out;
  out.width = base.width;
  out.height = base.height;
  for (std::uint32_t i = 0; i < kRed; ++i) out.palette_rgb.push_back((255U - i) * 0x010101U);
  out.palette_rgb.push_back(0xFF0000U);
  out.palette_rgb.push_back(0xFF8C00U);
  image::resize_for_overwrite(out.index, n);  // every byte is written below
  const std::uint8_t* p = base.rgba.data();
  std::uint8_t* q = out.index.data();
  for (std::size_t k = 0; k < n; ++k, p += 4) {
    if (mask[k] != 0) {
      q[k] = kRed;
    } else if (load32(p) == 0xFFFFFFFFU) {
      q[k] = 0;
    } else {  // as diff_image: grey 255 - darkness is index darkness
      q[k] = static_cast<std::uint8_t>(faded_darkness(p));
    }
  }
  if (!highlight.empty()) {
    for_each_frame_pixel(highlight, base.width, base.height, [&](int x, int y) {
      q[static_cast<std::size_t>(y) * static_cast<std::size_t>(base.width) + static_cast<std::size_t>(x)] = kOrange;
    });
  }
  return out;
}

}  // namespace tres::compare
