"""The command line with no-fly zones: solve, certificates and verify, check, convert, and a bad
zone line."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from uavplan.model import load
from uavplan.model.zones import Cylinder, Sphere, ZoneSet, zone_to_dict


@pytest.fixture
def zoned(run_cli):
    """A generated 60 km instance with 30 zones in z.csv, solved with a certificate c.json."""
    ran = run_cli(
        "generate", "--area-km", 60, "--seed", 1, "--zones", 30, "--zone-radius", 2000, 6000,
        "-o", "z.csv", "--quiet",
    )  # fmt: skip
    assert ran.code == 0
    ran = run_cli("solve", "z.csv", "--certificate", "c.json", "--quiet")
    assert ran.code == 0
    return ran.folder


def crossing(folder):
    """A zone of z.csv (its number and a copy with a larger radius) that the certified path
    enters when widened, and that holds neither A nor B."""
    inst = load(folder / "z.csv")
    path = json.loads((folder / "c.json").read_text())["front"][0]["path"]
    rows = [inst.row_of(p) for p in path]
    p, q = inst.coords[rows[:-1]], inst.coords[rows[1:]]
    for k, zone in enumerate(inst.zones):
        if not isinstance(zone, (Sphere, Cylinder)):
            continue
        for factor in (1.1, 1.25, 1.5, 2.0, 3.0):
            wider = replace(zone, radius=zone.radius * factor)
            if any(wider.contains(inst.coords[r]) for r in (inst.start, inst.end)):
                break
            if ZoneSet((wider,)).blocked(p, q).any():
                return k, zone, wider
    raise AssertionError("no zone widens onto the path")


def test_a_certificate_with_zones_verifies(run_cli, zoned):
    """The certificate lists the instance's zones, and verify accepts it (exit 0)."""
    doc = json.loads((zoned / "c.json").read_text())
    inst = load(zoned / "z.csv")
    assert doc["instance"]["zones"] == [zone_to_dict(z) for z in inst.zones]
    assert len(doc["instance"]["zones"]) == 30
    ran = run_cli("verify", "c.json")
    assert (ran.code, ran.err) == (0, "") and ran.out.endswith(
        "certificate: every checked claim holds; not checked: optimality (run with --resolve)\n"
    )


def test_a_tampered_zone_in_the_certificate_is_refused(run_cli, zoned):
    """A certificate whose zone was widened onto its path fails verify with exit 1, naming
    the zone."""
    k, _, wider = crossing(zoned)
    doc = json.loads((zoned / "c.json").read_text())
    doc["instance"]["zones"][k]["radius"] = wider.radius
    (zoned / "bad.json").write_text(json.dumps(doc))
    ran = run_cli("verify", "bad.json")
    assert ran.code == 1 and ran.err == ""
    assert (
        f"FAILED: instance: the certificate's no-fly zones are not the instance's: zone {k} "
        in (ran.out)
    )
    doc["instance"]["zones"].pop()
    (zoned / "bad.json").write_text(json.dumps(doc))
    ran = run_cli("verify", "bad.json")
    assert ran.code == 1 and "29 zones listed, the instance has 30" in ran.out


def test_a_certificate_with_an_impossible_zone_is_malformed(run_cli, zoned):
    """A zone no instance could hold (a negative radius) makes the certificate malformed:
    exit 2, one line naming the file, the zone and the field."""
    doc = json.loads((zoned / "c.json").read_text())
    k = next(i for i, z in enumerate(doc["instance"]["zones"]) if "radius" in z)
    doc["instance"]["zones"][k]["radius"] = -1.0
    (zoned / "bad.json").write_text(json.dumps(doc))
    ran = run_cli("verify", "bad.json")
    assert (ran.code, ran.out) == (2, "")
    assert ran.err == (
        f"uavplan: error: bad.json: field instance.zones[{k}]: field 'radius': must be "
        "positive, got -1.0\n"
    )


