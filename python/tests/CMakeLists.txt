# pytest from CTest (python/tests), one CTest test per file, against the module in build/python and
# the `regrasp` command of this build.
set(_env PYTHONPATH=${PROJECT_BINARY_DIR}/python REGRASP_BIN=$<TARGET_FILE:regrasp> PYTHONDONTWRITEBYTECODE=1
    ${REGRASP_TEST_GRASP_CACHE})
foreach(name scene map plan threads readme)
  add_test(NAME python_${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 300
                       WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
