# Pictures (cairo).
add_library(regrasp_viz
  viz/plan_picture.cpp
  viz/map_pictures.cpp
  viz/se2_picture.cpp
)
add_library(regrasp::viz ALIAS regrasp_viz)
target_include_directories(regrasp_viz PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(regrasp_viz PUBLIC regrasp::canvas regrasp::core regrasp::map regrasp::se2map PRIVATE $<BUILD_INTERFACE:regrasp::warnings>)

# Experiments (helper "bench"): maze sets, benchmark runner, tables and plots.
include(bench/sources.cmake)

# The viewer page (`regrasp view`, `regrasp plan --view`): its data, the page writer, and the
# templates of experiments/view/assets/ embedded at build time (view/embed.cmake).
set(_view_assets ${CMAKE_CURRENT_SOURCE_DIR}/view/assets/view.html ${CMAKE_CURRENT_SOURCE_DIR}/view/assets/view.css
    ${CMAKE_CURRENT_SOURCE_DIR}/view/assets/view.js)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DHTML=${CMAKE_CURRENT_SOURCE_DIR}/view/assets/view.html
          -DCSS=${CMAKE_CURRENT_SOURCE_DIR}/view/assets/view.css -DJS=${CMAKE_CURRENT_SOURCE_DIR}/view/assets/view.js
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/view/embed.cmake
  DEPENDS ${_view_assets} ${CMAKE_CURRENT_SOURCE_DIR}/view/embed.cmake
  COMMENT "Embedding the viewer's templates" VERBATIM)
add_library(regrasp_view
  view/view_data.cpp
  view/view_page.cpp
  view/views.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp
)
add_library(regrasp::view ALIAS regrasp_view)
target_include_directories(regrasp_view PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
find_package(ZLIB REQUIRED)  # the page's large arrays are deflated (the browser inflates them)
target_link_libraries(regrasp_view PUBLIC regrasp::planners regrasp::sim nlohmann_json::nlohmann_json
  PRIVATE regrasp::bench ZLIB::ZLIB $<BUILD_INTERFACE:regrasp::warnings>)

# The `regrasp` command.
add_executable(regrasp
  cli/main.cpp
  cli/cmd_info.cpp
  cli/cmd_plan.cpp
  cli/watchdog.cpp
  cli/cmd_replay.cpp
  cli/cmd_map.cpp
  cli/cmd_view.cpp
  ${REGRASP_BENCH_CLI_SOURCES}
)
target_include_directories(regrasp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
# regrasp_build_info.h: the version and the source tree's commit (`regrasp --version`, bench.json),
# refreshed at every build.
set(_regrasp_build_info ${CMAKE_CURRENT_BINARY_DIR}/generated/regrasp_build_info.h)
add_custom_target(regrasp_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${_regrasp_build_info} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${_regrasp_build_info} VERBATIM)
add_dependencies(regrasp regrasp_build_info)
target_link_libraries(regrasp PRIVATE regrasp::view regrasp::bench regrasp::planners regrasp::sim regrasp::viz regrasp::se2map regrasp::core CLI11::CLI11 regrasp::warnings)
# `build/regrasp`: the command sits at the top of the build folder, as the README and scripts use it.
set_target_properties(regrasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
