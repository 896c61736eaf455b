tres_test_dir(common LIBS tres::common)
