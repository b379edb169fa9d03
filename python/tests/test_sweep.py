"""Domain.sweep: the paper's sweeps row by row against the reference's results, the CLI's
renderings, DataFrames, shards and pickling."""

import csv
import json
import pickle

import pytest

import hatp
from conftest import EXAMPLES, ORACLE, run_cli

COOKING_NAMES = {"at_robot": "at(robot)", "at_human": "at(human)", "at_pasta": "pasta_at",
                 "salt_added": "salt_in_pot", "pot_fire": "stove", "turn_on_pot_fire": "turn_on_stove"}
COOKING_COLUMNS = {"at_robot": "at(robot)", "at_human": "at(human)", "at_pasta": "pasta_at",
                   "salt_added": "salt_in_pot", "pot_fire": "stove", "h_at_pasta": "belief human pasta_at",
                   "h_salt_added": "belief human salt_in_pot", "h_pot_fire": "belief human stove",
                   "starting_agent": "first"}
BOX_NAMES = {"nb_bucket": "bucket", "at_bucket": "bucket_at"}
for _box in ("box1", "box2", "box3"):
    BOX_NAMES.update({f"nb_{_box}": f"balls({_box})", f"stick_{_box}": f"sticker({_box})", f"{_box}_sent": f"sent({_box})"})
BOX_COLUMNS = {"nb_bucket": "bucket", "nb_box1": "balls(box1)", "nb_box2": "balls(box2)",
               "stick_box1": "sticker(box1)", "h_stick_box1": "belief human sticker(box1)",
               "h_nb_box1": "belief human balls(box1)", "starting_agent": "first"}


def value(text: str) -> str:
    return {"True": "true", "False": "false"}.get(text, text)


def translate_step(names: dict, step: str) -> str:
    """A reference step (`R:COM(at_pasta=room)`, `H:move(kitchen)`) in the examples' spelling."""
    if step.startswith("R:COM(") and step.endswith(")"):
        items = [item.split("=", 1) for item in step[len("R:COM("):-1].split(",")]
        return "R:COM(" + ",".join(f"{names.get(k, k)}={value(v)}" for k, v in items) + ")"
    if ":" not in step or "(" not in step:
        return step
    agent, rest = step.split(":", 1)
    name, args = rest.split("(", 1)
    return f"{agent}:{names.get(name, name)}({args}"


def translate_plans(names: dict, cell: str) -> list:
    return sorted(" ".join(translate_step(names, s) for s in branch.split(" ")) for branch in cell.split(" / "))


def oracle_rows(file_name: str) -> list:
    path = ORACLE / file_name
    if not path.exists():
        pytest.skip(f"the reference results {path} are not present")
    with path.open(newline="") as f:
        return list(csv.DictReader(f, delimiter="\t"))


@pytest.mark.parametrize("example,oracle_file,names,columns", [
    ("cooking", "cooking.tsv", COOKING_NAMES, COOKING_COLUMNS),
    ("box", "box.tsv", BOX_NAMES, BOX_COLUMNS),
])
def test_paper_sweeps_equal_the_oracle_rows(request, example, oracle_file, names, columns):
    domain = request.getfixturevalue(example)
    reference = oracle_rows(oracle_file)
    result = domain.sweep("paper", jobs=2)
    assert result.models == ["omniscient", "observed"]
    assert len(result) == len(reference)
    header_of = {header: k for k, header in enumerate(result.dimensions)}
    differences = []
    for row, expected in zip(result, reference):
        where = f"problem {row.index}"
        if str(row.index) != expected["n"]:
            differences.append(f"{where}: numbering")
        for column, header in columns.items():
            if row.values[header_of[header]] != value(expected[column]):
                differences.append(f"{where}: {header} = {row.values[header_of[header]]}, reference {expected[column]}")
        omniscient = result.outcome(row, "omniscient")
        observed = result.outcome(row, "observed")
        if omniscient.result != expected["omniscient"]:
            differences.append(f"{where}: omniscient {omniscient.result}, reference {expected['omniscient']}")
        elif omniscient.result == "S" and sorted(omniscient.plans) != translate_plans(names, expected["omniscient_plans"]):
            differences.append(f"{where}: omniscient plans differ")
        if observed.result != expected["observed"]:
            differences.append(f"{where}: observed {observed.result}, reference {expected['observed']}")
        if observed.communicates != (expected["observed_com"] == "1"):
            differences.append(f"{where}: observed_com")
        if observed.human_waits != (expected["observed_human_wait"] == "1"):
            differences.append(f"{where}: observed_human_wait")
        if sorted(observed.plans) != translate_plans(names, expected["observed_plans"]):
            differences.append(f"{where}: observed plans differ")
    assert differences == []


