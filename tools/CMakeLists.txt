file(GLOB tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mvp_slam ${tool_sources})
mvp_link_all(mvp_slam)
target_link_libraries(mvp_slam PRIVATE CLI11::CLI11)
