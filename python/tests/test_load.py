"""hatp.load / loads / check: domains, errors as exceptions with positions, warnings."""

import pytest

import hatp
from conftest import EXAMPLES, run_cli

BROKEN = """domain broken;
place kitchen;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
action go(p: place) by robot { effect at(self) = garden; }
"""

UNUSED = """domain quiet;
place kitchen, room;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
attribute unused : bool hidden = false;
problem p { init { at(robot) = kitchen; at(human) = kitchen; } }
"""


def test_load_lists_problems_and_sweeps(cooking, box):
    assert isinstance(cooking, hatp.Domain)
    assert cooking.name == "cooking"
    assert cooking.problems == ["scenario_a", "scenario_b", "scenario_c", "base"]
    assert cooking.sweeps == ["paper"]
    assert box.problems == ["base", "miscount"]
    assert box.sweeps == ["paper", "full"]
    assert cooking.path.endswith("cooking.hatp")
    assert cooking.warnings == []
    assert "cooking" in repr(cooking)


def test_loads_and_load_accept_text_and_paths(tmp_path):
    text = (EXAMPLES / "cooking.hatp").read_text()
    assert hatp.loads(text).problems == hatp.load(str(EXAMPLES / "cooking.hatp")).problems
    assert hatp.loads(text).path == ""


def test_errors_raise_check_error_with_positions():
    with pytest.raises(hatp.CheckError) as raised:
        hatp.loads(BROKEN, name="broken.hatp")
    error = raised.value
    assert isinstance(error, ValueError)
    assert len(error.errors) == 1
    diagnostic = error.errors[0]
    assert (diagnostic.file, diagnostic.line, diagnostic.column) == ("broken.hatp", 6, 50)
    assert diagnostic.code == "E0201"
    assert diagnostic.severity == "error"
    assert "garden" in diagnostic.message
    assert str(diagnostic).startswith("broken.hatp:6:50: error: ")
    assert str(error) == str(diagnostic)
    assert "^" in error.render("human")


def test_error_positions_match_the_cli(tmp_path):
    path = tmp_path / "broken.hatp"
    path.write_text(BROKEN)
    with pytest.raises(hatp.CheckError) as raised:
        hatp.load(path)
    cli = run_cli("check", "--format", "gnu", path)
    assert cli.returncode == 1
    assert str(raised.value) == (cli.stdout + cli.stderr).strip()


def test_syntax_errors_too():
    with pytest.raises(hatp.CheckError) as raised:
        hatp.loads("domain x;\nplace a\n")
    assert raised.value.errors[0].code.startswith("E01")
    assert raised.value.errors[0].line >= 2


def test_warnings_do_not_raise():
    domain = hatp.loads(UNUSED)
    assert [w.severity for w in domain.warnings] == ["warning"] * len(domain.warnings)
    assert domain.warnings, "the unused attribute is warned about"
    assert all(w.code.startswith("W") for w in domain.warnings)
    assert [d.code for d in hatp.checks(UNUSED)] == [w.code for w in domain.warnings]


def test_check_returns_diagnostics_without_raising(tmp_path):
    path = tmp_path / "broken.hatp"
    path.write_text(BROKEN)
    assert [d.code for d in hatp.check(path)] == ["E0201"]
    assert hatp.check(EXAMPLES / "cooking.hatp") == []


def test_unreadable_files_raise_oserror(tmp_path):
    with pytest.raises(OSError, match="cannot read"):
        hatp.load(tmp_path / "missing.hatp")
    with pytest.raises(OSError, match="directory"):
        hatp.load(tmp_path)


def test_check_errors_pickle():
    import pickle

    with pytest.raises(hatp.CheckError) as raised:
        hatp.loads(BROKEN, name="broken.hatp")
    again = pickle.loads(pickle.dumps(raised.value))
    assert isinstance(again, hatp.CheckError)
    assert str(again) == str(raised.value)
    assert again.diagnostics == raised.value.diagnostics
    assert (again.errors[0].line, again.errors[0].column, again.errors[0].code) == (6, 50, "E0201")
    assert again.render("human") == raised.value.render("human")
