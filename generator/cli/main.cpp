// dyngen: robot description -> closed-form C++ model.
//
// Exit status: 0 success; 1 bad robot file (message names file:line:column, field, expectation);
// 2 bad command line; 3 the output could not be written; 4 internal error (a bug: please report).
// Nothing is written into the output folder unless everything succeeded: the header is written
// to a temporary file next to its destination and renamed at the end.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <utility>
#include <vector>

#include "emit/cpp_printer.hpp"
#include "emit/eigen_adaptor.hpp"
#include "emit/function_table.hpp"
#include "emit/header_emitter.hpp"
#include "emit/instantiation_emitter.hpp"
#include "emit/python_module_emitter.hpp"
#include "emit/report_emitter.hpp"
#include "emit/template_renderer.hpp"
#include "model/chain_assembly.hpp"
#include "model/cpp_identifier.hpp"
#include "model/input_error.hpp"
#include "model/robot_loader.hpp"
#include "model/yaml_loader.hpp"
#include "model/yaml_writer.hpp"
#include "symbolic/derivation.hpp"

namespace {

constexpr int kExitInputError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitOutputError = 3;
constexpr int kExitInternalError = 4;

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writes every file to a temporary next to its destination, then renames them all into place,
/// so that a failure leaves no partial output.
void write_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged;
  std::error_code error;
  const auto discard = [&] {
    for (const auto& [temporary, target] : staged) std::filesystem::remove(temporary, error);
  };
  for (const auto& [target, text] : files) {
    const std::filesystem::path directory =
        target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::filesystem::create_directories(directory, error);
    if (error) {
      discard();
      throw OutputError(
          fmt::format("cannot create output folder {}: {}", directory.string(), error.message()));
    }
    const std::filesystem::path temporary =
        directory /
        fmt::format(".{}.tmp.{}", target.filename().string(), static_cast<long>(getpid()));
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    const int write_errno = errno;
    staged.emplace_back(temporary, target);
    if (!out) {
      discard();
      throw OutputError(fmt::format("cannot write {}: {}", temporary.string(),
                                    write_errno ? std::strerror(write_errno) : "unknown error"));
    }
  }
  for (const auto& [temporary, target] : staged) {
    std::filesystem::rename(temporary, target, error);
    if (error) {
      discard();
      throw OutputError(fmt::format("cannot move the output into place as {}: {}", target.string(),
                                    error.message()));
    }
  }
}

/// The robot file (and overlay) as written; what they say that the user should know about
/// (snapped angles, renamed robots) is printed on stderr, also under --quiet.
dyngen::model::RobotDescription load_description(const std::string& robot_file,
                                                 const dyngen::model::LoadOptions& options,
                                                 const dyngen::model::UrdfOptions& urdf,
                                                 const std::string& overlay_file) {
  dyngen::model::RobotDescription robot =
      dyngen::model::load_robot_description(robot_file, options, urdf, overlay_file);
  for (const dyngen::model::InputWarning& warning : robot.warnings)
    std::cerr << warning.text() << '\n';
  return robot;
}

/// --snap-tolerance, the same for both commands.
void add_snap_tolerance_option(CLI::App& app, double& tolerance) {
  app.add_option("--snap-tolerance", tolerance,
                 "Angles (rad) within this of a multiple of pi/12 are taken as that multiple, "
                 "with a warning (default 1e-4: vendors' 1.5708 is pi/2; 0: only printing noise "
                 "below 1e-9)")
      ->check(CLI::NonNegativeNumber);
}

/// --root and --tip choose a chain in a URDF's tree; a robot.yaml has no tree to choose in.
void check_chain_options(const std::string& robot_file, const dyngen::model::UrdfOptions& urdf) {
  if (!dyngen::model::is_urdf_file(robot_file) && (!urdf.root.empty() || !urdf.tip.empty()))
    throw CLI::ValidationError(urdf.root.empty() ? "--tip" : "--root",
                               "chooses a chain in a URDF; " + robot_file +
                                   " is a robot.yaml, which describes its chain itself");
}

/// Robots with at most this many named frames get all of them by default.
constexpr std::size_t kDefaultFrameLimit = 24;

