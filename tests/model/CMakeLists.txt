tres_test_dir(model LIBS tres::model tres::sim)
