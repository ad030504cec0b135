# Assertions of the command-line test scripts (check_*.cmake): each fails the test, showing the
# run (${CASE}, ${status}, ${out}, ${err}), unless it holds.

# expect(<if-condition>)
macro(expect condition)
  cmake_language(EVAL CODE "
    if(NOT (${condition}))
      message(FATAL_ERROR \"\${CASE}: expected ${condition}\nstatus: \${status}\nstdout: \${out}\nstderr: \${err}\")
    endif()")
endmacro()