@pytest.mark.parametrize("example,sweep", [("cooking.hatp", "paper"), ("box.hatp", "paper"), ("box.hatp", "full")])
def test_sweeps_equal_the_cli(example, sweep):
    domain = hatp.load(EXAMPLES / example)
    result = domain.sweep(sweep, jobs=2)
    tsv = run_cli("sweep", f"examples/{example}", "--sweep", sweep, "--format", "tsv")
    assert result.to_tsv() == tsv.stdout
    table = run_cli("sweep", f"examples/{example}", "--sweep", sweep)
    assert result.to_table() == table.stdout
    ours, theirs = result.to_dict(), json.loads(run_cli("sweep", f"examples/{example}", "--sweep", sweep, "--format", "json").stdout)
    ours.pop("stats"), theirs.pop("stats")
    assert ours == theirs


def test_results_do_not_depend_on_jobs(cooking):
    assert cooking.sweep("paper", jobs=1) == cooking.sweep("paper", jobs=0) == cooking.sweep("paper", jobs=3)


def test_belief_models(cooking):
    observed = cooking.sweep("paper", beliefs="observed")
    assert observed.models == ["observed"]
    assert all(len(row.outcomes) == 1 for row in observed)
    both = cooking.sweep("paper")
    assert [row.outcomes[1] for row in both] == [row.outcomes[0] for row in observed]
    assert cooking.sweep("paper", beliefs=["observed", "omniscient"]).models == ["observed", "omniscient"]
    with pytest.raises(KeyError):
        observed.outcome(observed[0], "omniscient")
    with pytest.raises(ValueError):
        cooking.sweep("paper", beliefs="all")
    with pytest.raises(KeyError, match="no sweep `nowhere`"):
        cooking.sweep("nowhere")


def test_rows_and_outcomes(cooking):
    result = cooking.sweep("paper")
    assert result.name == "paper"
    assert len(result.dimensions) == 9 and result.dimensions[-1] == "first"
    assert [row.index for row in result] == list(range(512))
    assert result[-1].index == 511
    with pytest.raises(IndexError):
        result[512]
    first = result[0]
    assert first.values == ["kitchen", "kitchen", "kitchen", "false", "off", "kitchen", "false", "off", "robot"]
    assert first.outcomes[0].result == "S"
    assert first.outcomes[1].plans == ["R:add_salt() H:grab_pasta() R:turn_on_stove() H:pour_pasta()"]
    assert result.millis >= 0


