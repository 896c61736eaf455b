# The sequence still (render/sequence.hpp, docs/render.md). Needs the renderer; a build without
# it (TRES_BUILD_RENDER=OFF) has no sequence tests.
if(TARGET tres::render)
  tres_test_dir(render_sequence LIBS tres::render tres::image tres::assets tres_test_support)
endif()
