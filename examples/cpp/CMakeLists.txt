# A program using the installed regrasp library:
#   cmake --install build --prefix P
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=P && cmake --build build-example
#   build-example/regrasp_example [SCENE]
cmake_minimum_required(VERSION 3.25)
project(regrasp_example LANGUAGES CXX)

find_package(regrasp 0.2 REQUIRED)

add_executable(regrasp_example main.cpp)
target_link_libraries(regrasp_example PRIVATE regrasp::planner regrasp::sim)
# The installed scenes (P/share/regrasp/scenes), for the default scene.
target_compile_definitions(regrasp_example PRIVATE REGRASP_DATA_DIR="${regrasp_DATA_DIR}")