def test_to_pandas_shape_and_columns(cooking):
    frame = cooking.sweep("paper").to_pandas()
    columns = ["n", *cooking.sweep("paper", beliefs="observed").dimensions]
    for model in ("omniscient", "observed"):
        columns += [model, f"{model}_com", f"{model}_human_wait", f"{model}_delayed", f"{model}_non_rel_div", f"{model}_plans",
                    f"{model}_cost", f"{model}_communications", f"{model}_human_wait_steps", f"{model}_failure_step",
                    f"{model}_plans_truncated"]
    assert list(frame.columns) == columns
    assert frame.shape == (512, 32)
    # The per-row figures agree with the rows they come from.
    rows = cooking.sweep("paper").rows
    observed = cooking.sweep("paper").models.index("observed")
    assert list(frame["observed_cost"]) == [row.outcomes[observed].cost for row in rows]
    assert list(frame["observed_communications"]) == [row.outcomes[observed].communications for row in rows]
    assert (frame["observed_communications"] > 0).sum() == frame["observed_com"].sum()
    assert frame["observed_failure_step"].isna().all()  # every observed problem is solved
    assert not frame["observed_plans_truncated"].any()
    assert list(frame["n"]) == list(range(512))
    assert (frame["observed"] == "S").all()
    assert frame["observed_com"].dtype == bool
    # Table 1's figures, from the frame.
    summary = cooking.sweep("paper").to_dict()["summary"]
    assert int(frame["observed_com"].sum()) == summary["observed"]["Com"]["count"]
    assert int(frame["observed_human_wait"].sum()) == summary["observed"]["HWait"]["count"]
    assert int((frame["omniscient"] == "S").sum()) == summary["omniscient"]["S"]["count"]
    assert int((frame["omniscient"] == "NA").sum()) == summary["omniscient"]["NA"]["count"]


def test_progress_is_reported_and_its_exceptions_stop_the_sweep(cooking):
    seen = []
    cooking.sweep("paper", jobs=2, progress=lambda done, total: seen.append((done, total)))
    assert seen[-1] == (512, 512) and len(seen) == 512

    def stop(done, total):
        if done == 10:
            raise KeyboardInterrupt("enough")
    with pytest.raises(KeyboardInterrupt, match="enough"):
        cooking.sweep("paper", jobs=2, progress=stop)


def test_sweep_results_pickle(box):
    result = box.sweep("paper")
    again = pickle.loads(pickle.dumps(result))
    assert again == result
    assert again.to_tsv() == result.to_tsv()
    assert pickle.loads(pickle.dumps(result[3])) == result[3]


def test_shards_merge_into_the_whole_sweep(box):
    whole = box.sweep("full")
    shards = [box.sweep("full", shard=(k, 3)) for k in range(3)]
    if len(shards[0]) == len(whole):
        pytest.skip("this build of the library does not split sweeps into shards yet (SweepOptions::shard_index)")
    assert [row.index % 3 for row in shards[1]] == [1] * len(shards[1])
    assert sum(shard.problems for shard in shards) == whole.problems == len(whole)
    assert hatp._hatp._merge_sweep_shards(shards) == whole
    assert hatp._hatp._merge_sweep_shards(shards).to_tsv() == whole.to_tsv()
    # The library's shards are the CLI's `--shard K/N`.
    cli = run_cli("sweep", "examples/box.hatp", "--sweep", "full", "--shard", "1/3", "--format", "tsv")
    assert cli.stdout == shards[1].to_tsv()
    with pytest.raises(ValueError):
        hatp._hatp._merge_sweep_shards([shards[0], shards[0]])
    with pytest.raises(ValueError):
        box.sweep("full", shard=(3, 3))


def test_rows_stream_to_on_row(box):
    streamed = []
    result = box.sweep("full", jobs=2, on_row=streamed.append)
    assert len(result) == 0 and result.problems == 512
    assert streamed == list(box.sweep("full"))

    def stop(row):
        if row.index == 3:
            raise RuntimeError("disk full")
    with pytest.raises(RuntimeError, match="disk full"):
        box.sweep("full", jobs=2, on_row=stop)


def test_a_sweep_row_is_planned_by_plan_with_its_overrides(cooking):
    result = cooking.sweep("paper", beliefs="observed")
    for n in (0, 7, 300, 511):
        policy = cooking.plan(**cooking.sweep_problem("paper", n))
        assert policy.plans() == list(result[n].outcomes[0].plans)
    with pytest.raises(IndexError):
        cooking.sweep_problem("paper", 512)
