// PNG round trip with metadata, error reporting, determinism of the bytes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tres/common/error.hpp"
#include "tres/image/image.hpp"

namespace fs = std::filesystem;
using tres::image::Image;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tres_test_image_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Image gradient(int w, int h, bool with_alpha) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.at(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>((x + y) * 3);
      p[3] = with_alpha ? static_cast<std::uint8_t>(255 - x) : 255;
    }
  }
  return img;
}

}  // namespace

TEST(Png, RoundTripsPixelsMetadataAndDpi) {
  const fs::path dir = temp_dir("roundtrip");
  for (const bool alpha : {false, true}) {
    const Image img = gradient(37, 21, alpha);
    const tres::image::Metadata meta = {
        {"tres_version", "0.1.0"}, {"figure", "10"}, {"caption", "θ = 63° and −5 g"}, {"Software", "tres"}};
    const fs::path file = dir / (alpha ? "rgba.png" : "rgb.png");
    tres::image::write_png(file, img, meta,
                           {.compression_level = 2, .filter = tres::image::PngFilter::kSub, .dpi = 200});
    const auto decoded = tres::image::read_png(file);
    EXPECT_TRUE(tres::image::pixels_equal(decoded.image, img)) << "alpha " << alpha;
    EXPECT_EQ(decoded.metadata, meta);
    EXPECT_DOUBLE_EQ(decoded.dpi, 200.0);
  }
  // No temporary sibling is left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 2);
}

TEST(Png, AsciiGoesToTextAndUtf8ToItxtWithoutTime) {
  const Image img = gradient(4, 4, false);
  const std::string bytes = tres::image::encode_png(img, {{"plain", "ascii"}, {"greek", "θψφ"}});
  EXPECT_NE(bytes.find("tEXtplain"), std::string::npos);
  EXPECT_NE(bytes.find("iTXtgreek"), std::string::npos);
  EXPECT_EQ(bytes.find("tIME"), std::string::npos);
  EXPECT_EQ(bytes.find("tEXtgreek"), std::string::npos);
}

TEST(Png, SameInputSameBytes) {
  const Image img = gradient(64, 48, true);
  const tres::image::Metadata meta = {{"a", "1"}, {"b", "2"}};
  EXPECT_EQ(tres::image::encode_png(img, meta), tres::image::encode_png(img, meta));
  // Settings change bytes but never pixels.
  const auto none =
      tres::image::encode_png(img, meta, {.compression_level = 3, .filter = tres::image::PngFilter::kNone});
  EXPECT_TRUE(tres::image::pixels_equal(tres::image::decode_png(none).image, img));
}

// A page is deflated in bands of about 1 MiB on several threads (png_idat.hpp): the bands must
// join into one stream that decodes to the same pixels, whatever the colour type and filter.
TEST(Png, ImagesOfManyBandsRoundTrip) {
  Image page(1100, 900);  // RGB: 2.97 MB of filtered rows, three bands; RGBA four
  std::uint32_t state = 12345;
  for (auto& byte : page.rgba) {
    state = state * 1664525U + 1013904223U;
    byte = static_cast<std::uint8_t>(state >> 24);
  }
  for (std::size_t i = 3; i < page.rgba.size(); i += 4) page.rgba[i] = 255;
  Image translucent = page;
  translucent.rgba[3] = 7;
  for (const Image* img : {&page, &translucent}) {
    for (const auto filter : {tres::image::PngFilter::kNone, tres::image::PngFilter::kSub}) {
      for (const int level : {1, 6}) {
        const std::string bytes =
            tres::image::encode_png(*img, {{"k", "v"}}, {.compression_level = level, .filter = filter});
        const auto decoded = tres::image::decode_png(bytes);
        EXPECT_TRUE(tres::image::pixels_equal(decoded.image, *img)) << "level " << level;
        EXPECT_EQ(decoded.metadata.at("k"), "v");
      }
    }
  }
  tres::image::IndexedImage indexed{.width = 1500, .height = 1500, .index = {}, .palette_rgb = {}};
  for (std::uint32_t c = 0; c < 200; ++c) indexed.palette_rgb.push_back(c * 0x010203U);
  indexed.index.resize(1500 * 1500);
  for (std::size_t i = 0; i < indexed.index.size(); ++i)
    indexed.index[i] = static_cast<std::uint8_t>((i * 7 + i / 1500) % 200);
  const auto decoded = tres::image::decode_png(tres::image::encode_png(indexed));
  ASSERT_EQ(decoded.image.width, 1500);
  for (const std::size_t i : {std::size_t{0}, std::size_t{1499}, std::size_t{700000}, std::size_t{1500 * 1500 - 1}}) {
    const std::uint32_t c = indexed.palette_rgb[indexed.index[i]];
    const std::uint8_t* p = decoded.image.rgba.data() + 4 * i;
    EXPECT_EQ(p[0], static_cast<std::uint8_t>(c >> 16)) << i;
    EXPECT_EQ(p[1], static_cast<std::uint8_t>(c >> 8)) << i;
    EXPECT_EQ(p[2], static_cast<std::uint8_t>(c)) << i;
    EXPECT_EQ(p[3], 255) << i;
  }
}

TEST(Png, MissingOrCorruptFilesNameTheFile) {
  const fs::path dir = temp_dir("errors");
  try {
    (void)tres::image::read_png(dir / "absent.png");
    FAIL() << "no exception";
  } catch (const tres::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.png"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "text.png") << "not a png at all";
  try {
    (void)tres::image::read_png(dir / "text.png");
    FAIL() << "no exception";
  } catch (const tres::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("text.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a PNG"), std::string::npos) << e.what();
  }
  // A truncated PNG: the header is fine, the data is cut.
  std::string bytes = tres::image::encode_png(gradient(50, 50, false));
  bytes.resize(bytes.size() / 2);
  std::ofstream(dir / "cut.png", std::ios::binary) << bytes;
  EXPECT_THROW((void)tres::image::read_png(dir / "cut.png"), tres::InputError);
}

TEST(Png, PixelHashDependsOnPixelsAndSize) {
  const Image a = gradient(8, 8, false);
  Image b = a;
  EXPECT_EQ(tres::image::pixel_hash(a), tres::image::pixel_hash(b));
  b.at(3, 3)[1] ^= 1;
  EXPECT_NE(tres::image::pixel_hash(a), tres::image::pixel_hash(b));
  EXPECT_FALSE(tres::image::pixels_equal(a, b));
  EXPECT_EQ(tres::image::png_library_version().substr(0, 2), "1.");
}
