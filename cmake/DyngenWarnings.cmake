# Warning flags as a target property, never directory-wide.
add_library(dyngen_warnings INTERFACE)
target_compile_options(dyngen_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# dyngen's own libraries and executables in Release: -O2 after CMake's -O3. The generator's
# arithmetic is GiNaC's (a shared library) and the runtime's kernels are Eigen's, so -O3 buys
# nothing measurable there, and costs a fifth more compile time (runtime/src/linear_algebra.cpp:
# 36.6 s at -O3, 29.7 s at -O2). A target property, so that a parent project's flags are left
# alone; tests/ compiles at -O1 on its own.
add_library(dyngen_optimisation INTERFACE)
target_compile_options(dyngen_optimisation INTERFACE
  $<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<CONFIG:Release>>:-O2>)
