cmake_minimum_required(VERSION 3.24)
project(mvp_slam LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths relative to the source tree in the cache key, so a fresh clone elsewhere (CI) reuses the cache.
  set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${CCACHE_PROGRAM})
endif()

option(MVP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MVP_BUILD_TESTS "Build the tests" ON)
option(MVP_BUILD_BENCHMARKS "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra)
if(MVP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen switches to its own aligned allocator under ASan, while Debian's prebuilt libceres.a frees with
  # plain free(): mixed template instances then free what the other allocated. malloc is 16-byte aligned
  # on x86-64 (Eigen's default alignment), so the plain allocator is correct and consistent here.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d dnn)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(opengv REQUIRED)
find_package(embree 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)
# libzip through pkg-config: Debian's CMake package for it needs the zipcmp tools installed.
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

include(cmake/mvp_library.cmake)

# One library per top-level folder; dependencies point one way (see docs/architecture.md).
mvp_add_library(core    DEPENDS Eigen3::Eigen Ceres::ceres ${OpenCV_LIBS} yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json
                        SQLite::SQLite3 PkgConfig::LIBZIP)
# findProjectFile's last resort, for build folders outside the checkout; on this one file only, so the
# checkout's path stays out of the other objects' compiler caches.
set_property(SOURCE core/io/project_file.cpp APPEND PROPERTY COMPILE_DEFINITIONS MVP_PROJECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mvp_add_library(factors DEPENDS mvp_core)
mvp_add_library(backend DEPENDS mvp_factors mvp_floorplan)
mvp_add_library(frontend DEPENDS mvp_backend opengv)
mvp_add_library(semantics DEPENDS mvp_core)
mvp_add_library(floorplan DEPENDS mvp_core PkgConfig::DXFLIB ${GeographicLib_LIBRARIES})
mvp_add_library(sim     DEPENDS mvp_core mvp_floorplan embree)
mvp_add_library(eval    DEPENDS mvp_core)
mvp_add_shared_library()

add_subdirectory(tools)

if(MVP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MVP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
option(MVP_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(MVP_FUZZ)
  add_subdirectory(fuzz)
endif()
