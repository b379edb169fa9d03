#!/usr/bin/env python3
"""The reference implementation's own times on bench_scale's generated families.

For a family and a size N this program builds, with the API of the public Python reference
implementation (HATPEHDA, branch AAAI23_cleaned: the 2022 rules), the same model as
`bench_scale --emit FAMILY N`, plans it with the reference's new solver (the paper's
contribution, `with_c`: situation assessment, beliefs and communication), each size in a child
process of its own with a CPU-time limit, and prints the child's CPU seconds (user + system, from
wait4's resource usage) and the reference's plan. With --build it also plans the same size
with hatp (`hatp plan` on `bench_scale --emit`), checks that the two policies have the same
branches step by step, and runs `bench_scale` on the same sizes to print hatp's milliseconds
and the ratio. docs/performance.md ("The reference on the same families") gives the figures.

The reference is not part of this repository. Get it with

    git clone --branch AAAI23_cleaned https://github.com/LAAS-HRI/HATPEHDA ../hatpehda

and pass --hatpehda ../hatpehda (the directory that holds the `hatpehda` package). It
imports `graphviz` for its pictures, which planning does not use: when the module is missing
this program puts an empty stand-in in its place.

The reference prints a trace of every step it takes; the child discards it (a writer that
drops everything replaces sys.stdout), so the times include the formatting of that trace,
which the reference always does, but not the writing of it.

    hatpehda_families.py --hatpehda DIR [--family NAME]... [--sizes N,N,...] [--timeout S]
                         [--build BUILD_DIR] [--plans]

Families: boxes-chain, boxes-nested, capacity, branching, irrelevant, joint (the definitions are
those of bench/scale.cpp); not boxes-2023, whose 2023 rules are not on the reference's branch
AAAI23_cleaned.
"""
import argparse
import json
import math
import os
import resource
import select
import signal
import subprocess
import sys
import tempfile
import time
import types

# The sizes planned by default (those of docs/performance.md): small ones, the reference is slow.
DEFAULT_SIZES = {
    "boxes-chain": [2, 4, 8, 16, 24, 32, 48],
    "boxes-nested": [2, 4, 8, 16, 24, 32],
    "capacity": [2, 8, 32, 128, 512],
    "branching": [2, 8, 24, 100, 1000, 4000],
    "irrelevant": [2, 8, 32, 128, 512],
    "joint": [1, 2, 3, 4, 5],
}


# ---------------------------------------------------------------------------------------------
# The models, written with the reference's API. Each builder declares the agents, operators,
# methods, initial states and agendas of one problem in the reference's global planner state.
# Instance names are hatp's (`balls(b1)`), except the two positions, which the reference
# requires to be called `at_robot` and `at_human`.

POSITION_NAMES = {"at_robot": "at(robot)", "at_human": "at(human)"}


def value_of(state, name):
    return state.get_fluent(name).val


def assign(state, name, value):
    state.get_fluent(name).val = value


def named(function, name):
    """The reference names a branch after the method function: give it the .hatp method's name."""
    function.__name__ = name
    return function


def co_present(state, agent_a, agent_b):
    """The observability function the reference's API asks for (its planner reads the agents'
    locations itself): co-present agents see each other's actions, as in hatp."""
    return value_of(state, "at_robot") == value_of(state, "at_human")


def declare_agents(htpa, initial_state, robot_methods, human_methods, robot_ops, human_ops, agendas, first):
    """Both agents share `initial_state` (no initial divergence in these families)."""
    from copy import deepcopy

    htpa.set_robot_name("robot")
    htpa.set_human_name("human")
    htpa.init_other_agent_name()
    for agent, methods, operators in (("robot", robot_methods, robot_ops), ("human", human_methods, human_ops)):
        htpa.declare_operators_ag(agent, operators)
        for task, functions in methods:
            htpa.declare_methods(agent, task, *functions)
        htpa.declare_triggers(agent)
        htpa.set_observable_function(agent, co_present)
        state = deepcopy(initial_state)
        state.__name__ = agent + "_init"
        if agent == "human":
            state.reset_fluent_locs()  # the reference reads locations in the robot's state only
        htpa.set_state(agent, state)
        htpa.add_tasks(agent, agendas[agent])
    htpa.set_starting_agent(first)


