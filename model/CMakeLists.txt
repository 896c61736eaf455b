# tres::model: the conventions that sim, judge and render share (docs/model.md §1, §2, §8, §9):
# frames and R_EA from the angles, the body points and the sizes they are built from, g, and the
# history schema. Eigen and the standard library only, so that every other module can use it
# without pulling in the simulation.
add_library(tres_model src/frames.cpp src/history_schema.cpp)
add_library(tres::model ALIAS tres_model)
target_include_directories(tres_model PUBLIC include)
target_link_libraries(tres_model PUBLIC Eigen3::Eigen PRIVATE tres_warnings)