def test_a_tampered_zone_in_the_instance_is_refused(run_cli, zoned):
    """An instance file whose zone was widened onto the certified path fails verify against
    the certificate with exit 1, naming the zone, and check then names the zone the path
    enters (exit 1)."""
    k, zone, wider = crossing(zoned)
    text = (zoned / "z.csv").read_text()
    old = f"radius = {zone.radius!r}"
    assert text.count(old) == 1
    (zoned / "wide.csv").write_text(text.replace(old, f"radius = {wider.radius!r}"))
    ran = run_cli("verify", "c.json", "wide.csv")
    assert ran.code == 1 and ran.err == ""
    assert "its no-fly zones are not those certified: zone " in ran.out
    path = json.loads((zoned / "c.json").read_text())["front"][0]["path"]
    ran = run_cli("check", "wide.csv", "--path", ",".join(map(str, path)))
    assert ran.code == 1 and "INFEASIBLE" in ran.out and "enters no-fly zone" in ran.out
    assert run_cli("check", "z.csv", "--path", ",".join(map(str, path))).code == 0


def test_check_names_the_zone_a_path_enters(run_cli, zoned):
    """check: a path whose leg enters a zone exits 1 and names the zone, in the report and in
    --json."""
    inst = load(zoned / "z.csv")
    open_arcs, arcs = inst.open_arcs, inst.arcs
    kept = set(zip(arcs.tails.tolist(), arcs.heads.tolist()))
    a, b = next(
        (a, b)
        for a, b in zip(open_arcs.tails.tolist(), open_arcs.heads.tolist())
        if (a, b) not in kept and a == inst.start
    )
    k = int(inst.zone_set.first_blocking(inst.coords[a], inst.coords[b])[0])
    ids = inst.ids_of([a, b, inst.end])
    ran = run_cli("check", "z.csv", "--path", ",".join(map(str, ids)), "--json")
    assert ran.code == 1
    first = ran.json()["violations"][0]
    assert first.startswith(f"the leg {ids[0]} -> {ids[1]} enters no-fly zone {k}: ")
    assert inst.zones[k].describe() in first


@pytest.mark.parametrize(
    ("old", "new", "field"),
    [
        ('shape = "box"', 'shape = "cone"', "shape"),
        (
            '# zone = {shape = "cylinder"',
            '# zone = {shape = "cylinder", bottom = 5.0, top = 5.0',
            "top",
        ),
        ('shape = "sphere", x', 'shape = "sphere", colour = 1.0, x', "colour"),
        ('shape = "sphere", x', 'shape = "sphere", y = 1.0, x', "zone"),  # a duplicate key
        (", y = ", "e300, y = ", "x"),  # x beyond the accepted coordinates
        ('# zone = {shape = "box"', '# zone = {shape = "box",', "zone"),  # not TOML
    ],
)
def test_a_bad_zone_line_exits_2_naming_file_row_and_field(run_cli, zoned, old, new, field):
    """A bad zone line exits 2 with one line on stderr naming the file, the row and the field,
    for solve and check alike, and nothing is written."""
    lines = (zoned / "z.csv").read_text().splitlines(keepends=True)
    row = next(i for i, line in enumerate(lines, start=1) if old in line)
    lines[row - 1] = lines[row - 1].replace(old, new, 1)
    (zoned / "bad.csv").write_text("".join(lines))
    for args in (
        ("solve", "bad.csv", "--certificate", "new.json"),
        ("check", "bad.csv", "--path", "0"),
    ):
        ran = run_cli(*args)
        assert ran.code == 2 and ran.out == ""
        assert ran.err.startswith(f"uavplan: error: bad.csv: row {row}: field '{field}': ")
        assert ran.err.count("\n") == 1
        assert "new.json" not in ran.written()


def test_convert_keeps_the_zones(run_cli, zoned):
    """convert writes the own format with every zone line, to a file and to standard output."""
    ran = run_cli("convert", "z.csv", "-o", "copy.csv", "--quiet")
    assert ran.code == 0
    assert load(zoned / "copy.csv") == load(zoned / "z.csv")
    assert (zoned / "copy.csv").read_text() == (zoned / "z.csv").read_text()
    ran = run_cli("convert", "z.csv", "-o", "-")
    assert ran.code == 0 and ran.out == (zoned / "z.csv").read_text()
    assert ran.out.count("# zone = {") == 30
