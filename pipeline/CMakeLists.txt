# tres::pipeline: run and judge one scenario (simulate, judge, the summary's outcome), shared by
# tres run, the report and the sweeps. Depends on the model, the judgement and the assets only.
add_library(tres_pipeline src/run_and_judge.cpp)
add_library(tres::pipeline ALIAS tres_pipeline)
target_include_directories(tres_pipeline PUBLIC include)
target_link_libraries(tres_pipeline PUBLIC tres::common tres::sim tres::judge nlohmann_json::nlohmann_json
                                    PRIVATE tres::assets tres_warnings tres::fmt)
