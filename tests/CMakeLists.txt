find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for tests of every folder (numerical Jacobians, data paths).
file(GLOB helper_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(mvp_test_support OBJECT ${helper_sources})
target_include_directories(mvp_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mvp_test_support PUBLIC mvp_core GTest::gtest)
target_compile_definitions(mvp_test_support PUBLIC
  MVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MVP_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One unit-test executable per source folder, one test file per source file it tests.
# End-to-end tests (tests/e2e) carry the label "e2e" so the sanitizer run can leave them out.
foreach(folder core factors backend frontend semantics floorplan sim eval tools e2e)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(test_sources)
    add_executable(test_${folder} ${test_sources})
    mvp_link_all(test_${folder})
    target_link_libraries(test_${folder} PRIVATE mvp_test_support GTest::gtest_main)
    if(folder STREQUAL "e2e")
      set(label e2e)
    else()
      set(label unit)
    endif()
    gtest_discover_tests(test_${folder} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# The CLI tests run the program itself.
foreach(cli_test test_tools test_e2e)
  if(TARGET ${cli_test})
    add_dependencies(${cli_test} mvp_slam)
  endif()
endforeach()
