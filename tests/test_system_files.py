"""System files (basinviz.systems.files): the text form with header lines, the JSON forms of the web
app and the server, overrides, and errors with file:line:col."""
from __future__ import annotations

import base64
import io
import json
import urllib.parse
from pathlib import Path

import pytest
from hypothesis import assume, given, settings, strategies as st

from basinviz import systems
from basinviz.systems import SpecError
from basinviz.systems.files import SystemFileError, load_system, override, read_system, system_text

DATA = Path(__file__).parent / "data"
WELL = (DATA / "double_well.txt").read_text()


def link(state: dict) -> str:
    """What the web app's "Copy link" writes: btoa(encodeURIComponent(JSON.stringify(state)))."""
    enc = urllib.parse.quote(json.dumps(state, separators=(",", ":")), safe="-_.!~*'()")
    return "http://127.0.0.1:8000/#s=" + base64.b64encode(enc.encode()).decode()


def test_text_form_header_lines_carry_kind_params_domain_settings():
    s = read_system(WELL, where="double_well.txt")
    assert (s.name, s.kind, s.variables) == ("double_well", "flow", ("x", "y", "z"))
    assert s.param_names == ("d",) and s.params[0].lo == 0 and s.params[0].hi == 2 and s.param_values == {"d": 0.5}
    assert s.domain == ((-2, -2, -2), (2, 2, 2)) and s.settings.dt == 0.02
    assert s.equations == ("y", "x - x**3 - d*y", "-z")
    # without headers: a map on the web editor's default domain, named after the file
    plain = read_system("x' = -x/2\ny' = y/3\nz' = 0.1*z\n", where="p.txt", name="p")
    assert (plain.name, plain.kind, plain.domain) == ("p", "map", ((-1.5,) * 3, (1.5,) * 3))


def test_every_builtin_round_trips_through_its_system_text():
    for name in systems.list_systems():
        spec = systems.system(name)
        assert read_system(system_text(spec)).hash == spec.hash, name


@settings(max_examples=60, deadline=None)
@given(v=st.floats(0, 2, allow_nan=False), lo=st.floats(-1e6, 1e6, allow_nan=False),
       ext=st.floats(1e-3, 1e6, allow_nan=False), tol=st.floats(1e-12, 1e-2), it=st.integers(1, 10**7))
def test_system_text_round_trip_keeps_every_number(v, lo, ext, tol, it):
    assume(ext >= 1e-6 * (abs(lo) + 2 * ext + 1))  # a usable extent (systems.spec.check_domain)
    spec = read_system(WELL).with_params(d=v).with_domain((lo, lo - 1, lo), (lo + ext, lo + ext, lo + 2 * ext))
    spec = spec.with_settings(tol=tol, max_iter=it, admissible=((-9.5, -9.5, -9.5), (9.25, 9.25, 9.25)))
    back = read_system(system_text(spec))
    assert back.hash == spec.hash and [(p.name, p.lo, p.hi) for p in back.params] == [(p.name, p.lo, p.hi)
                                                                                      for p in spec.params]


@pytest.mark.parametrize("text, line, col, needle", [
    ("# kind: flow\nx' = y\ny' = x - x**3 - q*y\nz' = -z\n", 3, 17, "unknown name 'q'"),
    ("# kind: flo\nx' = y\n", 1, 9, "must be one of map, flow, field"),
    ("# domain: 1 0 0 0 1 1\nx' = y\ny' = x\nz' = z\n", 1, 11, "lo must be < hi"),
    ("# domain: -1 -1 -1 1 1\nx' = y\n", 1, 11, "needs 6 numbers, got 5"),
    ("\n# param a = zz\nx' = a\ny' = x\nz' = z\n", 2, 13, "'zz' is not a number"),
    ("# param a = 3 in [0, 1]\nx' = a\ny' = x\nz' = z\n", 1, 9, "outside [0.0, 1.0]"),
    ("# param a = 1\n# param a = 2\nx' = a\ny' = x\nz' = z\n", 2, 9, "declared twice"),
    ("# variables: p q\nx' = y\n", 1, 14, "needs three names"),
    ("# set max_iter = 2.5\nx' = y\ny' = x\nz' = z\n", 1, 7, "max_iter must be a positive integer"),
    ("x' = y\ny' = x +\nz' = z\n", 2, None, "syntax error"),
    ("x' = y\nw' = x\nz' = z\n", 2, 1, "unknown state variable 'w'"),
    ("x' = y\ny' = __import__('os')\nz' = z\n", 2, 6, "not allowed"),
])
def test_bad_text_files_name_the_line_and_column(text, line, col, needle):
    with pytest.raises(SystemFileError) as ei:
        read_system(text, where="my.txt")
    e = ei.value
    assert needle in str(e) and e.line == line and (col is None or e.col == col), str(e)
    assert str(e).startswith(f"my.txt:{line}:" if col is None else f"my.txt:{line}:{col}: ")