def common_state(htpa):
    OBS = htpa.ObsType.OBS
    state = htpa.State("init")
    state.create_fluent("at_robot", "place1", OBS, "place1", True)
    state.create_fluent("at_human", "place1", OBS, "place1", True)
    return state


def build_boxes(htpa, n, nested, capacity):
    """bench/scale.cpp's boxes(n, nested, capacity): Preparing Box; box i's method of `work`
    requires box i-1 sent (chain guards) or, `nested`, every earlier box sent."""
    OBS, INF = htpa.ObsType.OBS, htpa.ObsType.INF
    boxes = ["b%d" % i for i in range(1, n + 1)]
    balls = lambda b: "balls(%s)" % b
    sticker = lambda b: "sticker(%s)" % b
    sent = lambda b: "sent(%s)" % b

    state = common_state(htpa)
    state.create_fluent("bucket", capacity * n + 1, OBS, "place1", True)
    for b in boxes:
        state.create_fluent(balls(b), 0, INF, "place1", True)
    for b in boxes:
        state.create_fluent(sticker(b), False, OBS, "place1", True)
    for b in boxes:
        state.create_fluent(sent(b), False, OBS, "place1", True)
    state.create_fluent("capacity", capacity, OBS, "place1", True)

    # action add_ball(b) by robot, human { pre bucket > 0 and balls(b) < capacity;
    #                                      effect { bucket -= 1; balls(b) = balls(b) + 1; } }
    def add_ball_pre(agents, s, agent, b):
        return value_of(s, "bucket") > 0 and value_of(s, balls(b)) < value_of(s, "capacity")

    def add_ball_effect(agents, s_in, s_out, agent, b):
        # `-=` takes one from what the target holds; `=` is computed from the source state.
        new_balls = value_of(s_in, balls(b)) + 1
        assign(s_out, "bucket", value_of(s_out, "bucket") - 1)
        assign(s_out, balls(b), new_balls)

    # action add_sticker(b) by robot { pre not sticker(b); effect sticker(b) = true; }
    def add_sticker_pre(agents, s, agent, b):
        return not value_of(s, sticker(b))

    def add_sticker_effect(agents, s_in, s_out, agent, b):
        assign(s_out, sticker(b), True)

    # action send(b) by human { pre balls(b) >= capacity and sticker(b); effect sent(b) = true; }
    def send_pre(agents, s, agent, b):
        return value_of(s, balls(b)) >= value_of(s, "capacity") and value_of(s, sticker(b))

    def send_effect(agents, s_in, s_out, agent, b):
        assign(s_out, sent(b), True)

    add_ball = htpa.OperatorAg("add_ball", precond=add_ball_pre, effects=add_ball_effect)
    add_sticker = htpa.OperatorAg("add_sticker", precond=add_sticker_pre, effects=add_sticker_effect)
    send = htpa.OperatorAg("send", precond=send_pre, effects=send_effect)

    # task work() by robot, human: method wi when sent(b{i-1}) and not sent(bi) { prepare(bi); }
    #                              method all_sent when sent(bn) { }
    # (nested: `sent(b1) and ... and sent(b{i-1}) and not sent(bi)`, `sent(b1) and ... and sent(bn)`)
    def work_method(i):
        box, earlier = boxes[i], boxes[:i] if nested else boxes[max(0, i - 1):i]

        def method(agents, s, agent):
            if all(value_of(s, sent(b)) for b in earlier) and not value_of(s, sent(box)):
                return [("prepare", box)]
            return False

        return named(method, "w%d" % (i + 1))

    finished = boxes if nested else boxes[-1:]

    def all_sent(agents, s, agent):
        return [] if all(value_of(s, sent(b)) for b in finished) else False

    work = [work_method(i) for i in range(n)] + [named(all_sent, "all_sent")]

    # task prepare(b) by both: method fill when balls(b) < capacity and bucket > 0 { add_ball(b); work(); }
    def fill(agents, s, agent, b):
        if value_of(s, balls(b)) < value_of(s, "capacity") and value_of(s, "bucket") > 0:
            return [("add_ball", b), ("work",)]
        return False

    # human: method ship when balls(b) >= capacity and sticker(b) { send(b); work(); }
    def ship(agents, s, agent, b):
        if value_of(s, balls(b)) >= value_of(s, "capacity") and value_of(s, sticker(b)):
            return [("send", b), ("work",)]
        return False

    # robot: method stick when not sticker(b) and balls(b) >= capacity { add_sticker(b); work(); }
    def stick(agents, s, agent, b):
        if not value_of(s, sticker(b)) and value_of(s, balls(b)) >= value_of(s, "capacity"):
            return [("add_sticker", b), ("work",)]
        return False

    # robot: method nexti when b == bi and sticker(b) and balls(b) >= capacity { prepare(b{i+1}); }
    def next_method(i):
        box = boxes[i]

        def method(agents, s, agent, b):
            if b == box and value_of(s, sticker(b)) and value_of(s, balls(b)) >= value_of(s, "capacity"):
                return [("prepare", boxes[i + 1])] if i + 1 < n else []
            return False

        return named(method, "next%d" % (i + 1))

    robot_prepare = [named(fill, "fill"), named(stick, "stick")] + [next_method(i) for i in range(n)]
    human_prepare = [named(fill, "fill"), named(ship, "ship")]
    declare_agents(
        htpa, state,
        robot_methods=[("work", work), ("prepare", robot_prepare)],
        human_methods=[("work", work), ("prepare", human_prepare)],
        robot_ops=[add_ball, add_sticker], human_ops=[add_ball, send],
        agendas={"robot": [("work",)], "human": [("work",)]}, first="robot")


