cmake_minimum_required(VERSION 3.25)
project(regrasp VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Regrasp maps for sequential manipulation planning, with physics validation")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(REGRASP_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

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

# Per-target warnings: link regrasp::warnings privately.
add_library(regrasp_warnings INTERFACE)
add_library(regrasp::warnings ALIAS regrasp_warnings)
target_compile_options(regrasp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(REGRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(experiments)

if(PROJECT_IS_TOP_LEVEL)
  include(CTest)
  if(BUILD_TESTING)
    find_package(Catch2 2 REQUIRED)
    include(Catch)
    add_subdirectory(tests)
  endif()
endif()
