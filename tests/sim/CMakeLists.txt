tres_test_dir(sim LIBS tres::sim yaml-cpp)
