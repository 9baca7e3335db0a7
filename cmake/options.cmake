# romscope_option(NAME "doc" DEFAULT): declare a cache option and print its state.
macro(romscope_option name doc default)
  option(${name} "${doc}" ${default})
  message(STATUS "romscope: ${name} = ${${name}}  (${doc})")
endmacro()
