# Core tests: scene loading (YAML, rai .g, URDF, meshes, movables) and bad-input messages.
# test_geometry.cpp and test_plan.cpp belong to other parts of the core and join the same executable
# when present.
set(core_tests test_scene.cpp test_scene_errors.cpp test_urdf.cpp test_mesh.cpp test_rai_g.cpp
    test_movables.cpp test_goals.cpp test_yaw.cpp test_rai_yaw.cpp)
foreach(optional test_geometry.cpp test_plan.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${optional})
    list(APPEND core_tests ${optional})
  endif()
endforeach()
regrasp_add_test(test_core SOURCES ${core_tests} LIBS regrasp::core nlohmann_json::nlohmann_json)
