"""Domain.stepper: a scripted session gives what the same script gives `hatp repl`, and a robot
can feed it the human's observed actions and ask what to do next."""

import pytest

import hatp
from conftest import run_cli

# The REPL test session of scenario B (tests/repl/cooking_b.in), without the commands that only
# print policies (`tree`), plus steps by number and a failed step.
SCRIPT = """options
step
state
belief
diff
agenda
step
step
step
step
options
step
diff
agenda
options
why
step
why
back
back
set salt_in_pot = false
options
back
set belief salt_in_pot = true
options
run
state
agenda
back
back
step 1
step 9
options
"""


def number(value: float) -> str:
    return str(int(value)) if value == int(value) else repr(value)


def failure_text(failure: hatp.Failure) -> str:
    text = f"FAIL:{failure.kind}"
    if failure.step:
        text += f" at {failure.step}"
    if failure.message:
        text += f": {failure.message}"
    return text


def outlook(solved: bool, value: float, first_failure) -> str:
    if solved:
        return f"solved, cost {number(value)}"
    return f"not solved, {failure_text(first_failure)}" if first_failure else "not solved"


class Session:
    """The REPL's commands over hatp.Stepper, printing what `hatp repl` prints."""

    def __init__(self, stepper: hatp.Stepper):
        self.stepper = stepper

    def position(self) -> str:
        s = self.stepper
        text = f"problem {s.problem}, step {s.step_number}, "
        if s.next_actor:
            return text + f"{s.next_actor} acts next\n"
        return text + f"the branch ends: {failure_text(s.end_failure) if s.end_failure else 'success'}\n"

    def steps(self, first_number: int, steps) -> str:
        return "".join(f"{first_number + k + 1}  {step.text}  [cost {step.cost}]\n" for k, step in enumerate(steps))

    def execute(self, line: str) -> str:
        words = line.split()
        command, argument = words[0], " ".join(words[1:])
        s = self.stepper
        try:
            if command == "state":
                return "".join(f"{k} = {v}\n" for k, v in s.state().items())
            if command == "belief":
                truth = s.state()
                return "".join(f"{k} = {v}" + (f"  (truth {truth[k]})" if truth[k] != v else "") + "\n"
                               for k, v in s.belief().items())
            if command == "diff":
                text = "".join(f"{d.instance}: the human believes {d.believed} (truth {d.truth})\n" for d in s.diff())
                return text or "no divergences\n"
            if command == "agenda":
                agendas = s.agenda()
                return "".join(f"{agent}: {', '.join(agendas[agent]) or '(empty)'}\n" for agent in ("robot", "human"))
            if command == "options":
                o = s.options()
                if o.at_end:
                    return self.position()
                text = f"step {s.step_number}, {o.actor} acts; from here: {outlook(o.solved, o.value, o.first_failure)}\n"
                if o.communication:
                    text += f"  the robot first communicates: {o.communication.text}  [cost {o.communication.cost}]\n"
                for k, a in enumerate(o.alternatives):
                    end = ", then success" if a.ends_in_success else f", then {failure_text(a.failure)}" if a.failure else ""
                    methods = ", by " + " > ".join(a.methods) if a.methods else ""
                    text += (f"{'*' if o.chosen == k else ' '} {k + 1}  {a.text or '(no step: both agendas are done)'}  (value {number(a.value)}, "
                             f"{'solved' if a.solved else 'not solved'}{methods}{end})\n")
                return text
            if command == "step":
                before = s.step_number
                taken = s.step(int(argument) - 1 if argument else None)
                return self.steps(before, taken) + self.position()
            if command == "back":
                s.back()
                return "back at " + self.position()
            if command == "run":
                before = s.step_number
                return self.steps(before, s.run()) + self.position()
            if command == "why":
                why = s.why()
                fixed = "; ".join(f"{d.instance} (the human believed {d.believed}, truth {d.truth})" for d in why.fixed)
                p = why.without
                verdict = (f"still solved, cost {number(p.cost)}" if p.solved
                           else f"not solved, {failure_text(p.failure)}" if p.failure else "not solved")
                text = f"step {why.step_number}: {why.communication.text} aligned {fixed}\n"
                text += f"without it (replanned from step {why.replanned_from} with no communication): {verdict}\n"
                return text + "".join(f"  {plan}\n" for plan in p.plans())
            if command == "set":
                in_belief = words[1] == "belief"
                instance, value = argument.removeprefix("belief ").split("=")
                instance, value = instance.strip(), value.strip()
                previous = (s.belief() if in_belief else s.state())[instance]
                s.set(instance, value, belief=in_belief)
                o = s.options()
                replanned = o.error or outlook(o.solved, o.value, o.first_failure)
                where = "human's belief" if in_belief else "truth"
                return f"{instance} = {value} in the {where} (was {previous}); replanned from step {s.step_number}: {replanned}\n"
        except hatp.StepperError as error:
            return f"error: {error}\n"
        except IndexError:
            return f"error: alternative {argument} does not exist\n"
        raise AssertionError(f"unknown command {command}")


