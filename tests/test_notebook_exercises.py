"""Each teaching notebook is numbered and ends with exercises whose solutions are hidden and assert.

The solutions run with the notebooks (``tests/test_notebooks.py``); this file keeps their shape:
an ``## Exercises`` section last in every notebook, two to four ``### Exercise n.k`` tasks, each
followed by solution cells that the site folds away (the ``hide-cell`` tag myst-nb honours, and
Jupyter's own ``source_hidden``) and that check their answer with an ``assert``. The course page
``docs/teaching.md`` lists every exercise by its title.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
TEACHING = ROOT / "docs" / "teaching.md"
EXERCISE = re.compile(r"^### Exercise (\d+)\.(\d+) · (\S.*)$")
HIDING_TAG = "hide-cell"


def _number(path: Path) -> int:
    return int(path.name.split("-", 1)[0])


def _exercise_cells(path: Path) -> list[nbformat.NotebookNode]:
    """The cells from the ``## Exercises`` heading to the end (empty if there is none)."""
    cells = nbformat.read(path, as_version=4).cells
    starts = [
        i
        for i, cell in enumerate(cells)
        if cell.cell_type == "markdown" and cell.source.startswith("## Exercises")
    ]
    return cells[starts[0] :] if starts else []


def _exercises(path: Path) -> list[tuple[str, list[nbformat.NotebookNode]]]:
    """Each exercise's heading line and the solution cells below it."""
    out: list[tuple[str, list[nbformat.NotebookNode]]] = []
    for cell in _exercise_cells(path)[1:]:
        if cell.cell_type == "markdown":
            first = cell.source.splitlines()[0] if cell.source else ""
            if first.startswith("### Exercise"):
                out.append((first, []))
        elif cell.cell_type == "code":
            assert out, f"{path.name}: a code cell before the first exercise of the section"
            out[-1][1].append(cell)
    return out


def _asserts(source: str) -> int:
    """The ``assert`` statements and ``assert_*`` calls (numpy.testing) in a cell's code."""
    code = "\n".join(line for line in source.splitlines() if not line.lstrip().startswith("%"))
    count = 0
    for node in ast.walk(ast.parse(code)):
        if isinstance(node, ast.Assert):
            count += 1
        elif isinstance(node, ast.Call):
            name = getattr(node.func, "attr", getattr(node.func, "id", ""))
            count += name.startswith("assert")
    return count


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_title_is_numbered(path):
    """The notebook's title is ``# n · ...`` with n the number its file name starts with."""
    first = nbformat.read(path, as_version=4).cells[0]
    title = first.source.splitlines()[0]
    assert first.cell_type == "markdown" and title.startswith(f"# {_number(path)} · "), title


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_ends_with_two_to_four_exercises(path):
    """One ``## Exercises`` section, the notebook's last; in it 2-4 exercises numbered n.1, n.2,
    ... under headings ``### Exercise n.k · title``, each with at least one solution cell."""
    cells = nbformat.read(path, as_version=4).cells
    section = _exercise_cells(path)
    assert section, f"{path.name}: no '## Exercises' section"
    later = [c.source for c in section[1:] if c.cell_type == "markdown"]
    assert not any(re.search(r"^#{1,2} ", s, flags=re.M) for s in later), path.name
    assert sum(c.source.startswith("## Exercises") for c in cells) == 1
    exercises = _exercises(path)
    assert 2 <= len(exercises) <= 4, f"{path.name}: {len(exercises)} exercises"
    for k, (heading, solutions) in enumerate(exercises, start=1):
        match = EXERCISE.match(heading)
        assert match, f"{path.name}: heading {heading!r} is not '### Exercise n.k · title'"
        assert (int(match[1]), int(match[2])) == (_number(path), k), heading
        assert solutions, f"{path.name}: {heading!r} has no solution cell"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_solutions_are_hidden_and_assert(path):
    """Every code cell of the section is hidden on the site (``hide-cell``) and in Jupyter
    (``source_hidden``), and every exercise's solution asserts its answer."""
    for heading, solutions in _exercises(path):
        for cell in solutions:
            assert HIDING_TAG in cell.metadata.get("tags", []), f"{path.name}: {heading}"
            assert cell.metadata.get("jupyter", {}).get("source_hidden") is True, heading
        assert sum(_asserts(cell.source) for cell in solutions) > 0, f"{path.name}: {heading}"


def test_teaching_page_lists_every_exercise():
    """docs/teaching.md names each notebook and the title of each of its exercises, and the
    notebook pages link to it."""
    text = TEACHING.read_text(encoding="utf-8")
    for path in NOTEBOOKS:
        assert f"notebooks/{path.stem}" in text, path.stem
        for heading, _ in _exercises(path):
            match = EXERCISE.match(heading)
            assert match and f"{match[1]}.{match[2]} · {match[3]}" in text, heading
    assert "teaching.md" in (ROOT / "docs" / "notebooks.md").read_text(encoding="utf-8")
    readme = (ROOT / "notebooks" / "README.md").read_text(encoding="utf-8")
    assert "docs/teaching.md" in readme


def test_the_checks_see_a_missing_assertion():
    """The assertion counter counts asserts and assert_* calls, and nothing else."""
    assert _asserts("x = 1\nprint(x)") == 0
    assert _asserts("%matplotlib inline\nassert 1 == 1") == 1
    assert _asserts("np.testing.assert_allclose(1, 1)\nif x:\n    assert x") == 2
