"""Tests of ``uavplan solve`` where rounding alone separates two routes: certify proves one
front, under the package's one definition of it, and ends in exit 0."""

THREE = """\
784,-9741.107899479553,2019.9861102988489,8490.989374116512,-1,0
452,-13063.660254983064,-350.3829364468529,7431.3652224569305,1,0
317,-23031.317321493592,-7461.490076683958,4252.492767478184,2,0
"""
"""A contest file whose point 452 lies on the segment A-B to within rounding: the path through
it is two ulps shorter than the direct one."""

PARAMETERS = (
    "--alpha1=29.44214570361211",
    "--alpha2=55.59025108955108",
    "--beta1=43.345189004219485",
    "--beta2=61.85993162979715",
    "--theta=38.67643617623576",
    "--delta=0.0017958356078170829",
)


def test_a_correction_two_ulps_shorter_is_no_front_point(run_cli, tmp_path):
    """certify on the three-point file: exit 0, one point (the direct flight), both methods."""
    (tmp_path / "three.csv").write_text(THREE)
    ran = run_cli("solve", "three.csv", *PARAMETERS, "--method", "certify", "--json", "--quiet")
    assert ran.code == 0, ran.err
    data = ran.json()
    assert data["status"] == "optimal"
    assert [(p["corrections"], p["path"]) for p in data["front"]] == [(0, [784, 317])]
    assert data["front"][0]["proved_by"] == ["label", "milp"]


def test_every_exact_method_finds_the_same_one_point(run_cli, tmp_path):
    """label and milp alone, and certify of Problems 2 and 3 (prob1), keep only the direct
    flight: the route through 452 buys nothing beyond the tolerance."""
    (tmp_path / "three.csv").write_text(THREE)
    runs = [
        ("--method", "label"),
        ("--method", "milp"),
        ("--method", "milp", "--formulation", "big-m"),
        ("--problem", "2", "--method", "certify"),
        ("--problem", "3", "--objective", "prob1", "--method", "certify"),
    ]
    for extra in runs:
        ran = run_cli("solve", "three.csv", *PARAMETERS, *extra, "--json", "--quiet")
        assert ran.code == 0, (extra, ran.err)
        assert [p["corrections"] for p in ran.json()["front"]] == [0], extra
