# tres::image: an RGBA8 image type and PNG reading/writing with text metadata (libpng).
# Shared by the renderer (writes sheets and frames) and the image-comparison tool (reads them).
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
add_library(tres_image src/png.cpp src/png_idat.cpp)
add_library(tres::image ALIAS tres_image)
target_include_directories(tres_image PUBLIC include)
target_link_libraries(tres_image PUBLIC tres::common PRIVATE PNG::PNG ZLIB::ZLIB tres::fmt tres_warnings)
