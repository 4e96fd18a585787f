"""References to the package's own objects that the site does not document.

Docstrings refer to modules, functions and classes across the package (``:mod:`.cost_to_go```,
``:class:`~uavplan.solvers.result.Result```). Under nitpicky mode each such reference must
resolve. This extension, on Sphinx's ``missing-reference`` event, imports the object the
reference names (relative to the module and class it is written in, as Python's domain reads
it):

* if the object is documented on the site under another name (``uavplan.Result`` for
  ``uavplan.solvers.result.Result``), the reference links to that page;
* if it exists but is internal (not on the site), it is set as code, without a link;
* if no such object exists, the reference is left unresolved, and ``-n -W`` fails the build.

A bare name in a signature that no module or class around it holds (an annotation whose name
is imported for type checking only, ``zones: tuple[Zone, ...]``) is the package's one object
of that name, when it has exactly one, or else the one its page's object's module holds.
"""

from __future__ import annotations

import importlib
import inspect
import sys
from typing import Any

from docutils import nodes

PACKAGE = "uavplan"
_MISSING = object()


def _locate(name: str) -> Any:
    parts = name.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj: Any = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        for attr in parts[i:]:
            fields = getattr(obj, "__dataclass_fields__", {})
            if hasattr(obj, attr):
                obj = getattr(obj, attr)
            elif attr in fields or attr in getattr(obj, "__annotations__", {}):
                return ("field", obj, attr)  # a dataclass field or annotated attribute
            else:
                return _MISSING
        return obj
    return _MISSING


def _candidates(target: str, module: str | None, cls: str | None) -> list[str]:
    names: list[str] = []
    if target.startswith("."):
        base = module or PACKAGE
        stripped = target.lstrip(".")
        up = len(target) - len(stripped)
        pkg = base.rsplit(".", up - 1)[0] if up > 1 else base
        names += [f"{pkg}.{stripped}", f"{base.rsplit('.', 1)[0]}.{stripped}"]
        target = stripped
    if module and cls:
        names.append(f"{module}.{cls}.{target}")
    if module:
        names.append(f"{module}.{target}")
        names.append(f"{module.rsplit('.', 1)[0]}.{target}")
    names += [target, f"{PACKAGE}.{target}"]
    return names


def _defined_once(target: str) -> str | None:
    """The name of the package's one object called ``target`` (a bare name), or ``None``."""
    if "." in target:
        return None
    found: dict[int, str] = {}
    for name, module in list(sys.modules.items()):
        if (name == PACKAGE or name.startswith(PACKAGE + ".")) and hasattr(module, target):
            obj = getattr(module, target)
            if not inspect.ismodule(obj):
                found.setdefault(id(obj), f"{name}.{target}")
    return next(iter(found.values())) if len(found) == 1 else None


def _documented(env: Any) -> dict[int, str]:
    cache = getattr(env, "_package_refs_documented", None)
    if cache is None:
        cache = {}
        for name in env.get_domain("py").objects:
            obj = _locate(name)
            if inspect.ismodule(obj) or inspect.isclass(obj) or inspect.isroutine(obj):
                cache.setdefault(id(obj), name)
        env._package_refs_documented = cache
    return cache


def _missing_reference(app: Any, env: Any, node: Any, contnode: Any) -> Any:
    if node.get("refdomain") != "py":
        return None
    target = node["reftarget"]
    module, cls = node.get("py:module"), node.get("py:class")
    names = _candidates(target, module, cls)
    # a docstring's reference is read in the module (and class) it was written in
    written_in = str(node.source or "").partition("docstring of ")[2].split(".")
    names += [
        f"{'.'.join(written_in[:i])}.{target.lstrip('.')}" for i in range(len(written_in), 0, -1)
    ]
    # an autosummary page's signature is read in the module of the object the page documents
    page = _locate(str(node.get("refdoc", "")).rpartition("/")[2])
    home = page.__name__ if inspect.ismodule(page) else getattr(page, "__module__", None)
    if isinstance(home, str):
        names.append(f"{home}.{target}")
    once = _defined_once(target)
    for name in [*names, *([once] if once else [])]:
        if not (name.startswith(PACKAGE + ".") or name == PACKAGE):
            continue
        obj = _locate(name)
        if obj is _MISSING:
            continue
        if not isinstance(obj, tuple):
            documented = _documented(env).get(id(obj))
            if documented is not None and documented != target:
                domain = env.get_domain("py")
                found = domain.resolve_xref(
                    env, node["refdoc"], app.builder, node["reftype"], documented, node, contnode
                )
                if found is not None:
                    return found
        return nodes.literal(contnode.astext(), contnode.astext())
    return None


def setup(app: Any) -> dict[str, Any]:
    app.connect("missing-reference", _missing_reference)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
