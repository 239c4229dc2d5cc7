"""python/meshbrep.pyi names exactly what the module has: the same public names, for each class
the same public attributes, and for each function and method the same parameters in the same
order (read from the signature pybind11 puts on the first line of each docstring)."""
import ast
import os
import re

import meshbrep

STUB = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python", "meshbrep.pyi")


def stub():
    tree = ast.parse(open(STUB).read())
    names, classes, functions = set(), {}, {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            names.add(node.name)
            members = {}
            for item in node.body:
                if isinstance(item, ast.AnnAssign):
                    members[item.target.id] = None
                elif isinstance(item, ast.FunctionDef):
                    members[item.name] = [a.arg for a in item.args.args]
            classes[node.name] = members
        elif isinstance(node, ast.FunctionDef):
            names.add(node.name)
            functions[node.name] = [a.arg for a in node.args.args]
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
    return names, classes, functions


def parameters(f):
    first = f.__doc__.split("\n")[0]
    inside = re.match(r"^\w+\((.*)\) ->", first).group(1)
    return [p.split(":")[0].strip() for p in re.split(r", (?=\w+:)", inside) if p]


def test_stub_names_the_module():
    names, classes, functions = stub()
    public = {n for n in dir(meshbrep) if not n.startswith("_")} | {"__version__"}
    assert names == public
    for cls, members in classes.items():
        obj = getattr(meshbrep, cls)
        inherited = set(dir(obj.__mro__[1])) if issubclass(obj, BaseException) else set()
        have = {n for n in dir(obj) if not n.startswith("_")} - inherited
        # an exception's annotated attributes are set when it is raised (RemeshError.problems)
        listed = {n for n, a in members.items() if a is not None or inherited == set()} - {"__init__"}
        assert listed == have, cls
        for name, args in members.items():
            if args is None:
                continue
            obj = getattr(getattr(meshbrep, cls), name)
            want = parameters(obj)
            if args and args[0] == "self" and (not want or want[0] != "self"):
                args = args[1:]
            assert args == want, f"{cls}.{name}"
    for name, args in functions.items():
        assert args == parameters(getattr(meshbrep, name)), name
