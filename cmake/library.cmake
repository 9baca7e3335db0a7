# romscope_library(name SOURCES … DEPS …): one static library per folder, romscope_<name> with
# the alias romscope::<name>, includes from the repository root, the project's warning set.
function(romscope_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(romscope_${name} STATIC ${ARG_SOURCES})
  add_library(romscope::${name} ALIAS romscope_${name})
  target_include_directories(romscope_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(romscope_${name} PUBLIC ${ARG_DEPS})
  romscope_warnings(romscope_${name})
endfunction()
