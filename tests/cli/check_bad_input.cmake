# Runs `dyngen <input> -o <empty dir>` on one bad input and checks that it fails cleanly:
# exit status 1; stderr names the file, gives "<file>:<line>:<column>: error: " and contains the
# expected message; the output directory is still there and still empty.
#
#   cmake -DDYNGEN=<exe> -DWORK_DIR=<scratch dir> -DINPUT=<tests/data/bad/x.yaml> -P this
#     the expected message is the first line of the input: "# expect: <substring>"
#   cmake -DDYNGEN=<exe> -DWORK_DIR=<scratch dir> -DMODE=<mode> -P this
#     the input is made here: missing_file, directory, binary_file (the start of the dyngen
#     executable), invalid_utf8 (Latin-1 text), deep_xml_nesting (100 000 nested elements),
#     huge_number (a million digits) or huge_file (over the 4 MiB limit)
foreach(required IN ITEMS DYNGEN WORK_DIR)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "check_bad_input.cmake: -D${required}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
set(out_dir "${WORK_DIR}/out")
file(MAKE_DIRECTORY "${out_dir}")

set(needs_line TRUE)
if(DEFINED INPUT)
  # Not file(STRINGS): it would escape the ';' some messages contain.
  file(READ "${INPUT}" head LIMIT 4096)
  string(FIND "${head}" "\n" end_of_first_line)
  string(SUBSTRING "${head}" 0 ${end_of_first_line} first_line)
  # YAML: "# expect: <message part>"; URDF: "<!-- expect: <message part> -->", optionally
  # followed by "<!-- args: <extra command-line arguments> -->".
  if(first_line MATCHES "^# expect: (.+)$")
    set(expected "${CMAKE_MATCH_1}")
  elseif(first_line MATCHES "^<!-- expect: (.+) -->$")
    set(expected "${CMAKE_MATCH_1}")
    string(SUBSTRING "${head}" ${end_of_first_line} -1 rest)
    if(rest MATCHES "^\n<!-- args: ([^\n]+) -->")
      separate_arguments(extra_args UNIX_COMMAND "${CMAKE_MATCH_1}")
    endif()
  else()
    message(FATAL_ERROR "${INPUT}: the first line must be \"# expect: <part of the message>\" "
                        "or \"<!-- expect: <part of the message> -->\"")
  endif()
elseif(MODE STREQUAL "missing_file")
  set(INPUT "${WORK_DIR}/no_such_robot.yaml")
  set(expected "cannot open the robot file")
  set(needs_line FALSE)  # there is no line in a file that does not exist
elseif(MODE STREQUAL "directory")
  set(INPUT "${WORK_DIR}/robot_dir.yaml")
  file(MAKE_DIRECTORY "${INPUT}")
  set(expected "cannot read the robot file")
  set(needs_line FALSE)
elseif(MODE STREQUAL "binary_file")
  set(INPUT "${WORK_DIR}/binary.yaml")
  # The first 64 KiB of the executable: a sanitized dyngen is larger than the 4 MiB input limit,
  # which would be reported first.
  execute_process(COMMAND head -c 65536 "${DYNGEN}" OUTPUT_FILE "${INPUT}")
  set(expected "not a text file")
elseif(MODE STREQUAL "invalid_utf8")
  set(INPUT "${WORK_DIR}/latin1.yaml")
  string(ASCII 233 latin1_e_acute)
  file(WRITE "${INPUT}" "name: caf${latin1_e_acute}\ngravity: [0, 0, -9.81]\n")
  set(expected "not a text file: invalid UTF-8 byte 0xe9")
elseif(MODE STREQUAL "deep_xml_nesting")
  # 100 000 nested elements: TinyXML's recursive parser overflowed the stack on them (SIGSEGV).
  string(REPEAT "<a>" 100000 open_tags)
  string(REPEAT "</a>" 100000 close_tags)
  set(INPUT "${WORK_DIR}/deep.urdf")
  file(WRITE "${INPUT}" "<robot name=\"arm\">${open_tags}${close_tags}</robot>\n")
  set(expected "invalid XML: elements nested deeper than 64 levels")
elseif(MODE STREQUAL "huge_number")
  # A coordinate of a million digits: accepted exactly, it made the derivation never finish.
  string(REPEAT "1234567890" 100000 digits)
  set(INPUT "${WORK_DIR}/huge_number.yaml")
  file(WRITE "${INPUT}" "name: arm\ngravity: [0, 0, -9.81]\njoints:\n  - name: j\n    type: revolute\n"
                        "    dh: {a: 0.${digits}, alpha: 0, d: 0, theta: 0}\n"
                        "    link: {mass: 1, com: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}}\n")
  set(expected "joints[0].dh.a: expected a number of at most 64 characters")
elseif(MODE STREQUAL "huge_file")
  string(REPEAT "# padding padding padding padding padding padding padding padding padding\n" 60000
         padding)
  set(INPUT "${WORK_DIR}/huge.yaml")
  file(WRITE "${INPUT}" "${padding}")
  set(expected "the robot file is larger than 4 MiB")
  set(needs_line FALSE)
else()
  message(FATAL_ERROR "check_bad_input.cmake: give -DINPUT=<file> or a known -DMODE")
endif()

# -DROBOT=<file>: INPUT is an overlay for that (good) robot file, and the message must name it.
if(DEFINED ROBOT)
  set(command "${DYNGEN}" "${ROBOT}" -o "${out_dir}" --overlay "${INPUT}")
else()
  set(command "${DYNGEN}" "${INPUT}" -o "${out_dir}")
endif()
execute_process(
  COMMAND ${command} ${extra_args}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE stdout
  ERROR_VARIABLE stderr
  TIMEOUT 60)

set(problems "")
if(NOT status STREQUAL "1")
  list(APPEND problems "exit status is \"${status}\", expected 1")
endif()
string(FIND "${stderr}" "${INPUT}" file_at)
if(file_at EQUAL -1)
  list(APPEND problems "stderr does not name the file ${INPUT}")
elseif(needs_line)
  string(LENGTH "${INPUT}" file_name_length)
  math(EXPR after_file "${file_at} + ${file_name_length}")
  string(SUBSTRING "${stderr}" ${after_file} -1 after_file_name)
  if(NOT after_file_name MATCHES "^:[0-9]+:[0-9]+: error: ")
    list(APPEND problems "stderr does not locate the error as <file>:<line>:<column>: error: ")
  endif()
endif()
string(FIND "${stderr}" "${expected}" expected_at)
if(expected_at EQUAL -1)
  list(APPEND problems "stderr does not contain the expected message: ${expected}")
endif()
if(NOT IS_DIRECTORY "${out_dir}")
  list(APPEND problems "the output directory ${out_dir} was removed")
else()
  file(GLOB_RECURSE written LIST_DIRECTORIES true "${out_dir}/*")
  if(written)
    list(APPEND problems "files were written into the output directory: ${written}")
  endif()
endif()

if(problems)
  list(JOIN problems "\n  " problem_lines)
  message(FATAL_ERROR "dyngen ${INPUT} -o ${out_dir}\n  ${problem_lines}\n"
                      "--- stderr ---\n${stderr}--- stdout ---\n${stdout}")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
