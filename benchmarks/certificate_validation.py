"""What checking a certificate against its schema costs, by each validator, in one run.

A certificate of data set 1 (``uavplan solve dataset1 --certificate``) is checked against
``certificate.schema.json`` in a new interpreter per run, the package's certificate module
imported first (outside the timing, as every command has it), then timed: the import of the
validator, its set-up for the schema and the check of the document, wall and CPU. Each row
runs ``--repeat`` times after one discarded run; the table gives the best and the median wall
time, the best CPU time, ``jsonschema / row`` (the ratio of the best CPU times against the
first row, the validation every certificate paid before the schema walk), whether jsonschema
was imported, and the row's verdicts: on the real certificate (admitted), and on the same
certificate with ``instance.turning`` set to ``5``, which the schema refuses (``"type":
["object", "null"]`` beside its ``$ref``: draft 2020-12 applies both):

    .venv/bin/python benchmarks/certificate_validation.py [--repeat 7] [--csv FILE]

Rows: jsonschema's ``Draft202012Validator`` (the reference implementation of the schema's
draft); fastjsonschema (compiles the schema to Python; skipped when not installed), the
well-kept alternative considered; the schema walk (``solvers/certificates/schema_walk.py``,
what :func:`~uavplan.solvers.certificates.certificate.validate` decides by); a refused
document through ``validate``, which hands it to jsonschema to name the field at fault.
``import jsonschema`` alone is the last row. The machine is shared: the load average is
printed with the table, and only the ratios of one run carry over.
"""

from __future__ import annotations

import argparse
import importlib.metadata
import importlib.util
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd
from common import report

PRELUDE = """
import json, sys, time
import uavplan.solvers.certificates.certificate as cert
schema_path, document_path = sys.argv[1], sys.argv[2]
document = json.loads(open(document_path, encoding="utf-8").read())
tampered = json.loads(json.dumps(document))
tampered["instance"]["turning"] = 5
loaded_before = "jsonschema" in sys.modules
cpu, wall = time.process_time(), time.perf_counter()
"""
"""Run first in every child: the package's certificate module, the documents, the clocks."""

CODA = """
cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
print(json.dumps({"cpu": cpu, "wall": wall, "admits": admits, "refuses": refuses,
                  "jsonschema": "jsonschema" in sys.modules, "before": loaded_before}))
"""

ROWS = {
    "jsonschema Draft202012Validator": """
import jsonschema
validator = jsonschema.Draft202012Validator(json.loads(open(schema_path).read()))
admits, refuses = validator.is_valid(document), not validator.is_valid(tampered)
""",
    "fastjsonschema (compiled)": """
import fastjsonschema
check = fastjsonschema.compile(json.loads(open(schema_path).read()), use_formats=False)
def ok(doc):
    try:
        check(doc)
        return True
    except fastjsonschema.JsonSchemaValueException:
        return False
admits, refuses = ok(document), not ok(tampered)
""",
    "schema walk (validate: admitted)": """
from uavplan.solvers.certificates.schema_walk import conforms
cert.validate(document, "c.json")
admits, refuses = True, not conforms(tampered, cert._schema())
""",
    "schema walk + jsonschema (validate: refused, field named)": """
try:
    cert.validate(tampered, "c.json")
    refuses = False
except cert.CertificateError as exc:
    refuses = "field instance.turning" in str(exc)
admits = True
""",
    "import jsonschema": """
import jsonschema
admits = refuses = None
""",
}
"""What the table calls each row -> the code timed in the child."""


def _runs(code: str, argv: list[str], repeat: int) -> list[dict]:
    """The child's measurements of ``repeat`` runs, after one discarded run."""
    out = []
    for i in range(repeat + 1):
        done = subprocess.run(
            [sys.executable, "-c", PRELUDE + code + CODA, *argv],
            check=True,
            capture_output=True,
            text=True,
        )
        if i:
            out.append(json.loads(done.stdout.splitlines()[-1]))
    return out


def _versions() -> str:
    """The validators' versions, and whether jsonschema's slowest optional format checker
    (rfc3987-syntax, which Jupyter brings) is installed."""
    out = []
    for name in ("jsonschema", "fastjsonschema", "rfc3987-syntax"):
        try:
            out.append(f"{name} {importlib.metadata.version(name)}")
        except importlib.metadata.PackageNotFoundError:
            out.append(f"{name} not installed")
    return ", ".join(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7, help="runs of each (default 7)")
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    from uavplan.solvers.certificates.certificate import SCHEMA_PATH

    load = os.getloadavg()[0]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        document = Path(tmp) / "c.json"
        subprocess.run(
            [sys.executable, "-m", "uavplan", "solve", "dataset1", "--quiet"]
            + ["--certificate", str(document)],
            check=True,
        )
        argv = [str(SCHEMA_PATH), str(document)]
        base = None
        for label, code in ROWS.items():
            if "fastjsonschema" in code and importlib.util.find_spec("fastjsonschema") is None:
                rows.append({"validator": f"{label}: not installed"})
                continue
            runs = _runs(code, argv, args.repeat)
            assert not any(r["before"] for r in runs), "jsonschema was loaded by the prelude"
            cpu = min(r["cpu"] for r in runs)
            base = cpu if base is None else base
            rows.append(
                {
                    "validator": label,
                    "best_s": min(r["wall"] for r in runs),
                    "median_s": statistics.median(r["wall"] for r in runs),
                    "cpu_s": cpu,
                    "jsonschema / row": base / cpu,
                    "jsonschema imported": runs[0]["jsonschema"],
                    "admits the certificate": runs[0]["admits"],
                    "refuses turning = 5": runs[0]["refuses"],
                }
            )
            print(rows[-1], flush=True)
    print(
        f"best and median of {args.repeat} runs each, after the package's certificate module "
        f"was imported; load average {load:.2f} at the start, {os.getloadavg()[0]:.2f} at "
        f"the end; {_versions()}"
    )
    report(pd.DataFrame(rows), args.csv)


if __name__ == "__main__":
    main()