def build_branching(htpa, n):
    """bench/scale.cpp's branching(n): the human picks one of n items, the robot serves it."""
    OBS = htpa.ObsType.OBS
    items = ["i%d" % i for i in range(1, n + 1)]
    state = common_state(htpa)
    state.create_fluent("picked", items[0], OBS, "place1", True)
    state.create_fluent("chosen", False, OBS, "place1", True)
    state.create_fluent("served", False, OBS, "place1", True)

    # action pick(x) by human { pre not chosen; effect { picked = x; chosen = true; } }
    def pick_pre(agents, s, agent, x):
        return not value_of(s, "chosen")

    def pick_effect(agents, s_in, s_out, agent, x):
        assign(s_out, "picked", x)
        assign(s_out, "chosen", True)

    # action serve(x) by robot { pre chosen and not served; effect served = true; }
    def serve_pre(agents, s, agent, x):
        return value_of(s, "chosen") and not value_of(s, "served")

    def serve_effect(agents, s_in, s_out, agent, x):
        assign(s_out, "served", True)

    pick = htpa.OperatorAg("pick", precond=pick_pre, effects=pick_effect)
    serve = htpa.OperatorAg("serve", precond=serve_pre, effects=serve_effect)

    # task choose() by human { method mi { pick(ii); } ... }
    def choice(item, name):
        return named(lambda agents, s, agent: [("pick", item)], name)

    choose = [choice(item, "m%d" % (k + 1)) for k, item in enumerate(items)]

    # task react() by robot { method go when chosen { serve(picked); } }
    def go(agents, s, agent):
        return [("serve", value_of(s, "picked"))] if value_of(s, "chosen") else False

    declare_agents(
        htpa, state,
        robot_methods=[("react", [named(go, "go")])], human_methods=[("choose", choose)],
        robot_ops=[serve], human_ops=[pick],
        agendas={"robot": [("react",)], "human": [("choose",)]}, first="human")


