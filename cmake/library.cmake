# romscope_library(name SOURCES … DEPS … PRIVATE_DEPS …): one static library per folder,
# romscope_<name> with the alias romscope::<name>, includes from the repository root, the
# project's warning set. DEPS are the rooms and packages its headers expose (PUBLIC);
# PRIVATE_DEPS are implementation details, needed only by its .cpp files.
# tests/tools/check_room_includes.py checks that every include of another room is declared here.
function(romscope_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(romscope_${name} STATIC ${ARG_SOURCES})
  add_library(romscope::${name} ALIAS romscope_${name})
  target_include_directories(romscope_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(romscope_${name} PUBLIC ${ARG_DEPS})
  if(ARG_PRIVATE_DEPS)
    target_link_libraries(romscope_${name} PRIVATE ${ARG_PRIVATE_DEPS})
  endif()
  romscope_warnings(romscope_${name})
endfunction()
