"""docs/python.md's examples run: every ```python block in order, in one namespace, from a
scratch directory that has the examples (the ROS sketch needs rclpy and is left out)."""

import os
import re

import pytest

from conftest import REPO


def python_blocks():
    text = (REPO / "docs" / "python.md").read_text()
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_docs_have_examples():
    assert len(python_blocks()) >= 10


def test_docs_examples_run(tmp_path, monkeypatch, capsys):
    pytest.importorskip("matplotlib")
    (tmp_path / "examples").symlink_to(REPO / "examples")
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "docs_python_md"}
    for block in python_blocks():
        if "rclpy" in block:
            continue
        exec(compile(block, "docs/python.md", "exec"), namespace)  # noqa: S102 - our own docs
    printed = capsys.readouterr().out
    assert "cooking ['scenario_a', 'scenario_b', 'scenario_c', 'base'] ['paper']" in printed
    assert "E0" in printed  # the CheckError example printed its diagnostic
    assert "robot says R:COM(salt_in_pot=true)" in printed
    assert "done: success" in printed
    assert "['R:go(room)']" in printed
    assert (tmp_path / "table1.png").stat().st_size > 0
    assert (tmp_path / "scenario_b.svg").read_text().startswith("<?xml")
