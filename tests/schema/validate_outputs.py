#!/usr/bin/env python3
"""Validates real outputs of `hatp plan --format json` and `hatp sweep --format json` on the example
problems and sweeps (both belief models, both rule sets, with and without --no-stats, solved and
failing plans) against the JSON Schemas in docs/schema/.

    validate_outputs.py HATP_PROGRAM        (run from the repository's root)
"""
import json
import pathlib
import subprocess
import sys

try:
    import jsonschema
except ImportError:
    sys.exit("validate_outputs.py: the Python module jsonschema is missing (apt-get install python3-jsonschema)")

HATP = sys.argv[1]
ROOT = pathlib.Path.cwd()
SCHEMAS = ROOT / "docs" / "schema"


def validator(name):
    schema = json.loads((SCHEMAS / name).read_text())
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    return cls(schema)


PLAN = validator("plan.schema.json")
SWEEP = validator("sweep.schema.json")
checked = 0
failures = []


def check(kind, args, expect_stats=True):
    global checked
    run = subprocess.run([HATP, *args], capture_output=True, text=True)
    if run.returncode not in (0, 3):
        failures.append(f"`hatp {' '.join(args)}` exited {run.returncode}: {run.stderr.strip()}")
        return None
    document = json.loads(run.stdout)
    errors = sorted((PLAN if kind == "plan" else SWEEP).iter_errors(document), key=lambda e: list(e.path))
    for error in errors[:5]:
        failures.append(f"`hatp {' '.join(args)}`: at {'/'.join(map(str, error.path)) or '(top)'}: {error.message}")
    if ("stats" in document) != expect_stats:
        failures.append(f"`hatp {' '.join(args)}`: `stats` is {'missing' if expect_stats else 'present'}")
    checked += 1
    return document


def problems(path):
    text = path.read_text()
    return [line.split()[1] for line in text.splitlines() if line.startswith("problem ")]


def sweeps(path):
    return [line.split()[1] for line in path.read_text().splitlines() if line.startswith("sweep ")]


for example in sorted((ROOT / "examples").glob("*.hatp")):
    file = str(example.relative_to(ROOT))
    rules = [["--semantics", "2023"]] if "2023" in example.name or "delay" in example.name else []
    rules = [[]] + rules + ([["--semantics", "2023", "--delay"]] if "delay" in example.name else [])
    for problem in problems(example):
        for beliefs in ("observed", "omniscient"):
            check("plan", ["plan", file, problem, "--format", "json", "--beliefs", beliefs])
        for extra in rules[1:]:
            check("plan", ["plan", file, problem, "--format", "json", "--no-stats", *extra], expect_stats=False)
    for sweep in sweeps(example):
        check("sweep", ["sweep", file, "--sweep", sweep, "--format", "json", "--jobs", "2"])
        for extra in rules[1:]:
            check("sweep", ["sweep", file, "--sweep", sweep, "--format", "json", "--no-stats", *extra], expect_stats=False)

# Failing plans (their failure objects), and a sweep with failures in every kind it meets.
unsolved = check("plan", ["plan", "examples/cooking.hatp", "scenario_c", "--format", "json", "--beliefs", "omniscient"])
if unsolved is not None and unsolved["status"] != "unsolved":
    failures.append("cooking scenario_c should be unsolved with --beliefs omniscient")
check("plan", ["plan", "tests/repl/choices.hatp", "stuck", "--format", "json", "--no-stats"], expect_stats=False)
# The modelling rules' outputs: method weights on a human choice's children, and GOAL failures.
for file in ("tests/planner/modelling/weights.hatp", "tests/planner/modelling/goal_unreachable.hatp"):
    for problem in problems(ROOT / file):
        check("plan", ["plan", file, problem, "--format", "json"])

for failure in failures:
    print("FAIL:", failure)
print(f"{checked} outputs checked against docs/schema/, {len(failures)} problems")
sys.exit(1 if failures or checked < 20 else 0)
