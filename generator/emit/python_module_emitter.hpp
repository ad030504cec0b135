// The Python binding of a generated model (`dyngen --python`, dyngen_add_python_module):
// <name>_python.cpp, the source of a Python extension module named <name> (pybind11 and NumPy)
// that includes the generated header and the runtime's dyngen/python/ headers, and <name>.pyi,
// its type stubs for editors and type checkers. `import panda`
// then gives every function of the header (NumPy arrays in and out, one state or a stack of N
// states, the loop in C++), the model's metadata, and the runtime's simulation, identification
// and manipulability over that model. Its text is printed from the header's function summaries
// and the function table's documentation; nothing is parsed back.
#pragma once

#include <string>

#include "emit/header_emitter.hpp"
#include "model/robot_model.hpp"

namespace dyngen::emit {

/// "<name>_python.cpp".
std::string python_module_file_name(const model::RobotModel& robot);

/// The module's source for `header` (generated for `robot` under `options` in the same run).
std::string generate_python_module(const model::RobotModel& robot, const EmitOptions& options,
                                   const GeneratedHeader& header);

/// "<name>.pyi".
std::string python_stub_file_name(const model::RobotModel& robot);

/// The module's type stubs (PEP 484, for editors and type checkers): its functions with their
/// overloads and docstrings, its constants, and the algorithms' classes and functions.
std::string generate_python_stub(const model::RobotModel& robot, const EmitOptions& options,
                                 const GeneratedHeader& header);

}  // namespace dyngen::emit