/// A command-line choice that only the loaded robot can refute (an unknown --frames name).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The indices of the frames --frames names (or the default), in the robot's frame order for
/// "all", in the given order otherwise.
std::vector<int> chosen_frames(const dyngen::model::RobotModel& robot,
                               const std::vector<std::string>& requested) {
  std::vector<int> all;
  for (size_t f = 0; f < robot.frames.size(); ++f) all.push_back(static_cast<int>(f));
  if (requested.empty())
    return robot.frames.size() <= kDefaultFrameLimit ? all : std::vector<int>{};
  if (requested.size() == 1 && requested.front() == "all") return all;
  if (requested.size() == 1 && requested.front() == "none") return {};
  std::vector<int> chosen;
  for (const std::string& name : requested) {
    const auto found =
        std::find_if(robot.frames.begin(), robot.frames.end(),
                     [&](const dyngen::model::NamedFrame& f) { return f.name == name; });
    if (found == robot.frames.end()) {
      std::string names;
      for (const dyngen::model::NamedFrame& f : robot.frames)
        names += (names.empty() ? "" : ", ") + f.name;
      throw UsageError(
          "--frames: no frame named \"" + name + "\" in " + robot.source_file +
          (names.empty() ? " (it has no named frames)" : " (its frames: " + names + ")"));
    }
    const int index = static_cast<int>(found - robot.frames.begin());
    if (std::find(chosen.begin(), chosen.end(), index) != chosen.end())
      throw UsageError("--frames: \"" + name + "\" is named twice");
    chosen.push_back(index);
  }
  return chosen;
}

/// A --functions name the robot cannot have: a frame function without chosen frames, a loop
/// function without loops (emitting nothing for it would look like success).
void check_selected_functions_apply(const dyngen::model::RobotModel& robot, bool frames_chosen,
                                    const std::vector<std::string>& selected) {
  for (const dyngen::emit::FunctionSpec& spec : dyngen::emit::function_table()) {
    if (std::find(selected.begin(), selected.end(), spec.name) == selected.end()) continue;
    if (spec.needs_frames && !frames_chosen)
      throw UsageError("--functions: " + spec.name + " needs named frames, and " +
                       robot.source_file +
                       (robot.frames.empty() ? " has none (frames: in robot.yaml)"
                                             : " has none chosen (--frames)"));
    if (spec.needs_loops && robot.loops.empty())
      throw UsageError("--functions: " + spec.name + " needs loop closures, and " +
                       robot.source_file + " has none (loops: in robot.yaml)");
  }
}

/// Runs `body` and maps what it throws to the documented exit status and message.
template <class Body>
int run_reporting_errors(const std::string& robot_file, Body body) {
  try {
    return body();
  } catch (const dyngen::model::InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitInputError;
  } catch (const dyngen::emit::NonFiniteConstant& e) {
    std::cerr << robot_file << ": error: " << e.what() << '\n';
    return kExitInputError;
  } catch (const OutputError& e) {
    std::cerr << "dyngen: error: " << e.what() << '\n';
    return kExitOutputError;
  } catch (const UsageError& e) {
    std::cerr << "dyngen: error: " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "dyngen: internal error: " << e.what() << '\n';
    return kExitInternalError;
  }
}

/// `dyngen convert robot.urdf -o robot.yaml`: the equivalent robot.yaml, to start from a URDF
/// and edit.
int convert(int argc, char** argv) {
  CLI::App app{
      "dyngen convert - writes the robot.yaml equivalent to a URDF (same model: every "
      "number exact).",
      "dyngen convert"};
  std::string robot_file, output_file, overlay_file;
  dyngen::model::UrdfOptions urdf;
  bool ignore_mimic = false;
  app.add_option("robot", robot_file, "robot.urdf")->required();
  app.add_option("-o,--output", output_file, "The robot.yaml to write (replaced atomically)")
      ->required();
  app.add_option("--root", urdf.root, "First link of the chain (default: the tree's root)");
  app.add_option("--tip", urdf.tip, "Last link of the chain (default: the only leaf)");
  app.add_flag("--ignore-mimic", ignore_mimic,
               "Read <mimic> joints as independent joints (default: each follows the joint it "
               "names)");
  app.add_option("--overlay", overlay_file,
                 "YAML overlay whose motors, friction, limits, payload and gravity are written "
                 "into the result");
  add_snap_tolerance_option(app, urdf.snap_tolerance);
  try {
    app.parse(argc, argv);
    if (!dyngen::model::is_urdf_file(robot_file))
      throw CLI::ValidationError("robot", "expected a .urdf (or .xml) file, got " + robot_file);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : kExitUsage;
  }
  urdf.mimic = !ignore_mimic;
  return run_reporting_errors(robot_file, [&] {
    dyngen::model::LoadOptions options;
    options.snap_tolerance = urdf.snap_tolerance;
    const dyngen::model::RobotDescription robot =
        load_description(robot_file, options, urdf, overlay_file);
    dyngen::model::assemble_robot(robot);  // the same checks as generating would make
    write_atomically({{output_file, dyngen::model::write_robot_yaml(robot)}});
    std::cout << output_file << '\n';
    return 0;
  });
}

