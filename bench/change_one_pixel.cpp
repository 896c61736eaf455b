// bench_change_one_pixel IN.png OUT.png [X Y]: writes IN with one pixel's colour inverted (the
// page's centre by default) and the same metadata, for bench/commands.sh's `tres compare` case.
#include <cstdio>
#include <exception>
#include <string>

#include "tres/image/image.hpp"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 5) {
    std::fprintf(stderr, "usage: bench_change_one_pixel IN.png OUT.png [X Y]\n");
    return 2;
  }
  try {
    auto png = tres::image::read_png(argv[1]);
    const int x = argc == 5 ? std::stoi(argv[3]) : png.image.width / 2;
    const int y = argc == 5 ? std::stoi(argv[4]) : png.image.height / 2;
    std::uint8_t* p = png.image.at(x, y);
    for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(255 - p[c]);
    tres::image::write_png(argv[2], png.image, png.metadata, {.dpi = png.dpi});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_change_one_pixel: %s\n", e.what());
    return 1;
  }
  return 0;
}
