# The launch-instant figure (render/launch_plot.hpp, docs/render.md). Needs the renderer; a build
# without it (TRES_BUILD_RENDER=OFF) has no launch figure tests.
if(TARGET tres::render)
  tres_test_dir(render_launch LIBS tres::render tres::image)
endif()
