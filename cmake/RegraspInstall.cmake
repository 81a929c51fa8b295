# `cmake --install build --prefix P` (issue 14) puts
#   P/include/regrasp/{core,collision,map,map/se2,nlp,planners,sim,viz}/*.h   the public headers
#   P/lib/libregrasp_*.a                                              the libraries (static, PIC)
#   P/bin/regrasp                                                     the command
#   P/share/regrasp/{robots,scenes}                                   data (scenes name ../robots/...)
#   P/lib/cmake/regrasp/regraspConfig.cmake (+ Version, Targets)      for find_package(regrasp)
# and the Python package (python/CMakeLists.txt). Included from the top-level CMakeLists.txt after
# the library folders.
include(CMakePackageConfigHelpers)

# Exported as regrasp::<name>. regrasp::planner is core + collision + map + nlp + planners.
set(_regrasp_libraries core canvas collision map se2map nlp planners planner sim viz)
foreach(name IN LISTS _regrasp_libraries)
  set_target_properties(regrasp_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(regrasp_${name} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(regrasp_${name} INTERFACE cxx_std_20)  # the headers need C++20
endforeach()
list(TRANSFORM _regrasp_libraries PREPEND regrasp_ OUTPUT_VARIABLE _regrasp_library_targets)
set_target_properties(regrasp PROPERTIES EXPORT_NAME cli)  # regrasp::cli, the `regrasp` command
install(TARGETS ${_regrasp_library_targets} regrasp EXPORT regraspTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Headers. The sources include one another relative to planner/ ("core/scene.h"), the project root
# ("sim/replay.h") and experiments/ ("viz/plan_picture.h"; "viz/canvas.h" is in planner/); installed they live in include/regrasp/ and
# say "regrasp/core/scene.h" (cmake/RegraspInstallHeaders.cmake rewrites the lines), so that only
# P/include goes on a user's include path. Globbed, so that a new header cannot be forgotten;
# core/urdf_file.h stays out: it includes urdfdom, a private dependency.
set(_regrasp_header_folders core planner/core collision planner/collision map planner/map map/se2 planner/map/se2 nlp planner/nlp
    planners planner/planners sim sim viz planner/viz viz experiments/viz)
set(_regrasp_headers "")
while(_regrasp_header_folders)
  list(POP_FRONT _regrasp_header_folders _sub _folder)
  file(GLOB _found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${_folder}/*.h)
  list(REMOVE_ITEM _found ${PROJECT_SOURCE_DIR}/planner/core/urdf_file.h)
  foreach(_h IN LISTS _found)
    list(APPEND _regrasp_headers "${_sub}|${_h}")
  endforeach()
endwhile()
install(CODE "
  set(REGRASP_HEADERS \"${_regrasp_headers}\")
  set(REGRASP_HEADER_STAGE \"${PROJECT_BINARY_DIR}/install-headers\")
  set(REGRASP_INCLUDE_DESTINATION \"${CMAKE_INSTALL_INCLUDEDIR}/regrasp\")
  include(\"${CMAKE_CURRENT_LIST_DIR}/RegraspInstallHeaders.cmake\")")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots ${PROJECT_SOURCE_DIR}/scenes DESTINATION ${REGRASP_INSTALL_DATADIR}
        PATTERN ".regrasp-cache" EXCLUDE)  # grasp anchor caches (planner/map/grasp_cache.h)

install(EXPORT regraspTargets NAMESPACE regrasp:: DESTINATION ${REGRASP_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/regraspConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/regraspConfig.cmake
                              INSTALL_DESTINATION ${REGRASP_INSTALL_CMAKEDIR}
                              PATH_VARS REGRASP_INSTALL_DATADIR CMAKE_INSTALL_BINDIR)
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/regraspConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/regraspConfig.cmake ${PROJECT_BINARY_DIR}/regraspConfigVersion.cmake
        DESTINATION ${REGRASP_INSTALL_CMAKEDIR})
