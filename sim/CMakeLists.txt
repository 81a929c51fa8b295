# Physics replay of plans (Bullet, double precision).
add_library(regrasp_sim
  urdf_agent.cpp
  physics_world.cpp
  replay.cpp
  verdict_io.cpp
  frames.cpp
)
add_library(regrasp::sim ALIAS regrasp_sim)
# Users include "sim/replay.h".
target_include_directories(regrasp_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(regrasp_sim PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(regrasp_sim
  PUBLIC regrasp::core PkgConfig::BULLET
  PRIVATE regrasp::canvas ${urdfdom_LIBRARIES} $<BUILD_INTERFACE:regrasp::warnings>)
