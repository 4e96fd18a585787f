"""Tests of solve's Parameters section: the registry's text, one entry per keyword."""

import inspect
import re

import uavplan
from uavplan.solvers.pipeline import docstring
from uavplan.solvers.pipeline.accepts import OneOf
from uavplan.solvers.pipeline.options import OPTIONS

KEYWORDS = list(inspect.signature(uavplan.solve).parameters)


def _section() -> str:
    doc = inspect.cleandoc(uavplan.solve.__doc__)
    start = doc.index("Parameters\n----------\n")
    return doc[start : doc.index("\nReturns\n", start)] + "\n"


def _entries() -> dict[str, tuple[str, str]]:
    """Keyword -> (type, description) of each entry of the docstring's section."""
    found = re.findall(r"^(\w+) : (.+)\n((?:    .+\n)+)", _section(), flags=re.M)
    return {name: (kind, " ".join(desc.split())) for name, kind, desc in found}


def test_the_docstring_holds_the_section_the_registry_writes():
    """solve's Parameters section is, to the character, what the registry generates."""
    assert _section() == docstring.parameters(KEYWORDS)


def test_every_keyword_has_an_entry_in_signature_order():
    """Each keyword of the signature has one entry, in the signature's order."""
    assert list(_entries()) == KEYWORDS


def test_each_option_entry_states_type_values_and_default():
    """An option's entry gives its declared type (or its choices), the values its check
    accepts, and its default ('optional' when the method computes it)."""
    entries = _entries()
    for name, option in OPTIONS.items():
        kind, text = entries[name]
        if isinstance(option.check, OneOf):
            assert kind.startswith("{" + ", ".join(map(repr, option.check.choices)) + "}")
        else:
            assert kind.startswith(option.check.annotation)
            assert f"Accepted: {option.check.values()}." in text
        default = "optional" if option.default is None else f"default {option.default!r}"
        assert kind.endswith(default), (name, kind)
        assert "Taken by" in text or "Every method takes it" in text, name


def test_each_option_is_annotated_in_the_signature_as_declared():
    """solve's annotation of each option is its declaration's type, or None."""
    hints = uavplan.solve.__annotations__
    for name, option in OPTIONS.items():
        assert hints[name] == f"{option.check.annotation} | None", name


def test_every_line_fits_the_line_length():
    """No generated line is longer than the project's line length, indent included."""
    for line in docstring.parameters(KEYWORDS).splitlines():
        assert docstring.INDENT + len(line) <= docstring.WIDTH, line
