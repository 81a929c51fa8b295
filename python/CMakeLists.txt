# The Python package `regrasp` (pybind11): python/regrasp/ (pure Python) + the extension _regrasp.
# Build tree: PYTHONPATH=build/python. Installed: P/${REGRASP_PYTHON_INSTALL_DIR}/regrasp.
# Python and pybind11 are found in the top-level CMakeLists.txt (the tests use Python_EXECUTABLE too).
# Standalone (`cmake -S python -DCMAKE_PREFIX_PATH=P`, as `pip install .` does with REGRASP_PREFIX=P):
# only the extension, against the regrasp installed in P.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(regrasp_python LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  include(GNUInstallDirs)
  find_package(regrasp 0.2 CONFIG REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  if(NOT DEFINED Python_EXECUTABLE AND DEFINED Python3_EXECUTABLE)
    set(Python_EXECUTABLE ${Python3_EXECUTABLE})
  endif()
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG REQUIRED)
  add_library(regrasp_warnings INTERFACE)
  add_library(regrasp::warnings ALIAS regrasp_warnings)
  # The sources include "core/scene.h"; installed, that is P/include/regrasp/core/scene.h.
  get_target_property(_regrasp_includes regrasp::core INTERFACE_INCLUDE_DIRECTORIES)
  list(TRANSFORM _regrasp_includes APPEND /regrasp)
  set(PROJECT_VERSION ${regrasp_VERSION})
  get_filename_component(PROJECT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
  set(REGRASP_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/regrasp)
endif()

# Relative to the prefix; Debian's python3 reads /usr/local/lib/python3.X/dist-packages.
set(REGRASP_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "Where `cmake --install` puts the Python package `regrasp`, relative to the prefix")
set(REGRASP_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python)

pybind11_add_module(regrasp_python NO_EXTRAS  # NO_EXTRAS: no LTO (slow links on 2 cores)
  src/module.cpp
  src/convert.cpp
  src/arrays.cpp
  src/run.cpp
  src/bind_scene.cpp
  src/bind_map.cpp
  src/bind_plan.cpp
)
target_link_libraries(regrasp_python PRIVATE regrasp::planner regrasp::sim regrasp::viz nlohmann_json::nlohmann_json
  $<BUILD_INTERFACE:regrasp::warnings>)
if(_regrasp_includes)
  target_include_directories(regrasp_python PRIVATE ${_regrasp_includes})
endif()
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