def build_divergences(htpa, noise, relevant):
    """bench/scale.cpp's divergences(noise, relevant): the human wrongly believes `noise` values
    nobody reads and `relevant` ones that its only method reads together."""
    INF, OBS = htpa.ObsType.INF, htpa.ObsType.OBS
    notes = ["noise(n%d)" % i for i in range(1, noise + 1)]
    keys = ["ok(k%d)" % k for k in range(1, relevant + 1)]
    state = common_state(htpa)
    for name in notes:
        state.create_fluent(name, 0, INF, "place1", True)
    for name in keys:
        state.create_fluent(name, True, INF, "place1", True)
    state.create_fluent("finished", False, OBS, "place1", True)

    # action finish() by human { pre not finished; effect finished = true; }
    def finish_effect(agents, s_in, s_out, agent):
        assign(s_out, "finished", True)

    finish = htpa.OperatorAg("finish", precond=lambda agents, s, agent: not value_of(s, "finished"),
                             effects=finish_effect)

    # task go() by human { method now when ok(k1) and ... { finish(); } }
    def now(agents, s, agent):
        return [("finish",)] if all(value_of(s, key) for key in keys) else False

    declare_agents(
        htpa, state, robot_methods=[], human_methods=[("go", [named(now, "now")])],
        robot_ops=[], human_ops=[finish], agendas={"robot": [], "human": [("go",)]}, first="human")
    # belief human { noise(ni) = 1; ... ok(kk) = false; ... }
    human_state = htpa.get_state("human")
    for name in notes:
        assign(human_state, name, 1)
    for name in keys:
        assign(human_state, name, False)


BUILDERS = {
    "boxes-chain": lambda htpa, n: build_boxes(htpa, n, False, 2),
    "boxes-nested": lambda htpa, n: build_boxes(htpa, n, True, 2),
    "capacity": lambda htpa, n: build_boxes(htpa, 1, False, n),
    "branching": build_branching,
    "irrelevant": lambda htpa, n: build_divergences(htpa, n, 1),
    "joint": lambda htpa, n: build_divergences(htpa, 4, n),
}


# ---------------------------------------------------------------------------------------------
# The reference's policy, read from its node tree, as `hatp plan --format plans` spells it.

def step_text(action):
    agent = "R" if action.agent == "robot" else "H"
    if action.name == "COM_ALIGN":
        told = []
        for item in action.parameters:  # "instance-value"
            instance, _, value = item.partition("-")
            told.append("%s=%s" % (POSITION_NAMES.get(instance, instance), spelled(value)))
        return "R:COM(%s)" % ",".join(told)
    if action.name in ("WAIT", "IDLE"):
        return "%s:%s" % (agent, action.name)
    return "%s:%s(%s)" % (agent, action.name, ",".join(spelled(p) for p in action.parameters))


def spelled(value):
    return {"True": "true", "False": "false"}.get(str(value), str(value))


def policy(htpa_module, first_node):
    """The branches of the robot's policy: every child of a human choice, the selected child of a
    robot choice (the reference's `selected_next`). Returns (plans, solved)."""
    Type = htpa_module.Node.Type
    plans, solved, pending = [], True, [first_node]
    while pending:
        node = pending.pop()
        if not node.next_nodes:
            solved = solved and node.type == Type.F
            steps, action = [], node.end_action
            while action.previous is not None:  # the BEGIN action has no predecessor
                steps.append(step_text(action))
                action = action.previous
            plans.append(" ".join(reversed(steps)))
            continue
        children = node.next_nodes
        if node.type == Type.R:
            children = [c for c in children if c.id == node.selected_next]
        pending.extend(reversed(children))
    return plans, solved


# ---------------------------------------------------------------------------------------------
# One size in a child process.

class Discard:
    def write(self, text):
        return len(text)

    def flush(self):
        pass


def plan_in_child(hatpehda_dir, family, n, channel):
    result = {}
    try:
        sys.stdout = Discard()
        try:
            import graphviz  # noqa: F401  (only the reference's pictures use it)
        except ImportError:
            stand_in = types.ModuleType("graphviz")
            stand_in.Digraph = None
            sys.modules["graphviz"] = stand_in
        sys.path.insert(0, hatpehda_dir)
        # Each task on the reference's agendas links to the task it was refined from, so copying an
        # agenda recurses as deep as the plan is long: allow it (the thread has a large stack).
        sys.setrecursionlimit(100000)
        import hatpehda as htpa
        import hatpehda.hatpehda as planner

        BUILDERS[family](htpa, n)
        htpa.set_with_contrib(True)
        htpa.set_with_delay(False)
        htpa.set_debug(False)
        start = time.process_time()
        first_node, _, u_nodes, n_plot = htpa.heuristic_exploration(0)
        htpa.refine_u_nodes(first_node, u_nodes, n_plot)
        planner.compute_fcost(first_node)
        result["plan_cpu"] = time.process_time() - start
        result["plans"], solved = policy(planner, first_node)
        result["result"] = "S" if solved else "unsolved"
        result["value"] = first_node.fcost
    except BaseException as error:  # the reference raises plain Exceptions for its failures
        result["result"] = "%s: %s" % (type(error).__name__, str(error)[:120])
    os.write(channel, json.dumps(result).encode())
    os.close(channel)


