"""Writes the type stub of safe_terrain_planner._core from the signatures and docstrings pybind11 gives
the compiled module, so that editors and type checkers see every class, function, unit and frame.

    PYTHONPATH=build/python python3 python/tools/generate_stubs.py > python/safe_terrain_planner/_core.pyi

python/tests/test_stubs.py checks that the committed stub is what this script writes for the built module.
"""

import inspect
import re
import sys

PREFIX = "safe_terrain_planner._core."
CALLBACK = "Optional[Callable[[FlightPath, float], object]]"


def clean_type(text, parameter=False):
    text = text.replace(PREFIX, "")
    if parameter:
        # The bindings convert whatever numpy can (lists, other dtypes) to the array they need.
        text = re.sub(r"numpy\.ndarray(\[[^\[\]]*(\[[^\[\]]*\])?\])?", "numpy.typing.ArrayLike", text)
    else:
        # numpy.ndarray[numpy.float64[2, 1]] (Eigen) and numpy.ndarray[numpy.float32] alike.
        text = re.sub(r"numpy\.ndarray\[bool\]", "numpy.typing.NDArray[numpy.bool_]", text)
        text = re.sub(r"numpy\.ndarray\[(numpy\.\w+)(\[[^\[\]]*\])?\]", r"numpy.typing.NDArray[\1]", text)
        text = re.sub(r"numpy\.ndarray\b", "numpy.typing.NDArray[Any]", text)
    # pybind11 writes a std::array<double, 3> as List[float[3]], which is not a type.
    text = re.sub(r"\b(float|int|bool)\[\d+\]", r"\1", text)
    return text


def split_top(text):
    parts, depth, current = [], 0, ""
    for ch in text:
        if ch in "[(<":
            depth += 1
        elif ch in "])>":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += ch
    if current.strip():
        parts.append(current.strip())
    return parts


def parse_signature(line):
    """'name(a: int, b: X = <...>) -> R' to (name, parameters, return type)."""
    match = re.match(r"^(\w+)\((.*)\)\s*->\s*(.+)$", line)
    if not match:
        raise ValueError("no signature in %r" % line)
    name, args, result = match.groups()
    params = []
    for arg in split_top(args):
        if arg == "*":
            params.append("*")
            continue
        head, _, default = arg.partition("=")
        pname, _, ptype = head.partition(":")
        pname, ptype = pname.strip(), clean_type(ptype.strip(), parameter=True)
        if pname == "self":
            params.append("self")
            continue
        if pname == "on_improved_solution":
            ptype = CALLBACK
        params.append("%s: %s%s" % (pname, ptype, " = ..." if default else ""))
    return name, params, clean_type(result.strip())


def doc_block(text, indent):
    text = text.strip()
    if not text:
        return []
    pad = " " * indent
    lines = text.replace("\\", "\\\\").replace('"""', "'''").splitlines()
    if len(lines) == 1 and not lines[0].endswith('"'):
        return [pad + '"""' + lines[0] + '"""']
    return [pad + '"""' + lines[0]] + [pad + l if l else "" for l in lines[1:]] + [pad + '"""']


def function_stub(name, func, indent, static=False):
    doc = func.__doc__ or ""
    pad = " " * indent
    out = []
    if doc.startswith(name + "(*args, **kwargs)\nOverloaded function."):
        pieces = re.split(r"\n\d+\. (?=%s\()" % re.escape(name), "\n" + doc.split("Overloaded function.", 1)[1])
        for piece in pieces[1:]:
            first, _, rest = piece.partition("\n")
            _, params, result = parse_signature(first)
            out.append(pad + "@overload")
            if static:
                out.append(pad + "@staticmethod")
            out.append(pad + "def %s(%s) -> %s:" % (name, ", ".join(params), result))
            out += doc_block(rest, indent + 4) or [pad + "    ..."]
            if not rest.strip():
                continue
            out.append(pad + "    ...")
        return out
    first, _, rest = doc.partition("\n")
    if name == "__init__" and not first.startswith("__init__("):
        return []  # a class without a constructor: pybind11's placeholder raises
    _, params, result = parse_signature(first)
    if static:
        out.append(pad + "@staticmethod")
    if name == "__init__":
        result = "None"
    out.append(pad + "def %s(%s) -> %s:" % (name, ", ".join(params), result))
    body = doc_block(rest, indent + 4)
    out += body + [pad + "    ..."] if body else [pad + "    ..."]
    return out


