# One Catch2 executable per library, mirroring the source folders.
# REGRASP_SOURCE_DIR lets tests find scenes/ and robots/.
# Per-test timeout (s), the safety net of tests/budget.h: no test's verdict depends on wall time, this
# only ends a hung one. The TIMEOUT property wins over `ctest --timeout`, so sanitized builds, which
# run several times slower, raise it here (scripts/sanitize.sh passes -DREGRASP_TEST_TIMEOUT=3000).
# 1800: the slowest case (free-fallback, 34 s idle) took 388 s and once over 600 s at load average 15
# on 2 cores (five developers' builds and suites).
set(REGRASP_TEST_TIMEOUT 1800 CACHE STRING "Timeout of each Catch2 test case under ctest (s)")

# Grasp anchor caches (planner/map/grasp_cache.h) of every test go here, never beside the scenes of
# the source tree; tests of the cache itself use their own temporary folders.
set(REGRASP_TEST_GRASP_CACHE "REGRASP_GRASP_CACHE=${PROJECT_BINARY_DIR}/test-grasp-cache")

# Catch2's main, compiled once for all test executables.
add_library(regrasp_test_main STATIC main.cpp)
target_link_libraries(regrasp_test_main PUBLIC Catch2::Catch2)

function(regrasp_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE regrasp_test_main regrasp::warnings ${T_LIBS})
  target_compile_definitions(${name} PRIVATE REGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # budget.h
  # Sanitized builds list the test cases when ctest runs (PRE_TEST), under scripts/sanitize.sh's
  # sanitizer options: listed after the build, an executable whose listing the sanitizers failed
  # (a leak report at exit) failed its build step, and its cases were missing from the suite.
  if(REGRASP_SANITIZE)
    set(_discovery DISCOVERY_MODE PRE_TEST)
  else()
    set(_discovery)
  endif()
  # -w NoTests: a ctest whose name matches no test case (a name CTest or Catch2 split) fails, exit 2,
  # instead of passing having run nothing.
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} ${_discovery} EXTRA_ARGS -w NoTests
                       PROPERTIES TIMEOUT ${REGRASP_TEST_TIMEOUT} ENVIRONMENT "${REGRASP_TEST_GRASP_CACHE}")
endfunction()

# A TEST_CASE name with ';' is split by catch_discover_tests and its pieces run nothing: refuse it.
add_test(NAME "Catch2 test case names contain no semicolon"
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)

# A google-benchmark executable (not a ctest, run by hand), if the library is installed.
find_package(benchmark QUIET)
function(regrasp_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  if(benchmark_FOUND)
    add_executable(${name} ${B_SOURCES})
    target_link_libraries(${name} PRIVATE benchmark::benchmark regrasp::warnings ${B_LIBS})
    target_compile_definitions(${name} PRIVATE REGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endfunction()

add_subdirectory(planner/core)
add_subdirectory(planner/collision)
add_subdirectory(planner/map)
add_subdirectory(planner/nlp)
add_subdirectory(planner/planners)
add_subdirectory(sim)
add_subdirectory(experiments)
# The installed tree: not in sanitized or fuzz builds, whose libraries need the sanitizer runtime at link
# time (add_link_options does not travel with the exported targets).
if(NOT REGRASP_SANITIZE AND NOT REGRASP_FUZZ)
  add_subdirectory(install)
endif()
if(REGRASP_PYTHON)
  add_subdirectory(${PROJECT_SOURCE_DIR}/python/tests ${CMAKE_CURRENT_BINARY_DIR}/python)
endif()
if(REGRASP_FUZZ)
  add_subdirectory(fuzz)
endif()
