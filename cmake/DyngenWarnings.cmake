# Warning flags as a target property, never directory-wide.
add_library(dyngen_warnings INTERFACE)
target_compile_options(dyngen_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
