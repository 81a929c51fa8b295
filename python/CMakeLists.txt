# The Python package `regrasp` (pybind11): python/regrasp/ (pure Python) + the extension _regrasp.
# Build tree: PYTHONPATH=build/python. Installed: P/${REGRASP_PYTHON_INSTALL_DIR}/regrasp.
# Python and pybind11 are found in the top-level CMakeLists.txt (the tests use Python_EXECUTABLE too).

# Relative to the prefix; Debian's python3 reads /usr/local/lib/python3.X/dist-packages.
set(REGRASP_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "Where `cmake --install` puts the Python package `regrasp`, relative to the prefix")
set(REGRASP_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python)

pybind11_add_module(regrasp_python NO_EXTRAS  # NO_EXTRAS: no LTO (slow links on 2 cores)
  src/module.cpp
  src/convert.cpp
  src/run.cpp
  src/bind_scene.cpp
  src/bind_map.cpp
  src/bind_plan.cpp
)
target_link_libraries(regrasp_python PRIVATE regrasp::planner regrasp::sim regrasp::viz nlohmann_json::nlohmann_json
  $<BUILD_INTERFACE:regrasp::warnings>)
# data_dir(): share/regrasp relative to the installed package (both paths are relative to the prefix).
file(RELATIVE_PATH _data_from_package /P/${REGRASP_PYTHON_INSTALL_DIR}/regrasp /P/${REGRASP_INSTALL_DATADIR})
target_compile_definitions(regrasp_python PRIVATE REGRASP_VERSION="${PROJECT_VERSION}"
  REGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" REGRASP_DATA_FROM_PACKAGE="${_data_from_package}")
set_target_properties(regrasp_python PROPERTIES
  OUTPUT_NAME _regrasp
  LIBRARY_OUTPUT_DIRECTORY ${REGRASP_PYTHON_BUILD_DIR}/regrasp)

# The pure-Python part, copied next to the extension (again whenever it changes).
set(_py_sources __init__.py)
foreach(f IN LISTS _py_sources)
  configure_file(regrasp/${f} ${REGRASP_PYTHON_BUILD_DIR}/regrasp/${f} COPYONLY)
endforeach()

install(TARGETS regrasp_python LIBRARY DESTINATION ${REGRASP_PYTHON_INSTALL_DIR}/regrasp)
list(TRANSFORM _py_sources PREPEND regrasp/)
install(FILES ${_py_sources} DESTINATION ${REGRASP_PYTHON_INSTALL_DIR}/regrasp)
