# dyngen_add_model: generate a robot model at build time and expose it as a library target.
#
#   dyngen_add_model(<target> ROBOT <robot.yaml|robot.urdf>
#                    [NAME <name>]            # <name>.hpp; default: the robot file's stem
#                    [NAMESPACE <ns>]         # C++ namespace; default: dyngen_models::<name>
#                    [SCALAR <type>...]       # compile the model for these types in a static
#                                             # library (<name>_instances.hpp declares them)
#                    [OUTPUT_DIR <dir>]       # default: ${CMAKE_CURRENT_BINARY_DIR}/dyngen/<target>
#                    [FUNCTIONS <function>...]  # default: all (see dyngen --help)
#                    [FRAMES <frame>...|all|none]  # named frames of frame_poses, ... (--frames)
#                    [OVERLAY <overlay.yaml>] # motors, friction, limits, payload (dyngen --overlay)
#                    [EIGEN]                  # also <name>_eigen.hpp (links Eigen3::Eigen)
#                    [PYTHON]                 # also <name>_python.cpp, the Python module's source
#                                             # (dyngen_add_python_module builds it), and <name>.pyi
#                    [SYMBOLIC_PARAMS]        # parameters as a `params` argument
#                    [OPTIONS <dyngen option>...])  # passed to dyngen as they are
#
# The header is regenerated when the robot file, the overlay, the dyngen executable or its
# templates change, and only the targets that include it are rebuilt. Without SCALAR <target>
# is an INTERFACE library (the header only); with SCALAR it is a STATIC library that compiles
# the explicit instantiations once. Either way linking <target> adds the output folder to the
# include path: #include "<name>.hpp" (or "<name>_instances.hpp", "<name>_eigen.hpp").
#
# Works after find_package(dyngen CONFIG) (dyngen::dyngen is the installed executable) and after
# add_subdirectory(dyngen) (it is the executable built there).
include_guard(GLOBAL)

function(dyngen_add_model target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "EIGEN;PYTHON;SYMBOLIC_PARAMS"
                        "ROBOT;NAME;NAMESPACE;OUTPUT_DIR;OVERLAY" "SCALAR;FUNCTIONS;FRAMES;OPTIONS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "dyngen_add_model(${target}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_ROBOT)
    message(FATAL_ERROR "dyngen_add_model(${target}): ROBOT <robot.yaml|robot.urdf> is required")
  endif()
  if(NOT TARGET dyngen::dyngen)
    message(FATAL_ERROR "dyngen_add_model(${target}): no dyngen::dyngen executable target; use "
                        "find_package(dyngen CONFIG REQUIRED) or add_subdirectory(<dyngen>) first")
  endif()

  get_filename_component(robot "${arg_ROBOT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${robot}")
    message(FATAL_ERROR "dyngen_add_model(${target}): ROBOT file ${robot} does not exist")
  endif()
  set(name "${arg_NAME}")
  if(NOT name)
    get_filename_component(name "${robot}" NAME_WE)
  endif()
  if(NOT name MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "dyngen_add_model(${target}): the model name \"${name}\" is not a C++ "
                        "identifier; pass NAME <identifier>")
  endif()
  set(output_dir "${arg_OUTPUT_DIR}")
  if(NOT output_dir)
    set(output_dir "${CMAKE_CURRENT_BINARY_DIR}/dyngen/${target}")
  endif()
  get_filename_component(output_dir "${output_dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  # Generated files belong to the build, never to the sources (unless they are the same folder).
  cmake_path(IS_PREFIX CMAKE_SOURCE_DIR "${output_dir}" NORMALIZE in_sources)
  cmake_path(IS_PREFIX CMAKE_BINARY_DIR "${output_dir}" NORMALIZE in_build)
  if(in_sources AND NOT in_build)
    message(FATAL_ERROR "dyngen_add_model(${target}): OUTPUT_DIR ${output_dir} is in the source "
                        "tree; generated models go under the binary dir")
  endif()

  # The executable target as the command: CMake runs its file and reruns when it is rebuilt.
  set(command dyngen::dyngen "${robot}" -o "${output_dir}" --name ${name} -q)
  set(depends "${robot}" $<TARGET_FILE:dyngen::dyngen>)
  set(outputs "${output_dir}/${name}.hpp")
  if(arg_NAMESPACE)
    list(APPEND command --namespace ${arg_NAMESPACE})
  endif()
  if(arg_FUNCTIONS)
    list(JOIN arg_FUNCTIONS "," functions)
    list(APPEND command --functions ${functions})
  endif()
  if(arg_FRAMES)
    list(JOIN arg_FRAMES "," frames)
    list(APPEND command --frames ${frames})
  endif()
  if(arg_OVERLAY)
    get_filename_component(overlay "${arg_OVERLAY}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND command --overlay "${overlay}")
    list(APPEND depends "${overlay}")
  endif()
  if(arg_SYMBOLIC_PARAMS)
    list(APPEND command --symbolic-params)
  endif()
  if(arg_EIGEN OR "--eigen" IN_LIST arg_OPTIONS)
    set(eigen TRUE)
    list(APPEND command --eigen)
    list(APPEND outputs "${output_dir}/${name}_eigen.hpp")
  endif()
  if(arg_PYTHON)
    list(APPEND command --python)
    list(APPEND outputs "${output_dir}/${name}_python.cpp" "${output_dir}/${name}.pyi")
  endif()
  if(arg_SCALAR)
    list(JOIN arg_SCALAR "," scalars)
    list(APPEND command --instantiate ${scalars})
    list(APPEND outputs "${output_dir}/${name}_instances.hpp" "${output_dir}/${name}_instances.cpp")
  endif()
  list(REMOVE_ITEM arg_OPTIONS --eigen)
  list(APPEND command ${arg_OPTIONS})
  get_property(templates GLOBAL PROPERTY DYNGEN_TEMPLATE_FILES)
  list(APPEND depends ${templates})

  file(RELATIVE_PATH shown_robot "${CMAKE_SOURCE_DIR}" "${robot}")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${command}
    DEPENDS ${depends}
    COMMENT "dyngen: generating ${name}.hpp from ${shown_robot}"
    VERBATIM)

  if(arg_SCALAR)
    add_library(${target} STATIC "${output_dir}/${name}_instances.cpp")
    target_include_directories(${target} PUBLIC "${output_dir}")
    target_compile_features(${target} PUBLIC cxx_std_11)
    set(scope PUBLIC)
  else()
    add_library(${target} INTERFACE)
    # An INTERFACE library has no build step of its own: the generation runs in a custom
    # target that the library (and so everything linking it) depends on.
    add_custom_target(${target}_generate DEPENDS ${outputs})
    add_dependencies(${target} ${target}_generate)
    target_include_directories(${target} INTERFACE "${output_dir}")
    target_compile_features(${target} INTERFACE cxx_std_11)
    set(scope INTERFACE)
  endif()
  if(eigen)
    if(NOT TARGET Eigen3::Eigen)
      find_package(Eigen3 3.3 REQUIRED NO_MODULE)
    endif()
    target_link_libraries(${target} ${scope} Eigen3::Eigen)
  endif()
  set_target_properties(${target} PROPERTIES DYNGEN_HEADER "${output_dir}/${name}.hpp")
  if(arg_PYTHON)
    set_target_properties(${target} PROPERTIES DYNGEN_PYTHON_SOURCE "${output_dir}/${name}_python.cpp"
                                               DYNGEN_PYTHON_STUB "${output_dir}/${name}.pyi")
  endif()
endfunction()
