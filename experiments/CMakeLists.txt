# Pictures (cairo).
add_library(regrasp_viz
  viz/canvas.cpp
)
add_library(regrasp::viz ALIAS regrasp_viz)
target_include_directories(regrasp_viz PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(regrasp_viz PUBLIC regrasp::core PkgConfig::CAIRO PRIVATE regrasp::warnings)

# The `regrasp` command.
add_executable(regrasp
  cli/main.cpp
  cli/cmd_info.cpp
)
target_include_directories(regrasp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(regrasp PRIVATE regrasp::viz regrasp::core CLI11::CLI11 regrasp::warnings)
