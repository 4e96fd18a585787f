"""Fetch plotly.js's gl3d bundle, the one the report inlines, at the version plotly.py ships.

The report (``uavplan.html_report``) draws with scatter, scatter3d and mesh3d traces only;
plotly.js's partial bundle ``plotly.js-gl3d-dist-min`` holds those (and cone, isosurface,
streamtube, surface, volume) in 1.8 MB where plotly.py's full bundle takes 4.8 MB. The bundle
is taken from the npm registry with npm's own client, and written with its licence to
``src/uavplan/plotting/js/``::

    python scripts/plotly_bundle.py            # the version of the installed plotly.py
    python scripts/plotly_bundle.py --version 4.1.1

Run it after upgrading plotly.py; ``uavplan.html_report`` falls back to the full bundle (and
the tests say so) while the majors differ.
"""

from __future__ import annotations

import argparse
import subprocess
import tarfile
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGET = ROOT / "src" / "uavplan" / "plotting" / "js"
PACKAGE = "plotly.js-gl3d-dist-min"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--version", help="plotly.js version (default: plotly.py's)")
    args = parser.parse_args()
    if args.version is None:
        import plotly.offline

        args.version = plotly.offline.get_plotlyjs_version()
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run(
            ["npm", "pack", f"{PACKAGE}@{args.version}", "--pack-destination", tmp],
            check=True,
            cwd=tmp,
        )
        (tarball,) = Path(tmp).glob("*.tgz")
        with tarfile.open(tarball) as tar:
            for name in ("plotly-gl3d.min.js", "LICENSE"):
                member = tar.extractfile(f"package/{name}")
                assert member is not None, name
                (TARGET / name).write_bytes(member.read())
    print(f"{PACKAGE} {args.version} written to {TARGET}")


if __name__ == "__main__":
    main()
