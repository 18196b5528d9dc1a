# mvp_add_library(NAME DEPENDS deps...): the library of folder NAME/, from every .cpp under it.
# Sources are globbed so that adding a plugin file needs no CMake edit.
#
# Plugins register themselves from static initializers in their own .cpp; nothing references those
# objects by symbol, so a linker would drop them from a static archive. The folder libraries are
# therefore OBJECT libraries, and one shared library `mvp` holds all their objects: each program links
# that library rather than its own copy of every object (with debug information a copy is ~300 MB, and
# a dozen of them filled CI's disk).
function(mvp_add_library name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(mvp_${name} OBJECT ${sources})
    set_target_properties(mvp_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    # Calls inside the library may then be inlined as in a program (no symbol interposition assumed).
    target_compile_options(mvp_${name} PRIVATE -fno-semantic-interposition)
    target_include_directories(mvp_${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(mvp_${name} PUBLIC ${ARG_DEPENDS})
  else()
    add_library(mvp_${name} INTERFACE)
    target_include_directories(mvp_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(mvp_${name} INTERFACE ${ARG_DEPENDS})
  endif()
endfunction()

set(MVP_FOLDERS core factors backend frontend semantics floorplan sim eval)

# The shared library `mvp` of every folder library's objects (so of every registered plugin).
function(mvp_add_shared_library)
  add_library(mvp SHARED)
  foreach(lib ${MVP_FOLDERS})
    target_link_libraries(mvp PUBLIC mvp_${lib})
  endforeach()
endfunction()

# Links every folder library (and so every registered plugin) into `target`.
function(mvp_link_all target)
  target_link_libraries(${target} PRIVATE mvp)
endfunction()
