# Needs the renderer; a build without it (TRES_BUILD_RENDER=OFF) has no animation tests.
if(TARGET tres::render)
  tres_test_dir(animation LIBS tres::render tres::image tres::assets tres_test_support)
endif()