def test_json_forms_of_the_web_app_and_the_server():
    eq = "x' = x + h*(x - x**3 - a*y)\ny' = y + h*(y - y**3 - a*z)\nz' = z + h*(z - z**3 - a*x)"
    ref = systems.system_from_expressions(eq, kind="map", params={"h": 0.3, "a": 0.2},
                                          domain=((-1.5,) * 3, (1.5,) * 3))
    # the server's custom object, and inside a start message (settings apply)
    custom = {"kind": "map", "equations": eq, "params": {"h": 0.3, "a": 0.2}, "domain": [[-1.5] * 3, [1.5] * 3]}
    assert read_system(json.dumps(custom)).hash == ref.hash
    start = {"type": "start", "custom": custom, "settings": {"max_iter": 500}}
    assert read_system(json.dumps(start)).hash == ref.with_settings(max_iter=500).hash
    # the web app's link state, as JSON and as the Copy-link URL itself
    state = {"mode": "custom", "system": "game3d", "custom": {"eq": eq, "params": "h = 0.3, a = 0.2", "kind": "map"},
             "customDomain": [[-1.5] * 3, [1.5] * 3], "classifier": {"max_iter": 500}, "cam": [1, 2, 3, 0, 0, 0]}
    assert read_system(json.dumps(state)).hash == ref.with_settings(max_iter=500).hash
    pad = next(i for i in range(10000) if "+" in link({**state, "pad": "~" * i}))  # base64 '+' must survive
    assert read_system(link({**state, "pad": "~" * pad})).hash == ref.with_settings(max_iter=500).hash
    # a built-in in the link, and a SystemSpec JSON
    b = read_system(link({"mode": "builtin", "system": "lorenz", "params": {"rho": 28}, "domain": None}))
    assert b.hash == systems.system("lorenz", rho=28).hash
    assert read_system(systems.system("thomas").to_json()).hash == systems.system("thomas").hash


@pytest.mark.parametrize("text, needle, line, col", [
    ('{"kind": "flow",\n "equations": 3\n', "malformed JSON", 3, 1),
    ('{"kind": "flow", "equations": 3}', 'expected "equations"', None, None),
    ('{"kind": "map", "equations": "x\' = y\\ny\' = x +\\nz\' = z"}', "syntax error", 2, None),
    ('{"mode": "custom", "custom": {"eq": "x\' = y", "params": "h = zero"}}', "cannot read", None, None),
    ('{"type": "start", "system": "nosuch"}', "unknown system", None, None),
    ('{"type": "start", "system": "game3d", "params": {"mu": 99}}', "outside its range", None, None),
])
def test_bad_json_files_are_clear(text, needle, line, col):
    with pytest.raises(SystemFileError) as ei:
        read_system(text, where="s.json")
    assert needle in str(ei.value) and ei.value.line == line and (col is None or ei.value.col == col)


def test_overrides_set_and_check_kind_params_domain():
    s = read_system(WELL, kind="map", params={"d": 1.5}, domain=((-1, -1, -1), (1, 1, 1)))
    assert s.kind == "map" and s.param_values == {"d": 1.5} and s.domain == ((-1,) * 3, (1,) * 3)
    # a --param name the expressions use becomes a parameter of a text file; others are unknown
    t = read_system("x' = y\ny' = -k*x\nz' = -z\n", params={"k": 2.0})
    assert t.param_values == {"k": 2.0}
    with pytest.raises(SpecError, match=r"unknown parameter\(s\) 'kk'.*parameters: d"):
        read_system(WELL, params={"kk": 1.0})
    with pytest.raises(SpecError, match="'d' = 5.0 outside its range"):
        read_system(WELL, params={"d": 5.0})
    with pytest.raises(SpecError, match="--domain: lo must be < hi"):
        read_system(WELL, domain=((0, 0, 0), (0, 1, 1)))
    with pytest.raises(SpecError, match="--domain extent on axis z"):
        read_system(WELL, domain=((0, 0, 1e9), (1, 1, 1e9 + 1)))
    with pytest.raises(SpecError, match="--kind must be one of"):
        read_system(WELL, kind="mapp")
    with pytest.raises(SpecError, match="unknown parameter"):
        override(systems.system("game3d"), params={"bogus": 1.0})
    assert override(systems.system("game3d"), kind="flow").kind == "flow"


def test_load_system_names_files_and_stdin(tmp_path):
    assert load_system("lorenz", params={"rho": 30}).param_values["rho"] == 30
    import basinviz

    assert basinviz.load_system is load_system and "load_system" in dir(basinviz)
    f = tmp_path / "w.txt"
    f.write_text(WELL)
    assert load_system(str(f)).hash == read_system(WELL).hash
    assert load_system("-", stdin=io.StringIO(WELL)).hash == read_system(WELL).hash
    with pytest.raises(SpecError, match="unknown system 'nosuch'"):
        load_system("nosuch")
    with pytest.raises(SpecError, match="does not exist"):
        load_system(str(tmp_path / "missing.txt"))
    (tmp_path / "b.txt").write_bytes(b"\xff\xfe x' = y")
    with pytest.raises(SpecError, match="not a text file"):
        load_system(str(tmp_path / "b.txt"))
