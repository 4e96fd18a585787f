"""The methods page and solve's Parameters section are the registry's own text (they cannot
drift)."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_docs_methods_page_is_generated_from_the_registry(processes):
    """scripts/methods_table.py --check finds docs/methods.md, and the Parameters section of
    solve's docstring, equal to what it writes."""
    out = processes.run(
        [sys.executable, str(ROOT / "scripts" / "methods_table.py"), "--check"],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