def measure(hatpehda_dir, family, n, timeout):
    """Plans one size in a forked child; returns the child's figures (cpu: user + system seconds).
    The timeout is CPU time (RLIMIT_CPU), so that a busy machine does not cut a size short; a
    wall-clock limit of 20 times as much guards against a child that sleeps."""
    read_end, write_end = os.pipe()
    start = time.monotonic()
    child = os.fork()
    if child == 0:
        os.close(read_end)
        limit = max(1, int(math.ceil(timeout)))
        resource.setrlimit(resource.RLIMIT_CPU, (limit, limit + 5))
        # A thread with a large stack, so that the raised recursion limit is usable.
        import threading
        threading.stack_size(512 * 1024 * 1024)
        worker = threading.Thread(target=plan_in_child, args=(hatpehda_dir, family, n, write_end))
        worker.start()
        worker.join()
        os._exit(0)
    os.close(write_end)
    data, timed_out = b"", False
    while True:
        left = start + 20 * timeout - time.monotonic()
        if left <= 0:
            timed_out = True
            os.kill(child, signal.SIGKILL)
            break
        ready, _, _ = select.select([read_end], [], [], left)
        if ready:
            chunk = os.read(read_end, 1 << 16)
            if not chunk:
                break
            data += chunk
    os.close(read_end)
    _, status, usage = os.wait4(child, 0)
    figures = {"wall": time.monotonic() - start, "cpu": usage.ru_utime + usage.ru_stime,
               "peak_mb": usage.ru_maxrss / 1024.0}
    if timed_out:
        figures["result"] = "over %g s of wall time" % (20 * timeout)
    elif os.WIFSIGNALED(status) and os.WTERMSIG(status) in (signal.SIGXCPU, signal.SIGKILL):
        figures["result"] = "over %g s of CPU" % timeout
    elif not data:
        figures["result"] = "the child died (status %d)" % status
    else:
        figures.update(json.loads(data))
    return figures


# ---------------------------------------------------------------------------------------------
# hatp on the same sizes (with --build).

def hatp_plans(build, family, n):
    emitted = subprocess.run([os.path.join(build, "bench", "bench_scale"), "--emit", family, str(n)],
                             check=True, capture_output=True, text=True).stdout
    with tempfile.NamedTemporaryFile("w", suffix=".hatp", delete=False) as domain:
        domain.write(emitted)
    try:
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        run = subprocess.run([os.path.join(build, "hatp"), "plan", domain.name, "--format", "plans"],
                             capture_output=True, text=True)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    finally:
        os.unlink(domain.name)
    cpu = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
    return [line for line in run.stdout.splitlines() if line.strip()], cpu


def hatp_times(build, family, sizes):
    """bench_scale's ms per size (one run)."""
    run = subprocess.run([os.path.join(build, "bench", "bench_scale"), "--family", family,
                          "--sizes", ",".join(map(str, sizes))], capture_output=True, text=True)
    times = {}
    for line in run.stdout.splitlines():
        fields = line.split()
        if len(fields) >= 5 and fields[0] == family and fields[1].isdigit():
            times[int(fields[1])] = float(fields[4])
    return times


def exponent(points):
    """The least-squares slope of log(y) over log(x)."""
    if len(points) < 2:
        return None
    xs = [math.log(x) for x, _ in points]
    ys = [math.log(y) for _, y in points]
    k = len(points)
    sx, sy = sum(xs), sum(ys)
    sxx, sxy = sum(x * x for x in xs), sum(x * y for x, y in zip(xs, ys))
    d = k * sxx - sx * sx
    return None if d == 0 else (k * sxy - sx * sy) / d


