add_library(regrasp_collision
  collision_world.cpp
  pieces.cpp
  esdf.cpp
)
add_library(regrasp::collision ALIAS regrasp_collision)
target_link_libraries(regrasp_collision
  PUBLIC regrasp::core PkgConfig::BULLET Threads::Threads
  PRIVATE $<BUILD_INTERFACE:regrasp::warnings>)
