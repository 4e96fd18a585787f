"""The site's generated references cover the package: every command and every public name."""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import re
from pathlib import Path

import pytest

import uavplan
from uavplan.cli import COMMANDS

DOCS = Path(__file__).resolve().parent.parent / "docs"


def _cli_reference():
    spec = importlib.util.spec_from_file_location(
        "cli_reference", DOCS / "_ext" / "cli_reference.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_cli_reference_lists_every_command():
    """The CLI reference renders uavplan and every subcommand of COMMANDS, with its usage, and
    each subcommand of one that has them (``library list``, ``library get``, ...)."""
    sections = _cli_reference().sections()
    names = [name for name, _usage, _help in sections]
    assert names[0] == "uavplan"
    assert sorted(n for n in names[1:] if " " not in n) == sorted(COMMANDS)
    assert {"library list", "library get", "library score"} <= set(names)
    for name, usage, text in sections[1:]:
        words = len(name.split()) + 1
        assert usage.startswith(f"usage: uavplan {name}")
        assert usage.split()[1 : 1 + words] == text.split()[1 : 1 + words]


def test_cli_reference_page_uses_the_directive():
    """docs/cli.rst renders the parser (the directive), it does not retype it."""
    assert ".. uavplan-cli::" in (DOCS / "cli.rst").read_text(encoding="utf-8")


def test_every_public_name_has_an_api_entry():
    """Each name of uavplan.__all__ is listed in an autosummary of docs/api.rst."""
    text = (DOCS / "api.rst").read_text(encoding="utf-8")
    listed = set(re.findall(r"^   ([A-Za-z_][\w.]*)$", text, flags=re.M))
    missing = sorted(set(uavplan.__all__) - listed)
    assert not missing, f"not in docs/api.rst: {missing}"


def test_the_library_page_example_runs_as_shown(tmp_path, monkeypatch):
    """The Python example of docs/library.md runs as printed, in an empty folder, and its run
    file scores as the path the solver found."""
    text = (DOCS / "library.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert len(blocks) == 1
    monkeypatch.chdir(tmp_path)
    scope: dict[str, object] = {}
    exec(compile(blocks[0], str(DOCS / "library.md"), "exec"), scope)
    rows = scope["rows"]
    assert list(rows["status"]) == ["feasible"] * len(rows)  # type: ignore[index]
    assert (tmp_path / "my-runs" / "astar.json").is_file()


def _extension(name: str):
    spec = importlib.util.spec_from_file_location(name, DOCS / "_ext" / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _api_objects():
    """Every object docs/api.rst lists, by its name on the site."""
    out, module = {}, "uavplan"
    for line in (DOCS / "api.rst").read_text(encoding="utf-8").splitlines():
        current = re.match(r"\.\. currentmodule:: (\S+)", line)
        if current:
            module = current.group(1)
            continue
        entry = re.match(r"^   ([A-Za-z_][\w.]*)$", line)
        if not entry:
            continue
        *parents, name = f"{module}.{entry.group(1)}".split(".")
        out[f"{module}.{entry.group(1)}"] = getattr(
            importlib.import_module(".".join(parents)), name
        )
    return out


def test_every_public_attribute_of_a_documented_class_is_described():
    """Each public field of each class of the API reference (dataclass field, annotated
    attribute, enumeration member) has a description in its docstring, which the site lists
    with its annotation as the type."""
    pytest.importorskip("sphinx")
    typed = _extension("typed_attributes")
    classes = {k: v for k, v in _api_objects().items() if inspect.isclass(v)}
    assert len(classes) > 20
    missing = {
        name: typed.undocumented(cls, inspect.getdoc(cls).splitlines())
        for name, cls in classes.items()
    }
    assert not {k: v for k, v in missing.items() if v}


def test_result_front_and_runtime_are_typed_attributes():
    """The site's Attributes section of Result lists front and runtime with their types."""
    pytest.importorskip("sphinx")
    typed = _extension("typed_attributes")
    lines = typed.typed_attributes(uavplan.Result, inspect.getdoc(uavplan.Result).splitlines())
    assert "front : list[FrontPoint]" in lines and "runtime : float" in lines
    assert "corrections : int" in typed.typed_attributes(
        uavplan.FrontPoint, inspect.getdoc(uavplan.FrontPoint).splitlines()
    )
    assert lines.count("Attributes") == 1


def test_the_reference_shows_the_annotations():
    """docs/conf.py shows each signature's annotations (they are the types' one source)."""
    text = (DOCS / "conf.py").read_text(encoding="utf-8")
    assert re.search(r'^autodoc_typehints = "signature"$', text, flags=re.M)
    assert '"typed_attributes"' in text
