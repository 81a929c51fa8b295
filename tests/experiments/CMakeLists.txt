# Command-line tests: run the built `regrasp` binary and check exit codes, stderr and outputs.
regrasp_add_test(test_cli SOURCES test_cli.cpp LIBS regrasp::core)
target_compile_definitions(test_cli PRIVATE REGRASP_BIN="$<TARGET_FILE:regrasp>")
add_dependencies(test_cli regrasp)
# Maze sets, benchmark runner and tables (helper "bench").
include(bench_tests.cmake)
# The command's hard time limit (a forked child per case).
regrasp_add_test(test_watchdog SOURCES test_watchdog.cpp ${PROJECT_SOURCE_DIR}/experiments/cli/watchdog.cpp LIBS Threads::Threads)
target_include_directories(test_watchdog PRIVATE ${PROJECT_SOURCE_DIR}/experiments)
# The viewer (experiments/view): its data and page (Catch2), and the page in headless Chromium
# (view_browser.py with Debian's chromium, chromium-driver and python3-selenium; SKIP, exit 77, where
# one is missing). view_pages writes the pages with this build's `regrasp`, the others open them.
regrasp_add_test(test_view SOURCES test_view.cpp LIBS regrasp::view)
find_program(REGRASP_BROWSER_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH
             DOC "Python with selenium for the browser tests (Debian's python3-selenium is for /usr/bin/python3)")
if(NOT REGRASP_BROWSER_PYTHON)
  find_package(Python3 COMPONENTS Interpreter)
  set(REGRASP_BROWSER_PYTHON ${Python3_EXECUTABLE})
endif()
set(_view_browser ${REGRASP_BROWSER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/view_browser.py --regrasp $<TARGET_FILE:regrasp>
    --source ${PROJECT_SOURCE_DIR} --pages ${CMAKE_CURRENT_BINARY_DIR}/view-pages)
add_test(NAME view_pages COMMAND ${_view_browser} make)
set_tests_properties(view_pages PROPERTIES FIXTURES_SETUP view_pages TIMEOUT 600
                     ENVIRONMENT "${REGRASP_TEST_GRASP_CACHE}")
foreach(check load slider layers failures bench turning)
  add_test(NAME view_browser_${check} COMMAND ${_view_browser} ${check})
  set_tests_properties(view_browser_${check} PROPERTIES FIXTURES_REQUIRED view_pages SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
# The plan and map pictures (experiments/viz).
regrasp_add_test(test_viz SOURCES viz/test_plan_picture.cpp LIBS regrasp::viz)
