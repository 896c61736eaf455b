#pragma once
// Synthetic figures for the comparison tests: a white page with a frame, grid lines, an
// antialiased curve (coverage from the distance to the curve, like the renderer's segments)
// and a label drawn with a 5x7 block font at 2x, so each known difference can be made alone.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "tres/image/image.hpp"

namespace tres::test {

struct FigureSpec {
  int width = 400, height = 300;
  double curve_shift_px = 0.0;                          ///< vertical shift of the curve
  std::array<std::uint8_t, 3> curve_rgb{31, 119, 180};  ///< matplotlib's blue
  std::string label = "T 0.59 S";                       ///< digits, 'T', 'S', '.', ' '
};

inline void blend(image::Image& img, int x, int y, std::array<std::uint8_t, 3> rgb, double coverage) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height || coverage <= 0.0) return;
  std::uint8_t* p = img.at(x, y);
  const double c = std::min(1.0, coverage);
  for (int k = 0; k < 3; ++k)
    p[k] = static_cast<std::uint8_t>(std::lround(p[k] + (rgb[static_cast<std::size_t>(k)] - p[k]) * c));
}

/// 5x7 bitmaps, one row per byte, bit 4 = leftmost.
inline std::array<std::uint8_t, 7> glyph(char c) {
  switch (c) {
    case '0':
      return {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E};
    case '1':
      return {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E};
    case '5':
      return {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E};
    case '6':
      return {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E};
    case '7':
      return {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08};
    case '9':
      return {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C};
    case 'T':
      return {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04};
    case 'S':
      return {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E};
    case '.':
      return {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C};
    default:
      return {};
  }
}

inline image::Image make_figure(const FigureSpec& s = {}) {
  image::Image img(s.width, s.height);
  const std::array<std::uint8_t, 3> black{0, 0, 0}, grid{220, 220, 220}, text{40, 40, 40};
  const int x0 = 40, x1 = s.width - 20, y0 = 40, y1 = s.height - 40;
  for (int x = x0; x <= x1; x += 40)
    for (int y = y0; y <= y1; ++y) blend(img, x, y, grid, 1.0);
  for (int y = y0; y <= y1; y += 40)
    for (int x = x0; x <= x1; ++x) blend(img, x, y, grid, 1.0);
  for (int x = x0; x <= x1; ++x) {
    blend(img, x, y0, black, 1.0);
    blend(img, x, y1, black, 1.0);
  }
  for (int y = y0; y <= y1; ++y) {
    blend(img, x0, y, black, 1.0);
    blend(img, x1, y, black, 1.0);
  }
  // The curve y(x) = mid + A sin(x / 30), 1.5 px wide, coverage = clamp(0.75 + 0.5 - distance).
  const double mid = 0.5 * (y0 + y1) + s.curve_shift_px;
  for (int x = x0 + 1; x < x1; ++x) {
    const double yc = mid + 60.0 * std::sin(x / 30.0);
    const double slope = 2.0 * std::cos(x / 30.0);
    const double norm = std::sqrt(1.0 + slope * slope);
    for (int y = static_cast<int>(yc) - 6; y <= static_cast<int>(yc) + 6; ++y) {
      const double dist = std::abs(y + 0.5 - yc) / norm;
      blend(img, x, y, s.curve_rgb, 0.75 + 0.5 - dist);
    }
  }
  // The label at 2x: 12 px per character.
  int lx = x0 + 10;
  for (const char c : s.label) {
    const auto g = glyph(c);
    for (int r = 0; r < 7; ++r)
      for (int b = 0; b < 5; ++b)
        if ((g[static_cast<std::size_t>(r)] >> (4 - b)) & 1)
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) blend(img, lx + 2 * b + dx, 12 + 2 * r + dy, text, 1.0);
    lx += 12;
  }
  return img;
}

}  // namespace tres::test
