cmake_minimum_required(VERSION 3.25)
project(testbed VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TESTBED_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TESTBED_WERROR "Treat compiler warnings as errors" OFF)
option(TESTBED_BUILD_TESTS "Build the GoogleTest suite" ON)

# Floating point is pinned: no contraction into FMA (results would differ between
# machines with and without FMA), never -ffast-math.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(TESTBED_WERROR)
  add_compile_options(-Werror)
endif()
if(TESTBED_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode>=0.16)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED CONFIG)
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

include(cmake/version_info.cmake)

add_subdirectory(src/core)
add_subdirectory(sims)
add_subdirectory(evolve)
add_subdirectory(render)
add_subdirectory(src/app)

if(TESTBED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
