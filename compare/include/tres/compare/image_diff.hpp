#pragma once
// Pixel comparison of two decoded images, at two levels:
//  - exact: any pixel whose RGBA bytes differ is a change (both PNGs carry the same stack
//    fingerprint, so the renderer is deterministic and one pixel is one change);
//  - perceptual: a pixel differs when pixelmatch's YIQ colour distance exceeds `threshold`
//    (0.1 by default, on pixelmatch's scale where 1 is black against white), with no
//    anti-aliasing exclusion (docs/rendering-stack.md: it hides most pixels of a thin curve that moved).
// Both levels also give the largest 8-connected cluster of differing pixels and the minimum
// SSIM over sliding windows on luma, which a white page does not dilute (docs/rendering-stack.md).
//
// Conventions: pixels are (x, y) with y down, boxes are inclusive; alpha is composited over
// white before any colour metric (as pixelmatch does).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tres/image/image.hpp"

namespace tres::compare {

/// An inclusive pixel rectangle; empty until the first add().
struct Box {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  [[nodiscard]] bool empty() const noexcept { return x1 < x0 || y1 < y0; }
  void add(int x, int y) noexcept;
};

enum class PixelLevel { kExact, kPerceptual };

struct PixelDiffOptions {
  PixelLevel level = PixelLevel::kExact;
  double threshold = 0.1;  ///< perceptual: yiq_distance() above which a pixel differs, 0-1
  int ssim_window = 8;     ///< side of the square SSIM window, pixels (>= 2)
};

struct PixelDiff {
  bool size_mismatch = false;        ///< then nothing else is computed
  bool identical = false;            ///< same size and every RGBA byte equal
  std::int64_t pixels = 0;           ///< width x height of the base
  std::int64_t differing = 0;        ///< pixels that differ at the chosen level
  double fraction = 0.0;             ///< differing / pixels
  Box bbox;                          ///< of all differing pixels
  std::int64_t largest_cluster = 0;  ///< pixels in the largest 8-connected cluster
  Box cluster_bbox;                  ///< its bounding box
  double max_yiq = 0.0;              ///< largest YIQ distance of any pixel, 0-1
  double min_ssim = 1.0;             ///< minimum SSIM over all windows (1: identical luma)
  int ssim_x = 0, ssim_y = 0;        ///< top-left corner of that window
};

/// pixelmatch's YIQ colour difference of two RGBA pixels, scaled to 0-1 as pixelmatch's
/// threshold is: sqrt(delta / 35215), 35215 being the largest delta of any colour pair. Black
/// against white is 0.966; the default threshold 0.1 is about 26 grey levels of pure luma.
[[nodiscard]] double yiq_distance(const std::uint8_t* rgba_a, const std::uint8_t* rgba_b) noexcept;

/// Compares `base` with `next`. `mask`, when given, receives one byte per pixel, nonzero where
/// the pixel differs (left empty on a size mismatch).
[[nodiscard]] PixelDiff diff_pixels(const image::Image& base, const image::Image& next,
                                    const PixelDiffOptions& options = {}, std::vector<std::uint8_t>* mask = nullptr);

struct SsimResult {
  double min_ssim = 1.0;
  int x = 0, y = 0;  ///< top-left corner of the worst window
};
/// Minimum SSIM over every `window` x `window` window (stride 1) on luma (BT.601 weights,
/// alpha over white), with the usual constants C1 = (0.01 L)^2, C2 = (0.03 L)^2, L = 255.
/// Windows with identical luma are 1 without evaluation; sums run in integers over a sliding
/// box, so the cost is a few additions per pixel. Images smaller than the window are one window.
/// Both images must have the same size.
[[nodiscard]] SsimResult min_ssim(const image::Image& a, const image::Image& b, int window = 8);

/// The diff picture: the base faded to a light grey, differing pixels red (nonzero in `mask`),
/// and the largest cluster's box outlined in orange.
[[nodiscard]] image::Image diff_image(const image::Image& base, std::span<const std::uint8_t> mask,
                                      const Box& highlight = {});
/// The same picture as palette indices: its few colours (26 greys, red, orange) fit a palette,
/// so its PNG deflates one byte per pixel instead of three. Expanded through its palette it is
/// diff_image()'s pixels exactly (tested). `mask` must hold one byte per pixel of `base`.
[[nodiscard]] image::IndexedImage diff_image_indexed(const image::Image& base, std::span<const std::uint8_t> mask,
                                                     const Box& highlight = {});

}  // namespace tres::compare
