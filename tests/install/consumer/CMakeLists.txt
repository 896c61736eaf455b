# A program of one's own on an installed tres (tests/install/test_install.sh builds it against
# the moved tree): find_package(tres) and the exported libraries, nothing of the source tree.
cmake_minimum_required(VERSION 3.25)
project(tres_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tres 0.1 REQUIRED)
add_executable(tres_consumer main.cpp)
target_link_libraries(tres_consumer PRIVATE tres::sim tres::pipeline)
# Where the installed data is, for the test to hand to the program (TRES_ASSETS_DIR).
message(STATUS "tres_DATA_DIR=${tres_DATA_DIR}")