def property_stub(name, prop, indent):
    pad = " " * indent
    doc = prop.fget.__doc__ or ""
    first, _, rest = doc.partition("\n")
    result = clean_type(first.split("->", 1)[1].strip())
    out = [pad + "@property", pad + "def %s(self) -> %s:" % (name, result)]
    body = doc_block(rest or (prop.__doc__ if prop.__doc__ != doc else ""), indent + 4)
    out += body + [pad + "    ..."] if body else [pad + "    ..."]
    if prop.fset is not None:
        out += [pad + "@%s.setter" % name, pad + "def %s(self, value: %s) -> None: ..." % (name, result)]
    return out


def is_enum(cls):
    return hasattr(cls, "__members__") and hasattr(cls, "value")


def class_stub(name, cls):
    if issubclass(cls, BaseException):
        bases = ", ".join(b.__name__ for b in cls.__bases__)
        out = ["class %s(%s):" % (name, bases)]
        out += doc_block(cls.__doc__ or "", 4)
        out.append("    code: str")
        if name == "LoiterPlacementError":
            out += ["    reason: str", "    nearest_valid: Optional[Loiter]"]
        return out
    out = ["class %s(metaclass=_pybind11_type):" % name]
    out += doc_block(cls.__doc__ or "", 4)
    if is_enum(cls):
        for member in cls.__members__:
            out.append("    %s: ClassVar[%s]" % (member, name))
        out.append("    __members__: ClassVar[Dict[str, %s]]" % name)
        out += ["    def __init__(self, value: int) -> None: ...", "    @property",
                "    def value(self) -> int: ...", "    @property", "    def name(self) -> str: ...",
                "    def __int__(self) -> int: ...", "    def __index__(self) -> int: ..."]
        return out
    for attr, value in cls.__dict__.items():
        if attr.startswith("__") and attr not in ("__init__", "__eq__", "__iter__", "__len__", "__repr__"):
            continue
        if attr in ("__eq__",) and value is None:
            continue
        if isinstance(value, property):
            out += property_stub(attr, value, 4)
        elif isinstance(value, staticmethod):
            out += function_stub(attr, value.__func__, 4, static=True)
        elif callable(value):
            if attr == "__eq__":
                out.append("    def __eq__(self, other: object) -> bool: ...")
            elif attr == "__iter__":
                out.append("    def __iter__(self) -> Iterator[float]: ...")
            elif attr == "__len__":
                out.append("    def __len__(self) -> int: ...")
            elif attr == "__repr__":
                out.append("    def __repr__(self) -> str: ...")
            else:
                out += function_stub(attr, value, 4)
    return out


def stub(module):
    lines = ['"""%s"""' % "Type stub of safe_terrain_planner._core, written by python/tools/generate_stubs.py.",
             "", "from typing import Any, Callable, ClassVar, Dict, Iterator, List, Optional, Tuple, Union, overload", "",
             "import numpy", "import numpy.typing", "", "__version__: str", "",
             "# The metaclass of every pybind11 class (pybind11_builtins.pybind11_type); private to the stub.",
             "class _pybind11_type(type): ...", ""]
    names = sorted(n for n in dir(module) if not n.startswith("_"))
    classes = [n for n in names if inspect.isclass(getattr(module, n))]
    # Exceptions first (Error before its subclasses), then the other classes, then the functions.
    classes.sort(key=lambda n: (0 if n == "Error" else 1 if issubclass(getattr(module, n), BaseException) else 2, n))
    for name in classes:
        lines += class_stub(name, getattr(module, name)) + [""]
    for name in names:
        value = getattr(module, name)
        if not inspect.isclass(value) and callable(value):
            lines += function_stub(name, value, 0) + [""]
    return "\n".join(lines).rstrip() + "\n"


if __name__ == "__main__":
    import safe_terrain_planner._core as core

    sys.stdout.write(stub(core))
