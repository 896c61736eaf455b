tres_test_dir(common LIBS tres::common tres::yaml tres::fmt)
