# phasecast: real-time 4D cardiac MR ray-casting with registered ultrasound.
cmake_minimum_required(VERSION 3.20)
project(phasecast VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PHASECAST_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PHASECAST_BUILD_APP "Build the phasecast command (needs VTK, OpenCV, GLFW, ImGui)" ON)
option(PHASECAST_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
set(PHASECAST_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Real imaging data for tests (../shared/data); tests skip when absent")

if(PHASECAST_SANITIZE)
  # -O1 -g1 after the build type's flags: under the sanitizers they take half the compile time of
  # -O2 -g (CI builds everything twice), and line tables are all the reports' stack traces need.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
# The sanitizer options compiled into every executable, and test time limits for this build.
include(${CMAKE_SOURCE_DIR}/cmake/Sanitizers.cmake)

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_subdirectory(shaders)
add_subdirectory(fusion)
add_subdirectory(render)
add_subdirectory(io/output)
if(PHASECAST_BUILD_APP)
  add_subdirectory(io)
  add_subdirectory(apps/annotations)
  add_subdirectory(apps)
endif()
add_subdirectory(apps/bench)

if(PHASECAST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(PHASECAST_SANITIZE)
  phasecast_add_sanitizer_options(${CMAKE_SOURCE_DIR})
endif()
