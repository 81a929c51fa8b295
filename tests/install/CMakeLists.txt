# The installed tree (issue 14): install into a temporary prefix (fixture), then
#  - install_headers: compile every installed header from there (find_package(regrasp));
#  - example_cpp: configure, build and run examples/cpp against it (exit 0 iff the plan validated);
#  - install_python: import the installed Python package and plan + replay with it;
#  - install_pip_venv: `pip install .` into a fresh venv (the extension built against the installed tree),
#    then the Python quickstart there.
set(prefix ${PROJECT_BINARY_DIR}/test-install)
add_test(NAME install_tree
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_tree.cmake)
set_tests_properties(install_tree PROPERTIES FIXTURES_SETUP regrasp_installed TIMEOUT 120)

set(build_options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND build_options -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
add_test(NAME install_headers
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/headers
                 ${PROJECT_BINARY_DIR}/test-install-headers --build-generator ${CMAKE_GENERATOR}
                 --build-options ${build_options} -DREGRASP_PREFIX=${prefix})
add_test(NAME example_cpp
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${PROJECT_SOURCE_DIR}/examples/cpp
                 ${PROJECT_BINARY_DIR}/test-example-cpp --build-generator ${CMAKE_GENERATOR}
                 --build-options ${build_options} --test-command regrasp_example)
set_tests_properties(install_headers example_cpp PROPERTIES FIXTURES_REQUIRED regrasp_installed TIMEOUT 300
                     ENVIRONMENT "${REGRASP_TEST_GRASP_CACHE}")

if(REGRASP_PYTHON)
  add_test(NAME install_python
           COMMAND ${Python_EXECUTABLE} -I ${CMAKE_CURRENT_SOURCE_DIR}/installed_python.py ${prefix}
                   ${prefix}/${REGRASP_PYTHON_INSTALL_DIR})
  set_tests_properties(install_python PROPERTIES FIXTURES_REQUIRED regrasp_installed TIMEOUT 120
                       ENVIRONMENT "${REGRASP_TEST_GRASP_CACHE}")
  add_test(NAME install_pip_venv
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pip_venv.py ${PROJECT_SOURCE_DIR} ${prefix}
                   ${PROJECT_BINARY_DIR}/test-pip-venv)
  set_tests_properties(install_pip_venv PROPERTIES FIXTURES_REQUIRED regrasp_installed TIMEOUT 1200
                       ENVIRONMENT "${REGRASP_TEST_GRASP_CACHE}")
endif()