def test_a_stepper_session_equals_the_repl_session(cooking):
    cli = run_cli("repl", "examples/cooking.hatp", "--problem", "scenario_b", input_text=SCRIPT)
    assert cli.returncode == 0, cli.stderr
    session = Session(cooking.stepper("scenario_b"))
    ours = "".join(session.execute(line) for line in SCRIPT.splitlines())
    repl_lines, our_lines = cli.stdout.splitlines(), ours.splitlines()
    # `step 9` asks for an alternative that does not exist: both refuse (in their own words).
    refused = next(k for k, line in enumerate(repl_lines) if line.startswith("error:") and "9" in line)
    assert our_lines[refused].startswith("error:")
    del repl_lines[refused], our_lines[refused]
    assert our_lines == repl_lines


def test_a_robot_supervises_execution(cooking):
    """Feed in what the human did, do what the stepper suggests, until the task is done."""
    stepper = cooking.stepper("scenario_b")
    observed_human_actions = iter(["H:move(room)", "grab_pasta()", "move(kitchen)", "pour_pasta()"])
    done_by_robot = []
    while not stepper.at_end:
        if stepper.next_actor == "robot":
            # The policy's pick: one action, or nothing at all once both agendas are done.
            done_by_robot += [step.text for step in stepper.suggestion()]
            stepper.step()  # the robot did it
        else:
            told = stepper.suggestion()  # what to say before the human acts
            done_by_robot += [step.text for step in told]
            taken = stepper.step(next(observed_human_actions))
            assert taken[-1].agent == "human"
    assert stepper.end_failure is None
    assert done_by_robot == ["R:add_salt()", "R:turn_on_stove()", "R:IDLE", "R:COM(salt_in_pot=true)"]
    assert stepper.agenda() == {"robot": [], "human": []}


def test_stepper_errors_raise(cooking):
    stepper = cooking.stepper("scenario_b")
    with pytest.raises(hatp.StepperError, match="no alternative of this turn is `H:fly\\(\\)`"):
        stepper.step("H:fly()")
    with pytest.raises(hatp.StepperError):
        stepper.back()  # nothing to undo
    with pytest.raises(hatp.StepperError, match="no communication"):
        stepper.why()
    with pytest.raises(hatp.StepperError, match="no attribute instance"):
        stepper.set("at(dog)", "room")
    with pytest.raises(hatp.StepperError, match="not a value"):
        stepper.set("stove", "lit")
    assert isinstance(hatp.StepperError("x"), ValueError)
    with pytest.raises(KeyError):
        cooking.stepper("nowhere")


def test_stepper_state_belief_policy_and_overrides(cooking):
    stepper = cooking.stepper("scenario_c", init={"stove": "on"})
    assert stepper.state()["stove"] == "on"
    assert stepper.belief()["pasta_at"] in ("room", "kitchen")
    assert stepper.policy().to_tree() == cooking.plan("scenario_c", init={"stove": "on"}).to_tree()
    assert stepper.default_alternative() == 0
    stepper.set("salt_in_pot", True)
    assert stepper.state()["salt_in_pot"] == "true"
    stepper.set("stove", "off", belief=True)
    assert any(d.instance == "stove" and d.believed == "off" for d in stepper.diff())
    assert "stove" in stepper.instances()
    assert stepper.values("stove") == ["off", "on"]
    with pytest.raises(ValueError):
        cooking.stepper("scenario_c", init={"stove": "lit"})
