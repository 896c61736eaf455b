#pragma once
// How the 3-D pass's edges are smoothed; its own header so that animation.hpp can name it
// without pulling in the GL headers behind renderer.hpp.
namespace tres::render {

enum class Antialias {
  kMsaa,  ///< `samples` per pixel (1: none): the stills' and sheets' way
  kFxaa,  ///< one sample per pixel, then a post pass that blends across the edges it finds
          ///< (FXAA 3.11's quality algorithm, on the CPU, text left as drawn): far
          ///< cheaper than 4x MSAA on llvmpipe
};

}  // namespace tres::render
