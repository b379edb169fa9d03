"""hatp: human-aware task planning for Python.

Load a ``.hatp`` domain, plan its problems, run its sweeps and step through a policy while a
robot executes it. The planning itself is hatp's C++ engine (the same as the ``hatp`` program);
planning and sweeping release the GIL, so several Python threads plan at once.

>>> import hatp
>>> domain = hatp.load("examples/cooking.hatp")
>>> policy = domain.plan("scenario_b")
>>> policy.plans()
['H:move(room) R:add_salt() H:grab_pasta() ...']

See docs/python.md for a tour.
"""

from __future__ import annotations

import shutil
import subprocess

from . import _hatp
from ._hatp import (
    Diagnostic,
    Divergence,
    Domain,
    Failure,
    FunctionSignature,
    InstanceValue,
    Metrics,
    PlanStats,
    Policy,
    PolicyNode,
    Step,
    Stepper,
    StepperAlternative,
    StepperError,
    StepperExplanation,
    StepperOptions,
    SweepOutcome,
    SweepResult,
    SweepRow,
)
from ._distributed import sweep_distributed, sweep_shard

__version__ = _hatp.__version__

__all__ = [
    "CheckError", "Diagnostic", "Divergence", "Domain", "Failure", "FunctionSignature", "InstanceValue",
    "Metrics", "PlanStats", "Policy", "PolicyNode", "Step", "Stepper", "StepperAlternative", "StepperError",
    "StepperExplanation", "StepperOptions", "SweepOutcome", "SweepResult", "SweepRow",
    "check", "checks", "load", "loads", "sweep_distributed", "sweep_shard",
]


class CheckError(ValueError):
    """A domain has errors: ``diagnostics`` lists every error and warning (each a Diagnostic
    with file, line, column, code and message); ``str()`` is one ``FILE:LINE:COL: error: …
    [CODE]`` line each. It pickles (a Dask worker's CheckError reaches the client)."""

    def __init__(self, diagnostics, renderings: dict):
        self.diagnostics: list[Diagnostic] = list(diagnostics)
        self._renderings = dict(renderings)
        super().__init__(self._renderings["gnu"].rstrip("\n"))

    @classmethod
    def _from_report(cls, report: "_hatp._LoadReport") -> "CheckError":
        return cls(report.diagnostics, {style: report.render(style) for style in ("human", "gnu", "json")})

    def __reduce__(self):
        return (CheckError, (self.diagnostics, self._renderings))

    @property
    def errors(self) -> list[Diagnostic]:
        """The diagnostics of severity 'error'."""
        return [d for d in self.diagnostics if d.severity == "error"]

    @property
    def warnings(self) -> list[Diagnostic]:
        """The diagnostics of severity 'warning'."""
        return [d for d in self.diagnostics if d.severity == "warning"]

    def render(self, style: str = "human") -> str:
        """The diagnostics as ``hatp check`` prints them: style 'human' (source line and caret,
        no colour), 'gnu' or 'json'."""
        if style not in self._renderings:
            raise ValueError(f"style must be 'human', 'gnu' or 'json', not {style!r}")
        return self._renderings[style]


def _domain_of(report: "_hatp._LoadReport") -> Domain:
    if report.io_error is not None:
        raise OSError(report.io_error)
    if report.domain is None:
        raise CheckError._from_report(report)
    return report.domain


def load(path) -> Domain:
    """Loads and checks a ``.hatp`` file. Raises CheckError when it has errors, OSError when it
    cannot be read; its warnings are in ``Domain.warnings``."""
    return _domain_of(_hatp._load_file(str(path)))


def loads(text: str, name: str = "<string>") -> Domain:
    """Loads and checks ``.hatp`` text (``name`` is the file name diagnostics show). Raises
    CheckError when it has errors."""
    return _domain_of(_hatp._load_string(text, name))


def check(path) -> list[Diagnostic]:
    """Every error and warning of a ``.hatp`` file, without raising (OSError if unreadable)."""
    report = _hatp._load_file(str(path))
    if report.io_error is not None:
        raise OSError(report.io_error)
    return list(report.diagnostics)


def checks(text: str, name: str = "<string>") -> list[Diagnostic]:
    """Every error and warning of ``.hatp`` text, without raising."""
    return list(_hatp._load_string(text, name).diagnostics)


# --- Policy drawing -------------------------------------------------------------------------

def _policy_to_svg(self: Policy, **dot_options) -> str:
    """The policy drawn as SVG by Graphviz's ``dot`` (raises RuntimeError without Graphviz);
    ``dot_options`` are to_dot's (selected_only, domain, problem, rules)."""
    dot = shutil.which("dot")
    if dot is None:
        raise RuntimeError("drawing a policy needs Graphviz's `dot` program (apt-get install graphviz)")
    done = subprocess.run([dot, "-Tsvg"], input=self.to_dot(**dot_options), capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"`dot -Tsvg` failed on the policy's graph: {done.stderr.strip()}")
    return done.stdout


def _policy_repr_svg(self: Policy):
    """Jupyter's rich display: the policy as SVG (None without Graphviz, so Jupyter shows the
    text instead)."""
    try:
        return _policy_to_svg(self)
    except RuntimeError:
        return None


Policy.to_svg = _policy_to_svg
Policy._repr_svg_ = _policy_repr_svg


# --- Sweeps as DataFrames -------------------------------------------------------------------

def _sweep_columns(self: SweepResult) -> list[str]:
    columns = ["n", *self.dimensions]
    for model in self.models:
        columns += [model, f"{model}_com", f"{model}_human_wait", f"{model}_delayed", f"{model}_non_rel_div",
                    f"{model}_plans", f"{model}_cost", f"{model}_communications", f"{model}_human_wait_steps",
                    f"{model}_failure_step", f"{model}_plans_truncated"]
    return columns


def _sweep_to_pandas(self: SweepResult):
    """The rows as a pandas DataFrame, one row per problem: ``n``, one column per dimension
    (its header), then per belief model ``M``: ``M`` (the result: 'S' or the failure kind),
    ``M_com``, ``M_human_wait``, ``M_delayed``, ``M_non_rel_div`` (bools), ``M_plans`` (list
    of str), ``M_cost`` (float), ``M_communications`` and ``M_human_wait_steps`` (int: how many
    in the printed branches), ``M_failure_step`` (the failing step, or None when solved or when the
    failure names no step) and ``M_plans_truncated`` (bool). Needs pandas."""
    try:
        import pandas
    except ImportError as missing:
        raise ImportError("SweepResult.to_pandas() needs pandas (apt-get install python3-pandas)") from missing
    records = []
    for row in self.rows:
        record = [row.index, *row.values]
        for outcome in row.outcomes:
            failure_step = outcome.failure.step if outcome.failure is not None and outcome.failure.step else None
            record += [outcome.result, outcome.communicates, outcome.human_waits, outcome.delayed,
                       outcome.non_rel_div, list(outcome.plans), outcome.cost, outcome.communications,
                       outcome.human_wait_steps, failure_step, outcome.plans_truncated]
        records.append(record)
    return pandas.DataFrame.from_records(records, columns=_sweep_columns(self))


SweepResult.to_pandas = _sweep_to_pandas
