cmake_minimum_required(VERSION 3.25)
# docs/guide.md shows the programs in examples/ verbatim: each ```cpp (or ```python) block that
# follows a line `<!-- example: examples/<file> -->` must equal that file, byte for byte, and
# every file in examples/ (*.cpp) and examples/python/ (*.py) must be shown. The programs
# themselves are run by the guide.example.* tests and python.pytest, so the guide's code is code
# that compiles and works.
file(READ ${GUIDE} guide)
file(GLOB examples RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/examples/*.cpp
     ${SOURCE_DIR}/examples/python/*.py)
set(shown)
string(REGEX MATCHALL "<!-- example: [^ ]+ -->\n```(cpp|python)\n" markers "${guide}")
foreach(marker IN LISTS markers)
  string(REGEX REPLACE "<!-- example: ([^ ]+) -->.*" "\\1" file "${marker}")
  string(FIND "${guide}" "${marker}" start)
  string(LENGTH "${marker}" marker_length)
  math(EXPR start "${start} + ${marker_length}")
  string(SUBSTRING "${guide}" ${start} -1 rest)
  string(FIND "${rest}" "```\n" end)
  string(SUBSTRING "${rest}" 0 ${end} code)
  if(NOT EXISTS ${SOURCE_DIR}/${file})
    message(FATAL_ERROR "docs/guide.md shows ${file}, which does not exist")
  endif()
  file(READ ${SOURCE_DIR}/${file} expected)
  if(NOT code STREQUAL expected)
    message(FATAL_ERROR "docs/guide.md's copy of ${file} differs from the file: paste the file "
                        "into the guide again")
  endif()
  list(APPEND shown ${file})
endforeach()
foreach(file IN LISTS examples)
  if(NOT file IN_LIST shown)
    message(FATAL_ERROR "${file} is not shown in docs/guide.md (add <!-- example: ${file} -->)")
  endif()
endforeach()
list(LENGTH shown count)
message(STATUS "docs/guide.md shows ${count} examples, all current")
