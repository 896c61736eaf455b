tres_test_dir(sim LIBS tres::sim ${TRES_LINK_YAML_CPP})
