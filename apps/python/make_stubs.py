#!/usr/bin/python3
"""Writes the type stubs of the rrrt package (rrrt/__init__.pyi) from the
compiled module's own signatures, the first lines pybind11 puts in every
docstring, so the stubs say what the module does. C++ and pybind11 type
names become Python ones (numpy arrays as numpy.typing.NDArray, `handle`
and `object` as Any); defaults become `...`.

usage: make_stubs.py OUT.pyi        (with the built rrrt package importable)
       make_stubs.py --check FILE   (exit 1 when FILE is not what it would write)"""
import inspect
import os
import re
import sys

# This folder holds the package's sources (rrrt/ without the compiled
# module): import the built package instead.
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path = [p for p in sys.path if os.path.abspath(p or ".") != HERE]
import rrrt  # noqa: E402

HEADER = '''"""Type stubs of rrrt, written by apps/python/make_stubs.py from the module's signatures."""
from typing import Any, Dict, List, Optional, Tuple, overload

import numpy
import numpy.typing

__version__: str
__revision__: str
'''

TYPE_NAMES = [
    (r"numpy\.ndarray\[(numpy\.\w+)(?:\[[^\]]*\])?\]", r"numpy.typing.NDArray[\1]"),
    (r"rrrt\._rrrt\.(\w+)", r"\1"),
    (r"rrrt::python::(\w+)", r"\1"),
    (r"\bhandle\b", "Any"),
    (r"\bobject\b", "Any"),
]


def python_types(text):
    for pattern, replacement in TYPE_NAMES:
        text = re.sub(pattern, replacement, text)
    return text


def split_parameters(text):
    """The parameters of a signature, split at the commas outside brackets."""
    parts, depth, current = [], 0, ""
    for ch in text:
        depth += ch in "[(" and 1 or (ch in "])" and -1 or 0)
        if ch == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += ch
    if current.strip():
        parts.append(current.strip())
    return parts


def stub_signature(line, name, method):
    """`def name(...) -> T: ...` from pybind11's `name(a: T = v, ...) -> R`."""
    m = re.match(rf"{re.escape(name)}\((.*)\)(?: -> (.+))?$", line.strip())
    if not m:
        return None
    params = []
    for i, p in enumerate(split_parameters(m.group(1))):
        if method and i == 0:
            params.append("self")
            continue
        head, _, default = p.partition(" = ")
        if head.startswith("*") and ":" not in head:
            head += ": Any"
        params.append(python_types(head) + (" = ..." if default else ""))
    returns = python_types(m.group(2) or "None")
    return f"def {name}({', '.join(params)}) -> {returns}: ..."


def signatures(obj, name, method=False):
    """The stub lines of a function or method: one, or @overload per overload."""
    doc = (obj.__doc__ or "").split("\n")
    if len(doc) > 1 and doc[1].strip() == "Overloaded function.":
        lines = [line[3:] for line in doc if re.match(rf"\d+\. {re.escape(name)}\(", line)]
        return [part for line in lines for part in ("@overload", stub_signature(line, name, method))]
    stub = stub_signature(doc[0], name, method)
    return [stub] if stub else [f"def {name}(*args: Any, **kwargs: Any) -> Any: ..."]


def property_type(prop):
    first = (prop.fget.__doc__ or "").split("\n")[0]
    m = re.match(r"\(.*\) -> (.+)$", first.strip())
    return python_types(m.group(1)) if m else "Any"


def class_stub(name, cls):
    bases = [b.__name__ for b in cls.__bases__ if b.__name__ != "pybind11_object"]
    lines = [f"class {name}({', '.join(bases)}):" if bases else f"class {name}:"]
    body = []
    for key, value in cls.__dict__.items():
        if isinstance(value, property):
            body.append(f"    @property\n    def {key}(self) -> {property_type(value)}: ...")
        elif key == "__init__" or (callable(value) and not key.startswith("_")):
            if key == "__init__" and "Initialize self" in (value.__doc__ or ""):
                continue
            body += ["    " + line for line in signatures(value, key, method=True)]
    return lines + (body or ["    ..."])


def stubs():
    out = [HEADER]
    module = rrrt._rrrt
    names = sorted(n for n in dir(module) if not n.startswith("_"))
    classes = [n for n in names if inspect.isclass(getattr(module, n))]
    functions = [n for n in names if n not in classes and callable(getattr(module, n))]
    for name in classes:
        out.append("\n".join(class_stub(name, getattr(module, name))) + "\n")
    for name in functions:
        out.append("\n".join(signatures(getattr(module, name), name)))
    return "\n".join(out).rstrip() + "\n"


def main(argv):
    if len(argv) == 2 and argv[0] == "--check":
        with open(argv[1]) as f:
            if f.read() != stubs():
                sys.exit(f"{argv[1]} is not what apps/python/make_stubs.py writes from this module: run it again")
        return
    if argv in (["-h"], ["--help"]):
        print(__doc__)
        return
    # An option-like name is a mistake, not a file to write.
    if len(argv) != 1 or argv[0].startswith("-"):
        sys.exit(__doc__)
    with open(argv[0], "w") as f:
        f.write(stubs())


if __name__ == "__main__":
    main(sys.argv[1:])
