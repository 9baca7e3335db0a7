# romscope_warnings(target): the warning set every romscope target is built with.
add_library(romscope_build_flags INTERFACE)
add_library(romscope::build_flags ALIAS romscope_build_flags)
target_compile_options(romscope_build_flags INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${ROMSCOPE_WERROR}>:-Werror>)
if(ROMSCOPE_SANITIZE)
  target_compile_options(romscope_build_flags INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(romscope_build_flags INTERFACE -fsanitize=address,undefined)
endif()
if(ROMSCOPE_TSAN)
  target_compile_options(romscope_build_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(romscope_build_flags INTERFACE -fsanitize=thread)
endif()

function(romscope_warnings target)
  target_link_libraries(${target} PRIVATE romscope::build_flags)
endfunction()