/// Everything the generating command line says.
struct GenerateRequest {
  std::string robot_file, output_directory, template_directory, report_file, overlay_file;
  std::string model_name, cpp_namespace;
  bool quiet = false, symbolic_parameters = false, christoffel = false, eigen = false;
  bool python = false, ignore_mimic = false;
  std::vector<std::string> selected_functions, instantiated_scalars, frames;
  dyngen::model::UrdfOptions urdf;
};

/// "forward_kinematics, jacobian, ...": the names --functions accepts.
std::string function_list() {
  std::string list;
  for (const std::string& f : dyngen::emit::function_names())
    list += (list.empty() ? "" : ", ") + f;
  return list;
}

void add_generate_options(CLI::App& app, GenerateRequest& r) {
  const std::string function_list = ::function_list();
  app.add_option("robot", r.robot_file,
                 "Robot description: robot.yaml (docs/robot-format.md) or robot.urdf")
      ->required();
  app.add_option("-o,--output", r.output_directory,
                 "Folder for <robot-name>.hpp (created if missing; untouched on "
                 "error)");
  app.add_option("--report", r.report_file,
                 "Also (or, without -o, only) write a Markdown report with every "
                 "entry of J, B, C and g in closed form (LaTeX math)");
  app.add_option("--root", r.urdf.root,
                 "URDF: the link the model starts from (default: the tree's root)");
  app.add_option("--tip", r.urdf.tip,
                 "URDF: model only the chain from the root to this link (default: the whole "
                 "tree, every joint in depth-first order, docs/robot-format.md)");
  app.add_flag("--ignore-mimic", r.ignore_mimic,
               "URDF: read <mimic> joints as independent joints (default: each follows the "
               "joint it names, and the model is reduced to the independent joints)");
  app.add_option("--overlay", r.overlay_file,
                 "YAML file adding motors, friction, limits, a payload or gravity to the robot "
                 "file without editing it (docs/robot-format.md, \"Overlay\")");
  app.add_flag("--christoffel", r.christoffel,
               "Also emit christoffel_symbols(q, Gamma) (n^3, Gamma[(i*n + j)*n + k] = c_ijk) and "
               "list them in the report");
  app.add_flag("--eigen", r.eigen,
               "Also write <name>_eigen.hpp: every function with fixed-size Eigen signatures, for "
               "host code");
  app.add_flag("--python", r.python,
               "Also write <name>_python.cpp: the source of the Python module <name> (pybind11,\n"
               "NumPy: every function over one state or a stack of states, the metadata, the\n"
               "runtime's simulation and identification), and <name>.pyi, its type stubs; build\n"
               "it with dyngen_add_python_module");
  app.add_option("--name", r.model_name,
                 "Name of the model instead of the robot file's `name`: <name>.hpp, "
                 "kRobotName, namespace dyngen_models::<name> (a C++ identifier)");
  app.add_option("--namespace", r.cpp_namespace,
                 "C++ namespace of the generated code, e.g. acme::arm (default: "
                 "dyngen_models::<name>)");
  app.add_option("--functions", r.selected_functions,
                 "Only these functions, comma-separated (default: all but christoffel_symbols; "
                 "friction comes with the functions that call it): " +
                     function_list)
      ->delimiter(',');
  app.add_option("--frames", r.frames,
                 "Named frames whose pose, Jacobians and Jdot qd are emitted (frame_poses, ...), "
                 "comma-separated: names from the robot file's frames: (every URDF link is one), "
                 "all, or none (default: all when there are at most " +
                     std::to_string(kDefaultFrameLimit) + ", else none)")
      ->delimiter(',');
  app.add_option("--instantiate", r.instantiated_scalars,
                 "Also write <name>_instances.hpp/.cpp: every function explicitly instantiated for "
                 "these scalar types (comma-separated, e.g. float,double), to compile the model "
                 "once in a library")
      ->delimiter(',');
  app.add_option("--templates", r.template_directory,
                 "Folder with model.hpp.in (default: <bin>/../share/dyngen/templates, or "
                 "$DYNGEN_TEMPLATE_DIR)");
  app.add_flag("--symbolic-params", r.symbolic_parameters,
               "Keep the dynamic parameters (masses, first moments, inertias, rotor inertias,\n"
               "friction, and lengths marked {value, symbol}) as symbols read from a `params`\n"
               "array argument (kNumParams entries, order in kParamNames); overloads without it\n"
               "use the robot file's kParams");
  add_snap_tolerance_option(app, r.urdf.snap_tolerance);
  app.add_flag("--no-physical-consistency{false}", r.urdf.physical_consistency,
               "Keep every body's mass properties as written, warning where one is not physical\n"
               "(a published set whose tensor breaks the triangle inequality); a robot.yaml can\n"
               "say it per link or per file (physical_consistency: false). The header says which");
  app.add_flag("-q,--quiet", r.quiet, "No progress on stderr (warnings about the input stay)");
  app.set_version_flag("--version", DYNGEN_VERSION);
}