def main():
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        epilog="Get the reference with: git clone --branch AAAI23_cleaned "
               "https://github.com/LAAS-HRI/HATPEHDA DIR  (then --hatpehda DIR)",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--hatpehda", required=True, metavar="DIR",
                        help="an export of the reference, branch AAAI23_cleaned (the directory holding the hatpehda package)")
    parser.add_argument("--family", action="append", choices=sorted(BUILDERS), help="a family (repeatable; default: all)")
    parser.add_argument("--sizes", help="comma-separated sizes (default, per family: %s)" % "; ".join(
                            "%s %s" % (f, ",".join(map(str, sizes))) for f, sizes in DEFAULT_SIZES.items()))
    parser.add_argument("--timeout", type=float, default=120,
                        help="CPU seconds per size (default 120); a family stops at its first size that is not solved")
    parser.add_argument("--build", metavar="BUILD_DIR",
                        help="hatp's build directory (with hatp and bench/bench_scale): compare the plans, time hatp")
    parser.add_argument("--plans", action="store_true", help="print the reference's plans")
    args = parser.parse_args()
    if not os.path.isfile(os.path.join(args.hatpehda, "hatpehda", "hatpehda.py")):
        parser.error("%s does not hold hatpehda/hatpehda.py (see --help for how to get it)" % args.hatpehda)

    status = 0
    for family in args.family or list(DEFAULT_SIZES):
        sizes = [int(s) for s in args.sizes.split(",")] if args.sizes else DEFAULT_SIZES[family]
        rows = []
        print("%-12s %5s %10s %10s %9s %8s  %s" % ("family", "N", "cpu s", "plan cpu s", "peak MB", "branches", "result"))
        for n in sizes:
            f = measure(args.hatpehda, family, n, args.timeout)
            same = ""
            if args.build and "plans" in f:
                ours, f["hatp_cpu"] = hatp_plans(args.build, family, n)
                agree = sorted(ours) == sorted(f["plans"])
                same = "same plans as hatp" if agree else "PLANS DIFFER from hatp"
                if not agree:
                    status = 1
                    print("  hatp:      " + "\n             ".join(ours))
                    print("  reference: " + "\n             ".join(f["plans"]))
            print("%-12s %5d %10.2f %10s %9.1f %8s  %s%s" % (
                family, n, f["cpu"], "%.2f" % f["plan_cpu"] if "plan_cpu" in f else "-", f["peak_mb"],
                len(f.get("plans", [])) or "-", f["result"], ", " + same if same else ""))
            if args.plans:
                for plan in f.get("plans", []):
                    print("    " + plan)
            sys.stdout.flush()
            rows.append((n, f))
            if f["result"] != "S":
                break
        solved = [(n, f) for n, f in rows if f["result"] == "S"]
        growth = exponent([(n, f["cpu"]) for n, f in solved])
        planning_growth = exponent([(n, f["plan_cpu"]) for n, f in solved if f["plan_cpu"] > 0])
        if growth is not None:
            print("%-12s reference growth: cpu ~ N^%.2f, planning alone ~ N^%.2f" % (family, growth, planning_growth or 0))
        if args.build and solved:
            # bench_scale's figure is the planner's wall time; `hatp plan` CPU is the whole process
            # (start, parse, check, plan, print), the same measure as the reference's column.
            times = hatp_times(args.build, family, [n for n, _ in solved])
            print("| N | reference CPU s | of which planning | hatp ms (bench_scale) | ratio | `hatp plan` CPU ms |")
            print("|---:|---:|---:|---:|---:|---:|")
            for n, f in solved:
                ms = times.get(n)
                print("| %d | %.2f | %.2f | %s | %s | %.0f |" % (
                    n, f["cpu"], f["plan_cpu"], "%.2f" % ms if ms is not None else "-",
                    "%.0f" % (f["cpu"] * 1000 / ms) if ms else "-", f.get("hatp_cpu", 0) * 1000))
            hatp_growth = exponent([(n, times[n]) for n, _ in solved if times.get(n)])
            if hatp_growth is not None:
                print("%-12s hatp growth: ms ~ N^%.2f" % (family, hatp_growth))
        print()
    return status


if __name__ == "__main__":
    sys.exit(main())
