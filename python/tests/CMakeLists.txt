# pytest from CTest (python/tests), one CTest test per file, against the module in build/python and
# the `regrasp` command of this build.
set(_env PYTHONPATH=${PROJECT_BINARY_DIR}/python REGRASP_BIN=$<TARGET_FILE:regrasp> PYTHONDONTWRITEBYTECODE=1
    ${REGRASP_TEST_GRASP_CACHE})
# Skipped (exit 77, with the reason) where that interpreter has no pytest (run_pytest.py).
foreach(name scene map plan threads readme arrays)
  add_test(NAME python_${name}
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 300 SKIP_RETURN_CODE 77
                       WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
