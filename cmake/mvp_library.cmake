# mvp_add_library(NAME DEPENDS deps...): the library of folder NAME/, from every .cpp under it.
# Sources are globbed so that adding a plugin file needs no CMake edit.
#
# Plugins register themselves from static initializers in their own .cpp; nothing references those
# objects by symbol, so a linker would drop them from a static archive. The folder libraries are
# therefore OBJECT libraries: every object is linked into each program that uses the library directly.
function(mvp_add_library name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(mvp_${name} OBJECT ${sources})
    target_include_directories(mvp_${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(mvp_${name} PUBLIC ${ARG_DEPENDS})
  else()
    add_library(mvp_${name} INTERFACE)
    target_include_directories(mvp_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(mvp_${name} INTERFACE ${ARG_DEPENDS})
  endif()
endfunction()

# Links every folder library (and so every registered plugin) into `target`.
function(mvp_link_all target)
  foreach(lib core factors backend frontend semantics floorplan sim eval)
    target_link_libraries(${target} PRIVATE mvp_${lib})
  endforeach()
endfunction()
