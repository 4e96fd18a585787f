"""The site's generated references cover the package: every command and every public name;
and the site's browser check sees an equation left untypeset."""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import json
import re
from pathlib import Path

import browser
import pytest

import uavplan
from uavplan.cli import COMMANDS

DOCS = Path(__file__).resolve().parent.parent / "docs"
NO_BROWSER = browser.missing()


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


def _page(tmp_path: Path, body: str, head: str = "") -> Path:
    page = tmp_path / "page.html"
    page.write_text(f"<!DOCTYPE html><html><head>{head}</head><body>{body}</body></html>")
    return page


@pytest.mark.skipif(NO_BROWSER is not None, reason=str(NO_BROWSER))
def test_the_browser_check_sees_raw_delimiters(tmp_path):
    """A page whose TeX no MathJax typeset fails: each raw \\(, \\[ and $$ of its text is
    named, and so is the equation Sphinx wrote; the same delimiters in code do not count."""
    page = _page(
        tmp_path,
        r"<p>arrive with \(v \le \alpha_1\)</p><p>then \[h := 0\]</p><p>and $$v < \theta$$</p>"
        r'<p><span class="math notranslate nohighlight">\(h \le \beta_2\)</span></p>'
        r"<pre>\(in a code block\) $$</pre><p><code>\[inline code\]</code></p>",
    )
    errors = browser.check_page(page)
    raw = [e for e in errors if e.startswith("raw TeX delimiter")]
    assert len(raw) == 4, errors
    for words in (r"\\(v \\le", r"\\[h := 0", "$$v <", r"\\(h \\le"):
        assert any(words in e for e in raw), (words, raw)
    assert "1 of 1 equations not typeset" in " | ".join(errors)
    assert not any("code" in e for e in raw)


@pytest.mark.skipif(NO_BROWSER is not None, reason=str(NO_BROWSER))
@pytest.mark.skipif(
    importlib.util.find_spec("sphinx-mathjax-offline") is None,
    reason="the site's MathJax is not installed (pip install -e '.[docs]')",
)
def test_the_browser_check_passes_typeset_equations(tmp_path):
    """The same equations typeset by the MathJax the site ships, with the site's configuration,
    leave nothing raw: the page is clean and both equations are counted."""
    spec = importlib.util.spec_from_file_location("site_conf", DOCS / "conf.py")
    assert spec is not None and spec.loader is not None
    conf = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(conf)
    script = conf.MATHJAX / conf.mathjax_path
    head = (
        f"<script>window.MathJax = {json.dumps(conf.mathjax3_config)}</script>"
        f'<script defer src="{script.as_uri()}"></script>'
    )
    page = _page(
        tmp_path,
        '<section class="tex2jax_ignore mathjax_ignore"><p>arrive with '
        r'<span class="math notranslate nohighlight">\(v \le \alpha_1\)</span></p>'
        r'<div class="math notranslate nohighlight">\[h \le \beta_2\]</div>'
        "<p>a price in dollars, $5, is no delimiter</p>"
        r"<pre>\(in a code block\) $$</pre></section>",
        head,
    )
    with browser.opened(page) as (loaded, errors):
        found = browser.inspected(loaded)
    assert errors + found["problems"] == []
    assert found["equations"] == 2
