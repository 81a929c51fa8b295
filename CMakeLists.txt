cmake_minimum_required(VERSION 3.25)
project(regrasp VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Regrasp maps for sequential manipulation planning, with physics validation")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(REGRASP_SANITIZE "Build with AddressSanitizer and UBSan (scripts/sanitize.sh)" OFF)
option(REGRASP_FUZZ "Build the libFuzzer targets under tests/fuzz (clang only; scripts/fuzz.sh)" OFF)
# The Python module (python/): off by default in sanitized and fuzz builds, whose extension would need
# the sanitizer runtime preloaded into python3.
if(REGRASP_SANITIZE OR REGRASP_FUZZ)
  set(_regrasp_python_default OFF)
else()
  set(_regrasp_python_default ON)
endif()
option(REGRASP_PYTHON "Build the Python module `regrasp` (pybind11) and its tests" ${_regrasp_python_default})

include(GNUInstallDirs)
set(REGRASP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/regrasp)
set(REGRASP_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/regrasp)  # robots/ and scenes/
# The static libraries also go into the Python module and into users' shared libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Dependencies: Debian 12 packages only (see README).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
if(REGRASP_PYTHON)
  # The Python 3 that CMake finds (FindPython: the first python3 on PATH, e.g. a venv's or pyenv's), or
  # the one given with -DPython_EXECUTABLE=... (or -DPython3_EXECUTABLE=...). scripts/build.sh passes
  # Debian's /usr/bin/python3, for which scripts/deps.sh installs NumPy and pytest.
  if(NOT DEFINED Python_EXECUTABLE AND DEFINED Python3_EXECUTABLE)
    set(Python_EXECUTABLE ${Python3_EXECUTABLE})
  endif()
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  message(STATUS "regrasp: the Python module is built for ${Python_EXECUTABLE} (Python ${Python_VERSION})")
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()

# Per-target warnings: link regrasp::warnings privately.
add_library(regrasp_warnings INTERFACE)
add_library(regrasp::warnings ALIAS regrasp_warnings)
target_compile_options(regrasp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# float-cast-overflow is not part of -fsanitize=undefined (out-of-range double -> int casts).
set(REGRASP_SANITIZERS address,undefined,float-cast-overflow)
if(REGRASP_SANITIZE OR REGRASP_FUZZ)
  add_compile_options(-fsanitize=${REGRASP_SANITIZERS} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${REGRASP_SANITIZERS})
endif()
if(REGRASP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "REGRASP_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(experiments)
if(REGRASP_PYTHON)
  add_subdirectory(python)
endif()
# `cmake --install`: headers, libraries, the command, robots and scenes, regraspConfig.cmake.
include(cmake/RegraspInstall.cmake)

if(PROJECT_IS_TOP_LEVEL)
  include(CTest)
  if(BUILD_TESTING)
    find_package(Catch2 2 REQUIRED)
    include(Catch)
    add_subdirectory(tests)
  endif()
endif()
