"""The GIL is released while planning: Python threads plan at once, and Python code runs while
a plan is being computed. (How much faster four threads are is measured by
bench/python_overhead.py, not asserted here.)"""

import threading

import hatp
from conftest import EXAMPLES, big_domain_text


def test_four_threads_plan_at_once_with_the_single_thread_results():
    cooking = hatp.load(EXAMPLES / "cooking.hatp")
    box = hatp.load(EXAMPLES / "box.hatp")
    work = [(domain, problem, beliefs) for domain in (cooking, box) for problem in domain.problems
            for beliefs in ("observed", "omniscient")]
    expected = {(d.name, p, b): d.plan(p, beliefs=b).to_tree() for d, p, b in work}
    expected_sweep = cooking.sweep("paper", jobs=1)
    start = threading.Barrier(4)
    results, errors = [], []

    def planner():
        try:
            start.wait()
            for _ in range(5):
                for d, p, b in work:
                    results.append(((d.name, p, b), d.plan(p, beliefs=b).to_tree()))
            results.append(("sweep", cooking.sweep("paper", jobs=1) == expected_sweep))
        except Exception as error:  # noqa: BLE001 - reported below
            errors.append(error)

    threads = [threading.Thread(target=planner) for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert errors == []
    assert len(results) == 4 * (5 * len(work) + 1)
    for key, value in results:
        assert value is True if key == "sweep" else value == expected[key]


def test_python_runs_while_a_plan_is_computed():
    """A long plan (stopped by a node limit, about a second of work) runs in a thread; meanwhile
    the main thread counts. Had the plan kept the GIL, the main thread could not run until the
    plan returned, so it could not finish counting while the planning thread is still inside
    plan()."""
    domain = hatp.loads(big_domain_text())
    entered = threading.Event()
    outcome = {}

    def plan():
        entered.set()
        outcome["policy"] = domain.plan("p", max_nodes=300_000)

    thread = threading.Thread(target=plan)
    thread.start()
    entered.wait()
    counted = 0
    while counted < 200_000:
        counted += 1
    still_planning = thread.is_alive()
    thread.join()
    assert still_planning
    assert outcome["policy"].status == "limit"
