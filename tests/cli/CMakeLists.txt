tres_test_dir(cli LIBS tres::common nlohmann_json::nlohmann_json)
# What the start-up test may expect of the executable's link (cmake/TresStaticDeps.cmake).
if(TRES_STATIC_DEPS AND NOT TRES_SANITIZE)
  target_compile_definitions(tres_test_cli PRIVATE TRES_TEST_STATIC_RUNTIME=1)
  if(NOT TRES_LINK_YAML_CPP STREQUAL "yaml-cpp")
    target_compile_definitions(tres_test_cli PRIVATE TRES_TEST_STATIC_YAML_CPP=1)
  endif()
endif()
