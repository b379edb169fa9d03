"""Host functions in Python: called with Pythonic values, checked against the declaration, and
an exception inside one ends that branch with ERROR and its message."""

import threading

import pytest

import hatp

HOSTED = """domain hosted;
place kitchen, room, garden;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
extern function distance(a: place, b: place) : int;
extern function nearest(p: place) : place;
extern function allowed(p: place, n: int) : bool;
action go(p: place) by robot { pre distance(at(self), p) < 3 and allowed(p, 2); done at(self) == p; effect at(self) = p; }
task t() by robot { method m { go(nearest(kitchen)); } }
problem p { init { at(robot) = kitchen; at(human) = room; } agenda robot { t(); } }
sweep s of p { vary at(robot) : kitchen, room, garden; }
"""


@pytest.fixture
def hosted():
    return hatp.loads(HOSTED)


def register_all(domain, distance=lambda a, b: 0 if a == b else 1):
    domain.register_function("distance", distance)
    domain.register_function("nearest", lambda p: "room")
    domain.register_function("allowed", lambda p, n: n > 1)


def test_a_python_host_function_drives_the_plan(hosted):
    calls = []

    def distance(a, b):
        calls.append((a, b))
        return 0 if a == b else 1
    register_all(hosted, distance)
    policy = hosted.plan("p")
    assert policy.solved, policy.failure
    assert policy.plans() == ["R:go(room)"]
    assert ("kitchen", "room") in calls  # constants arrive by name
    assert [f.name for f in hosted.extern_functions] == ["distance", "nearest", "allowed"]
    assert hosted.extern_functions[2].parameter_types == ["place", "int"]
    assert hosted.extern_functions[2].result_type == "bool"


def test_missing_host_function_is_an_error_branch(hosted):
    policy = hosted.plan("p")
    assert not policy.solved
    assert policy.failure.kind == "ERROR"
    assert "has no implementation" in policy.failure.message


def test_an_exception_in_a_host_function_ends_the_branch_with_error(hosted):
    register_all(hosted)

    def broken(a, b):
        raise ValueError("no map of the garden")
    hosted.register_function("distance", broken)
    policy = hosted.plan("p")
    assert policy.status == "unsolved"
    assert policy.failure.kind == "ERROR"
    assert "extern function `distance` failed: ValueError: no map of the garden" in policy.failure.message
    # The same in a sweep on several threads: every problem that needs the function fails (a
    # robot already in the room has nothing to do), and the process stays up.
    result = hosted.sweep("s", jobs=3)
    assert [[outcome.result for outcome in row.outcomes] for row in result] == [["ERROR", "ERROR"], ["S", "S"], ["ERROR", "ERROR"]]


def test_bad_results_end_the_branch_with_error(hosted):
    register_all(hosted)
    hosted.register_function("nearest", lambda p: "moon")
    assert "not a constant of the domain" in hosted.plan("p").failure.message
    hosted.register_function("nearest", lambda p: 3.5)
    assert "returned a float" in hosted.plan("p").failure.message
    hosted.register_function("nearest", lambda p: "room")
    hosted.register_function("distance", lambda a, b: "far")
    assert "not an int" in hosted.plan("p").failure.message


def test_registration_is_checked_against_the_declaration(hosted):
    with pytest.raises(KeyError, match="no `extern function teleport`"):
        hosted.register_function("teleport", lambda: 0)
    with pytest.raises(TypeError, match="declared with 2 parameters"):
        hosted.register_function("distance", lambda a: 0)
    with pytest.raises(TypeError, match="declared with 2 parameters"):
        hosted.register_function("distance", lambda a, b, c: 0)
    hosted.register_function("distance", lambda a, b, c=1: 0)  # a default is fine
    hosted.register_function("distance", lambda *args: 0)
    with pytest.raises(TypeError, match="must be callable"):
        hosted.register_function("distance", 42)
    with pytest.raises(TypeError, match="parameter 2"):
        hosted.register_function("distance", lambda a, b: 0, parameter_types=["place", "agent"], result_type="int")
    with pytest.raises(TypeError, match="returns `int`"):
        hosted.register_function("distance", lambda a, b: 0, parameter_types=["place", "place"], result_type="bool")
    hosted.register_function("distance", lambda a, b: 0, parameter_types=["place", "place"], result_type="int")


def test_host_functions_run_from_sweep_threads(hosted):
    threads_seen = set()

    def distance(a, b):
        threads_seen.add(threading.get_ident())
        return 0 if a == b else 1
    register_all(hosted, distance)
    serial = hosted.sweep("s", jobs=1)
    assert threads_seen == {threading.get_ident()}
    threads_seen.clear()
    parallel = hosted.sweep("s", jobs=3)
    assert threads_seen and threading.get_ident() not in threads_seen  # called from the sweep's workers
    assert serial == parallel
    assert [row.outcomes[1].result for row in parallel] == ["S", "S", "S"]


def test_constants_by_id(hosted):
    kitchen = hosted.constant_id("kitchen")
    assert kitchen is not None and hosted.constant_name(kitchen) == "kitchen"
    assert hosted.constant_id("moon") is None
    assert hosted.constant_name(-5) is None
