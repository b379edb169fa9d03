"""Shared fixtures of the Python tests: the examples, the `hatp` program (to compare with), and
the package under test (PYTHONPATH=build/python, as scripts/test.sh sets it)."""

import os
import pathlib
import subprocess

import pytest

import hatp

REPO = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
ORACLE = REPO.parent / "shared" / "oracle"


def hatp_binary() -> pathlib.Path:
    return pathlib.Path(os.environ.get("HATP_BINARY", REPO / "build" / "hatp"))


def run_cli(*args, input_text=None) -> subprocess.CompletedProcess:
    """Runs the `hatp` program from the repository root."""
    binary = hatp_binary()
    if not binary.exists():
        pytest.skip(f"the hatp program is not built ({binary})")
    return subprocess.run([str(binary), *map(str, args)], cwd=REPO, input=input_text, capture_output=True,
                          text=True, check=False)


@pytest.fixture(scope="session")
def cooking() -> hatp.Domain:
    return hatp.load(EXAMPLES / "cooking.hatp")


@pytest.fixture(scope="session")
def box() -> hatp.Domain:
    return hatp.load(EXAMPLES / "box.hatp")


def big_domain_text(flags: int = 18) -> str:
    """A domain whose search is far too large to finish: the human sets `flags` booleans in any
    order (2**flags states). Planned with a node limit, one call lasts as long as that work takes."""
    lines = ["domain big;", "place here;", "agent robot controllable;", "agent human uncontrollable;",
             "attribute at(a: agent) : place observable position;"]
    for k in range(flags):
        lines.append(f"attribute f{k} : bool observable at here = false;")
        lines.append(f"action set{k}() by human {{ pre not f{k}; effect f{k} = true; }}")
    methods = " ".join(f"method m{k} when not f{k} {{ set{k}(); fill(); }}" for k in range(flags))
    everything = " and ".join(f"f{k}" for k in range(flags))
    lines.append(f"task fill() by human {{ done {everything}; {methods} }}")
    lines.append("problem p { init { at(robot) = here; at(human) = here; } agenda human { fill(); } first human; }")
    return "\n".join(lines) + "\n"
