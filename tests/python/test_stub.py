# The .pyi stub beside the module names exactly what the module has, and everything the module
# has carries a docstring (what editors and help() show).
import ast
import os

import rivulet

from conftest import PYTHON_DIR, SOURCE_DIR


def stub_tree():
    path = os.path.join(PYTHON_DIR, "rivulet.pyi")
    if not os.path.exists(path):  # a module installed without its stub: use the source's
        path = os.path.join(SOURCE_DIR, "plugins", "python", "rivulet.pyi")
    return ast.parse(open(path).read())


def public(names):
    return {n for n in names if not n.startswith("_")}


def test_stub_names_the_module_exactly():
    tree = stub_tree()
    top = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    assert public(dir(rivulet)) == top
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    for name in ("Config", "Simulation", "AovImage"):
        members = {m.name for m in classes[name].body if isinstance(m, ast.FunctionDef)}
        members |= {m.target.id for m in classes[name].body if isinstance(m, ast.AnnAssign)}
        assert public(dir(getattr(rivulet, name))) == public(members), name


def test_everything_has_a_docstring():
    missing = []
    for name in public(dir(rivulet)):
        obj = getattr(rivulet, name)
        if not (obj.__doc__ or "").strip():
            missing.append(name)
        if isinstance(obj, type) and not issubclass(obj, BaseException):
            for member in public(vars(obj)):
                if not (getattr(obj, member).__doc__ or "").strip():
                    missing.append(f"{name}.{member}")
    assert missing == []
