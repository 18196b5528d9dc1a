# libFuzzer targets for the plan loaders (`make fuzz`): the DXF loader and the plan sidecar YAML.
# Needs clang (Debian clang-14 + libclang-rt-14-dev). The floor-plan sources are rebuilt here with
# coverage instrumentation and ASan/UBSan; the rest of the project links uninstrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MVP_FUZZ needs clang (configure with CXX=clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
endif()

set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
file(GLOB_RECURSE floorplan_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/floorplan/*.cpp)
add_library(mvp_floorplan_fuzz OBJECT ${floorplan_sources})
target_include_directories(mvp_floorplan_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mvp_floorplan_fuzz PUBLIC mvp_core PkgConfig::DXFLIB ${GeographicLib_LIBRARIES})
target_compile_options(mvp_floorplan_fuzz PRIVATE ${fuzz_flags})

foreach(target fuzz_dxf_loader fuzz_plan_sidecar)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  # Object libraries reach only their direct consumers: link the core objects here too.
  target_link_libraries(${target} PRIVATE mvp_floorplan_fuzz mvp_core)
  target_compile_options(${target} PRIVATE ${fuzz_flags})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
