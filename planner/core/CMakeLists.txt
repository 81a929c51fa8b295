add_library(regrasp_core
  geometry.cpp
  scene.cpp
  scene_yaml.cpp
  scene_check.cpp
  rai_g.cpp
  rai_scene.cpp
  rai_frames.cpp
  rai_agent.cpp
  rai_bodies.cpp
  rai_goals.cpp
  urdf.cpp
  mesh.cpp
  plan.cpp
)
add_library(regrasp::core ALIAS regrasp_core)
target_include_directories(regrasp_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/planner>)
target_link_libraries(regrasp_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp ${urdfdom_LIBRARIES} assimp::assimp $<BUILD_INTERFACE:regrasp::warnings>)
target_include_directories(regrasp_core PRIVATE ${urdfdom_INCLUDE_DIRS})