/// The checks CLI11 cannot make on its own; each throws the usage error naming its option.
void check_generate_options(const GenerateRequest& r) {
  const std::string function_list = ::function_list();
  if (r.output_directory.empty() && r.report_file.empty())
    throw CLI::RequiredError("-o,--output or --report");
  check_chain_options(r.robot_file, r.urdf);
  if (!r.template_directory.empty() &&
      !std::filesystem::is_regular_file(std::filesystem::path(r.template_directory) /
                                        "model.hpp.in"))
    throw CLI::ValidationError("--templates", "expected a folder holding model.hpp.in, got \"" +
                                                  r.template_directory + "\"");
  if (r.eigen && r.output_directory.empty())
    throw CLI::ValidationError("--eigen", "needs -o (the adaptor goes next to the header)");
  if (r.python && r.output_directory.empty())
    throw CLI::ValidationError("--python", "needs -o (the module source goes next to the header)");
  if (!r.model_name.empty() &&
      (!dyngen::model::is_identifier(r.model_name) || dyngen::model::is_cpp_keyword(r.model_name)))
    throw CLI::ValidationError(
        "--name", "expected a C++ identifier that is not a keyword, got \"" + r.model_name + "\"");
  if (!r.cpp_namespace.empty() && !dyngen::model::is_qualified_name(r.cpp_namespace))
    throw CLI::ValidationError(
        "--namespace",
        "expected C++ identifiers joined by :: (e.g. acme::arm), got \"" + r.cpp_namespace + "\"");
  if (!r.instantiated_scalars.empty() && r.output_directory.empty())
    throw CLI::ValidationError("--instantiate", "needs -o (the files go next to the header)");
  for (const std::string& scalar : r.instantiated_scalars)
    if (scalar != "float" && scalar != "double" && !dyngen::model::is_qualified_name(scalar))
      throw CLI::ValidationError(
          "--instantiate",
          "expected C++ type names such as float or double, got \"" + scalar + "\"");
  for (const std::string& f : r.selected_functions) {
    const auto& known = dyngen::emit::function_names();
    if (std::find(known.begin(), known.end(), f) == known.end())
      throw CLI::ValidationError(
          "--functions", "unknown function \"" + f + "\"; expected some of " + function_list);
  }
}

/// Python's keywords, which are valid C++ identifiers but cannot name a module to import.
bool is_python_keyword(const std::string& name) {
  static const char* const kKeywords[] = {
      "False", "None",     "True",  "and",    "as",   "assert", "async",  "await",    "break",
      "class", "continue", "def",   "del",    "elif", "else",   "except", "finally",  "for",
      "from",  "global",   "if",    "import", "in",   "is",     "lambda", "nonlocal", "not",
      "or",    "pass",     "raise", "return", "try",  "while",  "with",   "yield"};
  return std::find(std::begin(kKeywords), std::end(kKeywords), name) != std::end(kKeywords);
}

/// The files a run writes (header, adaptor, instantiations, report), and the emitted functions.
struct GeneratedFiles {
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  std::vector<dyngen::emit::FunctionSummary> functions;
};

