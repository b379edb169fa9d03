"""Domain.plan and Policy: the same policies as `hatp plan`, every field, every rendering."""

import json

import pytest

import hatp
from conftest import EXAMPLES, run_cli

EXAMPLE_PROBLEMS = [(example, problem) for example, problems in
                    [("cooking.hatp", ["scenario_a", "scenario_b", "scenario_c", "base"]),
                     ("box.hatp", ["base", "miscount"])] for problem in problems]


def without_timing(policy_json: dict) -> dict:
    policy_json = dict(policy_json)
    policy_json["stats"] = {k: v for k, v in policy_json["stats"].items() if k != "millis"}
    return policy_json


@pytest.mark.parametrize("beliefs", ["observed", "omniscient"])
@pytest.mark.parametrize("example,problem", EXAMPLE_PROBLEMS)
def test_plans_equal_the_cli_json(example, problem, beliefs):
    domain = hatp.load(EXAMPLES / example)
    policy = domain.plan(problem, beliefs=beliefs)
    cli = run_cli("plan", f"examples/{example}", "--problem", problem, "--beliefs", beliefs, "--format", "json")
    assert cli.returncode in (0, 3), cli.stderr
    assert without_timing(policy.to_dict()) == without_timing(json.loads(cli.stdout))
    assert without_timing(json.loads(policy.to_json())) == without_timing(policy.to_dict())
    assert policy.plans() == policy.to_dict()["plans"]
    cli_plans = run_cli("plan", f"examples/{example}", "--problem", problem, "--beliefs", beliefs, "--format", "plans")
    assert "\n".join(policy.plans()) == cli_plans.stdout.rstrip("\n")
    cli_dot = run_cli("plan", f"examples/{example}", "--problem", problem, "--beliefs", beliefs, "--format", "dot")
    title = {"domain": domain.name, "problem": problem, "rules": f"{beliefs} beliefs, 2022 rules"}
    assert policy.to_dot(**title).rstrip("\n") == cli_dot.stdout.rstrip("\n")
    cli_tree = run_cli("plan", f"examples/{example}", "--problem", problem, "--beliefs", beliefs)
    assert policy.to_tree().rstrip("\n") == cli_tree.stdout.rstrip("\n")
    assert str(policy) == policy.to_tree()


def test_policy_fields(cooking):
    policy = cooking.plan("scenario_b")
    assert policy.status == "solved" and policy.solved
    assert policy.failure is None
    assert policy.cost == 9
    assert policy.stats.nodes > 0 and policy.stats.states > 0 and policy.stats.millis >= 0
    assert policy.initial_divergences == []
    root = policy.nodes[policy.root]
    assert isinstance(root, hatp.PolicyNode)
    steps = [step.text for node in policy.nodes for step in node.steps]
    assert "R:COM(salt_in_pot=true)" in steps
    com = next(step for node in policy.nodes for step in node.steps if step.kind == "communicate")
    assert com.agent == "robot" and com.cost == 3 and com.name == ""
    assert [(p.instance, p.value) for p in com.payload] == [("salt_in_pot", "true")]
    move = policy.nodes[policy.root].steps[0]
    assert (move.agent, move.kind, move.name, move.args, move.text) == ("human", "action", "move", ["room"], "H:move(room)")
    divergent = next(step for node in policy.nodes for step in node.steps if step.divergences)
    assert [(d.instance, d.believed, d.truth) for d in divergent.divergences][0] == ("salt_in_pot", "false", "true")
    # Under the 2022 rules the 2023 results stay empty.
    assert policy.metrics is None and root.metrics is None
    assert not (policy.communicates or policy.human_waits or policy.delayed or policy.non_rel_div)
    assert repr(policy).startswith("<Policy solved")


def test_choices_and_failures(cooking):
    policy = cooking.plan("scenario_c", beliefs="omniscient")
    assert policy.status == "unsolved"
    assert policy.failure.kind == "NA"
    assert policy.failure.step.startswith("H:")
    assert "NA" in str(policy.failure)
    leaves = [node for node in policy.nodes if node.choice == "none"]
    assert any(node.failure is not None and node.failure.kind == "NA" for node in leaves)
    for node in policy.nodes:
        assert all(0 <= child < len(policy.nodes) for child in node.children)
        if node.choice == "robot" and node.selected_child is not None:
            assert node.selected_child < len(node.children)


def test_limits_give_status_limit(cooking):
    policy = cooking.plan("scenario_b", max_nodes=1)
    assert policy.status == "limit"
    assert policy.failure.kind == "LIMIT"
    assert cooking.plan("scenario_b", timeout=30).solved


def test_communicate_false_forbids_communication(cooking):
    policy = cooking.plan("scenario_b", communicate=False)
    assert not policy.solved
    assert all(step.kind != "communicate" for node in policy.nodes for step in node.steps)


def test_semantics_and_delay_options(cooking):
    # The 2023 rules are reached through the same call (what they compute is the engine's,
    # tested in C++); the words and their combinations are checked here.
    for policy in (cooking.plan("scenario_a", semantics="2023"), cooking.plan("scenario_a", semantics=2023, delay=True)):
        assert isinstance(policy, hatp.Policy) and policy.nodes
    assert cooking.plan("scenario_a", semantics="2022").to_tree() == cooking.plan("scenario_a").to_tree()
    with pytest.raises(ValueError, match="semantics"):
        cooking.plan("scenario_a", semantics="2024")
    with pytest.raises(ValueError, match="delay"):
        cooking.plan("scenario_a", delay=True)


