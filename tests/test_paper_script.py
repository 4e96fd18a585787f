"""The paper-audit script runs from the command line, draws its figure and writes its CSVs."""

import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
CSVS = ["paper_tables", "paper_table4", "paper_table5", "paper_fig14", "paper_fig14_claims"]


def test_paper_script_reports_every_table(tmp_path, processes):
    """paper.py prints Tables 2-5, Fig. 14 and its claims, writes the figure and one CSV per
    table, and the CSV of Tables 2 and 3 carries the checker's verdicts."""
    figure = tmp_path / "fig14.png"
    out = processes.run(
        [sys.executable, str(ROOT / "benchmarks" / "paper.py"), "--seeds", "2",
         "--generations", "15", "--models", "geometric", "--figure", str(figure),
         "--out", str(tmp_path / "data")],
        capture_output=True, text=True,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    assert figure.stat().st_size > 10_000
    for title in ("Tables 2 and 3", "Table 4", "Table 5", "Fig. 14", "Fig. 14's claims"):
        assert title in out.stdout
    tables = {name: pd.read_csv(tmp_path / "data" / f"{name}.csv") for name in CSVS}
    paths = tables["paper_tables"]
    assert set(paths["table"]) == {"Table 2", "Table 3"}
    assert set(paths["verdict"]) == {"feasible", "infeasible"}
    assert len(tables["paper_fig14_claims"]) == 3
