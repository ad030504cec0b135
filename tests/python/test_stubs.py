# The type stubs (<name>.pyi, dyngen --python) say what the module has: the same public names,
# each generated function's overloads with the module's argument names, the algorithms'
# parameters as their docstrings' signatures give them, the classes' members.
import ast
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from conftest import MODULE_DIR



def stub_of(module):
    path = os.path.join(MODULE_DIR, module.__name__ + ".pyi")
    with open(path) as f:
        return ast.parse(f.read(), path)


def declarations(tree):
    """{name: node list} of the stub's top-level functions (one node per overload), classes
    and annotated constants."""
    found = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            found.setdefault(node.name, []).append(node)
        elif isinstance(node, ast.AnnAssign):
            found.setdefault(node.target.id, []).append(node)
        elif isinstance(node, ast.Assign):
            found.setdefault(node.targets[0].id, []).append(node)
    return found


def parameters(node):
    return [a.arg for a in node.args.args if a.arg != "self"]


def documented_parameters(function):
    """The parameter names of a binding's docstring signature, `simulate(q0, qd0, ...) -> ...`."""
    inside = re.match(r"\s*\w+\(([^)]*)\)", function.__doc__).group(1)  # may span lines
    return [p.split("=")[0].strip() for p in inside.split(",") if p.strip()]


def test_stub_declares_what_the_module_has(module):
    stub = declarations(stub_of(module))
    public = {n for n in dir(module) if not n.startswith("_")}
    # The stub's own aliases (_ArrayLike, _NDArray, _Arguments) are private.
    assert {n for n in stub if not n.startswith("_")} == public


def test_generated_functions_have_the_module_overloads(module):
    stub = declarations(stub_of(module))
    for name, shapes in module.function_shapes.items():
        expected = sorted([[argument for argument, _ in inputs] for inputs, _ in shapes])
        assert sorted(parameters(node) for node in stub[name]) == expected, name
        if len(shapes) > 1:
            for node in stub[name]:
                assert [d.id for d in node.decorator_list] == ["overload"], name


def test_algorithms_and_classes_match_the_bindings(module):
    stub = declarations(stub_of(module))
    for name, nodes in stub.items():
        if name.startswith("_") or name in module.function_shapes:
            continue
        value = getattr(module, name)
        [node] = nodes
        if isinstance(node, ast.FunctionDef):
            assert parameters(node) == documented_parameters(value), name
        elif isinstance(node, ast.ClassDef):
            members = {n.target.id if isinstance(n, ast.AnnAssign) else n.name
                       for n in node.body if isinstance(n, (ast.AnnAssign, ast.FunctionDef))}
            members.discard("__init__")
            assert members == {n for n in dir(value) if not n.startswith("_")}, name


def test_algorithms_take_the_stub_parameters_as_keywords(panda):
    """The stub's parameter names are the bindings' keyword names (py::arg), not only the
    docstrings'."""
    stub = declarations(stub_of(panda))
    q = np.zeros(7)
    values = {"q0": q, "qd0": q, "duration": 0.01, "step": 0.01, "torque": None,
              "integrator": "rk4", "W": np.eye(3, 2), "tau": np.zeros(3), "q": q,
              "task": "position", "harmonics": 1, "base_frequency": 0.5, "samples": 10,
              "iterations": 0, "seed": 1, "margin": 0.05}
    for name in ["simulate", "identify", "condition_number", "optimize_excitation",
                 "manipulability", "velocity_ellipsoid", "force_ellipsoid",
                 "dynamic_manipulability_ellipsoid"]:
        [node] = stub[name]
        getattr(panda, name)(**{p: values[p] for p in parameters(node)})
    assert declarations(stub_of(panda))["FourierTrajectory"]
    f = panda.FourierTrajectory(base_frequency=0.5, offset=q, a=np.zeros((7, 1)),
                                b=np.zeros((7, 1)))
    assert f.evaluate(t=0.0)[0].shape == (7,)


def test_stubs_and_their_use_type_check_strictly(tmp_path):
    """mypy --strict accepts the stubs, and code that uses a module as the guide does."""
    pytest.importorskip("mypy")
    use = tmp_path / "use.py"
    use.write_text(
        "import numpy as np\nimport numpy.typing as npt\nimport panda\n"
        "q = np.zeros(panda.dof)\n"
        "tau: npt.NDArray[np.float64] = panda.inverse_dynamics(q, q, q)\n"
        "B, h = panda.mass_matrix_and_nonlinear_effects(q, q)\n"
        "trajectory = panda.simulate(q, q, duration=1.0, step=1e-3)\n"
        "result = panda.identify(np.eye(3, 2), np.zeros(3))\n"
        "sigma: float = result.sigma\n")
    stubs = [os.path.join(MODULE_DIR, name + ".pyi")
             for name in ["panda", "planar2_params", "four_bar"]]
    done = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--no-incremental",
                           "--cache-dir", str(tmp_path / "cache"), *stubs, str(use)],
                          capture_output=True, text=True, env={**os.environ,
                                                               "MYPYPATH": MODULE_DIR})
    assert done.returncode == 0, done.stdout + done.stderr