GeneratedFiles generate_files(const GenerateRequest& r, const dyngen::model::RobotModel& robot,
                              const dyngen::emit::StageObserver& stage) {
  GeneratedFiles out;
  auto& files = out.files;
  auto& functions = out.functions;
  // One derivation for everything this run writes: the header, the adaptor and the report read
  // the same programs and closed forms.
  dyngen::symbolic::Derivation derivation(robot, r.symbolic_parameters, stage);
  derivation.choose_frames(chosen_frames(robot, r.frames));
  check_selected_functions_apply(robot, !derivation.chosen_frames().empty(), r.selected_functions);
  if (!r.output_directory.empty()) {
    dyngen::emit::EmitOptions options;
    options.template_directory = r.template_directory.empty()
                                     ? dyngen::emit::default_template_directory()
                                     : r.template_directory;
    options.symbolic_parameters = r.symbolic_parameters;
    options.christoffel = r.christoffel;
    options.cpp_namespace = r.cpp_namespace;
    options.functions = r.selected_functions;
    dyngen::emit::GeneratedHeader header =
        dyngen::emit::generate_header(derivation, options, stage);
    if (r.python) {
      if (is_python_keyword(robot.name))
        throw UsageError("--python: the model name \"" + robot.name +
                         "\" is a Python keyword, which `import` cannot name; choose another "
                         "with --name");
      files.emplace_back(
          std::filesystem::path(r.output_directory) / dyngen::emit::python_module_file_name(robot),
          dyngen::emit::generate_python_module(robot, options, header));
      files.emplace_back(
          std::filesystem::path(r.output_directory) / dyngen::emit::python_stub_file_name(robot),
          dyngen::emit::generate_python_stub(robot, options, header));
    }
    if (r.eigen)
      files.emplace_back(
          std::filesystem::path(r.output_directory) / dyngen::emit::eigen_adaptor_file_name(robot),
          dyngen::emit::generate_eigen_adaptor(robot, options, header));
    if (!r.instantiated_scalars.empty()) {
      const dyngen::emit::InstantiationFiles instances =
          dyngen::emit::generate_instantiations(robot, options, header, r.instantiated_scalars);
      files.emplace_back(std::filesystem::path(r.output_directory) / instances.header_name,
                         instances.header_text);
      files.emplace_back(std::filesystem::path(r.output_directory) / instances.source_name,
                         instances.source_text);
    }
    files.emplace_back(std::filesystem::path(r.output_directory) / header.file_name,
                       std::move(header.text));
    functions = header.functions;
  }
  if (!r.report_file.empty())
    files.emplace_back(r.report_file,
                       dyngen::emit::generate_report(derivation, {r.christoffel}, stage,
                                                     functions.empty() ? nullptr : &functions));
  return out;
}

/// Loads the robot, generates, writes every file atomically and reports on stderr.
int generate(const GenerateRequest& r) {
  const auto log = [&](const std::string& line) {
    if (!r.quiet) std::cerr << line << '\n';
  };
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  dyngen::model::LoadOptions load_options;
  load_options.length_symbols = r.symbolic_parameters;
  load_options.snap_tolerance = r.urdf.snap_tolerance;
  load_options.physical_consistency = r.urdf.physical_consistency;
  dyngen::model::UrdfOptions urdf = r.urdf;
  urdf.mimic = !r.ignore_mimic;
  dyngen::model::RobotModel robot = dyngen::model::assemble_robot(
      load_description(r.robot_file, load_options, urdf, r.overlay_file));
  for (const std::string& warning : robot.warnings) std::cerr << warning << '\n';
  if (!r.model_name.empty()) robot.name = r.model_name;
  log(fmt::format("dyngen: {:<24} {:8.3f} s  ({}, {} joints)", "parse + validate", seconds(),
                  robot.name, robot.dof()));
  const GeneratedFiles generated =
      generate_files(r, robot, [&](const std::string& name, double stage_seconds) {
        log(fmt::format("dyngen: {:<24} {:8.3f} s", name, stage_seconds));
      });
  write_atomically(generated.files);
  for (const auto& [path, text] : generated.files)
    log(fmt::format("dyngen: wrote {} ({} bytes)", path.string(), text.size()));
  for (const auto& f : generated.functions)
    log(fmt::format("dyngen:   {:<20} {:>8} ops ({} mul, {} add, {} trig)", f.name, f.ops.total(),
                    f.ops.multiplications, f.ops.additions, f.ops.trig));
  log(fmt::format("dyngen: total {:.3f} s", seconds()));
  for (const auto& [path, text] : generated.files) std::cout << path.string() << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "convert") return convert(argc - 1, argv + 1);
  CLI::App app{
      "dyngen " DYNGEN_VERSION
      " - derives the closed-form kinematic and dynamic model of a robot arm (a serial chain or a\n"
      "tree) exactly "
      "(GiNaC, exact rationals) and writes it as a dependency-free C++ header.\n\n"
      "Exit status: 0 success, 1 bad robot file, 2 bad command line, 3 output not writable,\n"
      "4 internal error.\n\n"
      "dyngen convert robot.urdf -o robot.yaml: the equivalent robot.yaml (see dyngen convert "
      "--help).",
      "dyngen"};
  GenerateRequest request;
  add_generate_options(app, request);
  try {
    app.parse(argc, argv);
    check_generate_options(request);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : kExitUsage;
  }
  return run_reporting_errors(request.robot_file, [&] { return generate(request); });
}
