#pragma once
// FXAA on the CPU: the animation's cheap antialiasing (renderer.hpp, Antialias::kFxaa).
// Private to tres::render (src/).
#include <cstdint>
#include <span>
#include <vector>

#include "tres/image/image.hpp"

namespace tres::render {

/// Reusable buffers of the pass, kept from frame to frame (no fresh pages per frame).
struct FxaaScratch {
  std::vector<float> luma;
  std::vector<std::uint8_t> source;
  std::vector<std::uint8_t> edge;  ///< one row: 1 where the contrast test passes
};

/// Smooths the edges of `img` in place with FXAA 3.11's quality algorithm (T. Lottes, NVIDIA,
/// 2011): find the pixels whose luma differs from a neighbour's by more than a threshold,
/// decide whether the edge through each runs along x or y, walk along it both ways to its
/// ends, and replace the pixel by the bilinear blend at an offset across the edge that grows
/// toward the nearer end. Pixels below the threshold (sky, ground, flat faces: most of a
/// frame) keep their exact colour; so does every pixel whose `keep` byte is non-zero (the
/// HUD's glyphs, whose coverage is FreeType's). `keep` is empty or one byte per pixel.
/// Deterministic: one thread, the same float operations in the same order.
void fxaa_in_place(image::Image& img, std::span<const std::uint8_t> keep, FxaaScratch& scratch);

}  // namespace tres::render
