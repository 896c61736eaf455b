// FXAA 3.11's quality algorithm (the 8-step search of preset 20) on an RGBA8 image. Run on
// the CPU because llvmpipe pays the shader's whole cost for every pixel: as a GL post pass it
// took longer than the 4x MSAA it replaces, while here the early exit skips most pixels.
#include "fxaa.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace tres::render {
namespace {

constexpr float kEdgeThreshold = 0.125F;      // contrast relative to the local maximum
constexpr float kEdgeThresholdMin = 0.0312F;  // and absolute (dark regions)
constexpr float kSubpix = 0.75F;              // how much sub-pixel aliasing (thin lines) is blended
constexpr int kSteps = 8;
constexpr float kStep[kSteps] = {1.0F, 1.5F, 2.0F, 2.0F, 2.0F, 2.0F, 4.0F, 8.0F};

struct View {
  const float* luma;
  const std::uint8_t* rgba;
  int w, h;
  [[nodiscard]] float at(int x, int y) const {
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    return luma[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
  }
  /// Bilinear luma at (x, y) in pixel-centre coordinates (pixel i is at i), edges clamped.
  [[nodiscard]] float bilinear(float x, float y) const {
    const float fx0 = std::floor(x), fy0 = std::floor(y);
    const float tx = x - fx0, ty = y - fy0;
    const int x0 = static_cast<int>(fx0), y0 = static_cast<int>(fy0);
    const float top = at(x0, y0) + tx * (at(x0 + 1, y0) - at(x0, y0));
    const float bottom = at(x0, y0 + 1) + tx * (at(x0 + 1, y0 + 1) - at(x0, y0 + 1));
    return top + ty * (bottom - top);
  }
  /// Bilinear RGB at (x, y), rounded to 8 bits, into out[0..2].
  void colour(float x, float y, std::uint8_t* out) const {
    const float fx0 = std::floor(x), fy0 = std::floor(y);
    const float tx = x - fx0, ty = y - fy0;
    const int x0 = static_cast<int>(fx0), y0 = static_cast<int>(fy0);
    const auto px = [&](int xi, int yi) {
      xi = std::clamp(xi, 0, w - 1);
      yi = std::clamp(yi, 0, h - 1);
      return rgba + 4 * (static_cast<std::size_t>(yi) * static_cast<std::size_t>(w) + static_cast<std::size_t>(xi));
    };
    const std::uint8_t *a = px(x0, y0), *b = px(x0 + 1, y0), *c = px(x0, y0 + 1), *d = px(x0 + 1, y0 + 1);
    for (int k = 0; k < 3; ++k) {
      const float top = a[k] + tx * (static_cast<float>(b[k]) - a[k]);
      const float bottom = c[k] + tx * (static_cast<float>(d[k]) - c[k]);
      out[k] = static_cast<std::uint8_t>(std::clamp(top + ty * (bottom - top), 0.0F, 255.0F) + 0.5F);
    }
  }
};

/// The FXAA pixel: writes the blended colour of pixel (x, y) into `out` when it is on an edge.
void fxaa_pixel(const View& v, int x, int y, std::uint8_t* out) {
  const float lM = v.at(x, y);
  float lN = v.at(x, y - 1), lS = v.at(x, y + 1);
  const float lW = v.at(x - 1, y), lE = v.at(x + 1, y);
  const float lMax = std::max({lN, lS, lW, lE, lM});
  const float lMin = std::min({lN, lS, lW, lE, lM});
  const float range = lMax - lMin;
  if (range < std::max(kEdgeThresholdMin, lMax * kEdgeThreshold)) return;
  const float lNW = v.at(x - 1, y - 1), lNE = v.at(x + 1, y - 1);
  const float lSW = v.at(x - 1, y + 1), lSE = v.at(x + 1, y + 1);
  const float lNS = lN + lS, lWE = lW + lE;
  const float lNESE = lNE + lSE, lNWNE = lNW + lNE, lNWSW = lNW + lSW, lSWSE = lSW + lSE;
  // Horizontal span: the edge runs along x (luma changes along y).
  const float edge_x = std::abs(-2.0F * lW + lNWSW) + 2.0F * std::abs(-2.0F * lM + lNS) + std::abs(-2.0F * lE + lNESE);
  const float edge_y = std::abs(-2.0F * lN + lNWNE) + 2.0F * std::abs(-2.0F * lM + lWE) + std::abs(-2.0F * lS + lSWSE);
  const bool along_x = edge_x >= edge_y;
  if (!along_x) {
    lN = lW;
    lS = lE;
  }
  const float gradient_n = lN - lM, gradient_s = lS - lM;
  const bool pair_n = std::abs(gradient_n) >= std::abs(gradient_s);
  const float gradient = std::max(std::abs(gradient_n), std::abs(gradient_s));
  const float step_sign = pair_n ? -1.0F : 1.0F;  // across the edge, toward the steeper neighbour
  const float subpix_c = std::clamp(std::abs((2.0F * (lNS + lWE) + lNWSW + lNESE) / 12.0F - lM) / range, 0.0F, 1.0F);
  const float lNN = pair_n ? lN + lM : lS + lM;
  const float gradient_scaled = 0.25F * gradient;
  const bool m_below = lM - 0.5F * lNN < 0.0F;
  // Walk along the edge on the line half a pixel across it, both ways, until luma leaves it.
  const float bx = along_x ? static_cast<float>(x) : static_cast<float>(x) + 0.5F * step_sign;
  const float by = along_x ? static_cast<float>(y) + 0.5F * step_sign : static_cast<float>(y);
  const float dx = along_x ? 1.0F : 0.0F, dy = along_x ? 0.0F : 1.0F;
  float tn = kStep[0], tp = kStep[0];
  float end_n = v.bilinear(bx - dx * tn, by - dy * tn) - 0.5F * lNN;
  float end_p = v.bilinear(bx + dx * tp, by + dy * tp) - 0.5F * lNN;
  bool done_n = std::abs(end_n) >= gradient_scaled, done_p = std::abs(end_p) >= gradient_scaled;
  for (int i = 1; i < kSteps && !(done_n && done_p); ++i) {
    if (!done_n) {
      tn += kStep[i];
      end_n = v.bilinear(bx - dx * tn, by - dy * tn) - 0.5F * lNN;
      done_n = std::abs(end_n) >= gradient_scaled;
    }
    if (!done_p) {
      tp += kStep[i];
      end_p = v.bilinear(bx + dx * tp, by + dy * tp) - 0.5F * lNN;
      done_p = std::abs(end_p) >= gradient_scaled;
    }
  }
  const bool toward_n = tn < tp;
  const bool good_span = toward_n ? (end_n < 0.0F) != m_below : (end_p < 0.0F) != m_below;
  const float pixel_offset = good_span ? 0.5F - std::min(tn, tp) / (tn + tp) : 0.0F;
  const float subpix_f = (3.0F - 2.0F * subpix_c) * subpix_c * subpix_c;
  const float offset = std::max(pixel_offset, subpix_f * subpix_f * kSubpix) * step_sign;
  v.colour(along_x ? static_cast<float>(x) : static_cast<float>(x) + offset,
           along_x ? static_cast<float>(y) + offset : static_cast<float>(y), out);
}

}  // namespace

void fxaa_in_place(image::Image& img, std::span<const std::uint8_t> keep, FxaaScratch& scratch) {
  const int w = img.width, h = img.height;
  if (w <= 0 || h <= 0) return;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  // Every pixel reads the unmodified frame: a copy to read from, the luma once per pixel.
  scratch.source.resize(4 * n);
  std::memcpy(scratch.source.data(), img.rgba.data(), 4 * n);
  scratch.luma.resize(n);
  // __restrict: a uint8_t may alias anything, which would keep both loops from vectorising.
  const std::uint8_t* __restrict src = scratch.source.data();
  float* __restrict luma = scratch.luma.data();
  for (std::size_t i = 0; i < n; ++i) {
    luma[i] = (0.299F * src[4 * i] + 0.587F * src[4 * i + 1] + 0.114F * src[4 * i + 2]) * (1.0F / 255.0F);
  }
  const View v{scratch.luma.data(), src, w, h};
  const bool masked = keep.size() == n;
  scratch.edge.resize(static_cast<std::size_t>(w));
  for (int y = 0; y < h; ++y) {
    const float* __restrict row = luma + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    const float* __restrict up = y > 0 ? row - w : row;
    const float* __restrict down = y + 1 < h ? row + w : row;
    // The contrast test of fxaa_pixel for the whole row first, without branches (vectorised):
    // most pixels (sky, ground, flat faces) stop here. The row's two end pixels always go on.
    std::uint8_t* __restrict edge = scratch.edge.data();
    for (int x = 1; x + 1 < w; ++x) {
      const float l = row[x];
      const float hi = std::max(std::max(std::max(up[x], down[x]), std::max(row[x - 1], row[x + 1])), l);
      const float lo = std::min(std::min(std::min(up[x], down[x]), std::min(row[x - 1], row[x + 1])), l);
      edge[x] = hi - lo >= std::max(kEdgeThresholdMin, hi * kEdgeThreshold) ? 1 : 0;
    }
    edge[0] = edge[w - 1] = 1;
    for (int x = 0; x < w; ++x) {
      // Eight flags at a time: most words of a row are all zero.
      if ((x & 7) == 0 && x + 8 <= w) {
        std::uint64_t word = 0;
        std::memcpy(&word, edge + x, sizeof(word));
        if (word == 0) {
          x += 7;
          continue;
        }
      }
      if (edge[x] == 0) continue;
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      if (masked && keep[i] != 0) continue;
      fxaa_pixel(v, x, y, img.rgba.data() + 4 * i);
    }
  }
}

}  // namespace tres::render
