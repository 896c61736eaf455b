tres_test_dir(conditions LIBS tres::common ${TRES_LINK_YAML_CPP})