def test_bad_arguments_raise(cooking):
    with pytest.raises(KeyError, match="no problem `nowhere`"):
        cooking.plan("nowhere")
    with pytest.raises(ValueError, match="beliefs"):
        cooking.plan("scenario_a", beliefs="telepathic")
    with pytest.raises(ValueError, match="timeout"):
        cooking.plan("scenario_a", timeout=-1)
    with pytest.raises(TypeError):
        cooking.plan("scenario_a", "observed")  # options are keyword-only


def test_repr_svg_draws_the_policy(cooking):
    svg = cooking.plan("scenario_b")._repr_svg_()
    assert svg is not None and "<svg" in svg and "</svg>" in svg
    assert "COM" in svg
    cli = run_cli("plan", "examples/cooking.hatp", "--problem", "scenario_b", "--format", "svg")
    titled = cooking.plan("scenario_b").to_svg(domain="cooking", problem="scenario_b", rules="observed beliefs, 2022 rules")
    assert titled == cli.stdout


def test_overrides_from_dicts(cooking):
    # Scenario A with the human first is scenario B; scenario B with the pasta in the kitchen and
    # the human believing it in the room is scenario C.
    assert cooking.plan("scenario_a", first="human").plans() == cooking.plan("scenario_b").plans()
    for beliefs in ("observed", "omniscient"):
        derived = cooking.plan("scenario_b", beliefs=beliefs, init={"pasta_at": "kitchen"}, belief={"pasta_at": "room"})
        written = cooking.plan("scenario_c", beliefs=beliefs)
        assert derived.to_tree() == written.to_tree()
    policy = cooking.plan("scenario_a", init={"salt_in_pot": True, "stove": "on"})
    assert all("add_salt" not in plan and "turn_on_stove" not in plan for plan in policy.plans())
    policy = cooking.plan("scenario_a", agenda={"robot": ["move(room)"], "human": []})
    assert policy.plans() == ["R:move(room)"]


def test_bad_overrides_raise_value_error(cooking):
    with pytest.raises(ValueError, match="no attribute instance `at\\(dog\\)`"):
        cooking.plan("scenario_a", init={"at(dog)": "room"})
    with pytest.raises(ValueError, match="`maybe` is not a value of `salt_in_pot`"):
        cooking.plan("scenario_a", belief={"salt_in_pot": "maybe"})
    with pytest.raises(ValueError, match="no task or action `dance`"):
        cooking.plan("scenario_a", agenda={"human": ["dance()"]})
    with pytest.raises(ValueError, match="agent"):
        cooking.plan("scenario_a", first="dog")
    with pytest.raises(TypeError):
        cooking.plan("scenario_a", init={"stove": 1.5})
    with pytest.raises(TypeError):
        cooking.plan("scenario_a", agenda={"robot": "cook()"})
    assert cooking.check_overrides("scenario_a", init={"stove": "on"}) == ""
    assert "lit" in cooking.check_overrides("scenario_a", init={"stove": "lit"})


@pytest.mark.parametrize("delay", [False, True])
@pytest.mark.parametrize("example,problem", [("salt_delay.hatp", None), ("cooking.hatp", "scenario_b"),
                                              ("box.hatp", "miscount")])
def test_2023_plans_equal_the_cli_json(example, problem, delay):
    # The 2023 rules through Python: the same policy, metrics and flags as `hatp plan --semantics 2023`.
    domain = hatp.load(EXAMPLES / example)
    problem = problem or domain.problems[0]
    policy = domain.plan(problem, semantics="2023", delay=delay)
    args = ["plan", f"examples/{example}", "--problem", problem, "--semantics", "2023", "--format", "json"]
    cli = run_cli(*(args + (["--delay"] if delay else [])))
    assert cli.returncode in (0, 3), cli.stderr
    as_dict = without_timing(policy.to_dict())
    assert as_dict == without_timing(json.loads(cli.stdout))
    assert "metrics" in as_dict and policy.metrics is not None
    assert policy.delayed == as_dict["delayed"]
    # `delayed`: a branch of the policy (the robot's selected alternatives) delays; the tree in
    # `nodes` also holds the alternatives the robot did not take.
    assert any("R:DELAY" in plan for plan in policy.plans()) == policy.delayed


def test_weights_of_a_human_choice():
    """X5: each alternative of a human choice carries its weight, in the node and in to_dict()."""
    domain = hatp.load(EXAMPLES.parent / "tests" / "planner" / "modelling" / "weights.hatp")
    policy = domain.plan("weighted")
    assert policy.cost == pytest.approx(8 / 3)
    human = [n for n in policy.nodes if n.choice == "human"]
    assert len(human) == 1
    assert [policy.nodes[c].weight for c in human[0].children] == [5, 1]
    assert all(n.weight == 1 for n in policy.nodes if n.choice == "robot")
    weights = []
    stack = [policy.to_dict()["root"]]
    while stack:
        node = stack.pop()
        if node.get("choice") == "human":
            weights = [child.get("weight", 1) for child in node["children"]]
        stack.extend(node.get("children", []))
    assert weights == [5, 1]
