# Unit tests of the clearance judgement (judge/src/clearance*.cpp) against the aircraft model.
tres_test_dir(judge_clearance LIBS tres::judge tres::assets tres_test_support)
