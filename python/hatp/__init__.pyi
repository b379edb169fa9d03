"""Type stubs of the package hatp (the hatp.pyi editors read), for completion and type checks.

Values of the domain (attribute values, step arguments) are strings as the domain writes them
('kitchen', 'true', '3'); option words are the CLI's ('observed', 'omniscient', '2022', '2023').
"""

from os import PathLike
from typing import Any, Callable, Iterator, Literal, Mapping, Optional, Sequence, Union

__version__: str

BeliefWord = Literal["observed", "omniscient"]
SweepBeliefs = Union[Literal["both", "observed", "omniscient"], Sequence[BeliefWord]]
SemanticsWord = Union[Literal["2022", "2023"], int]
AgentWord = Literal["robot", "human"]
DomainValue = Union[bool, int, str]
Path = Union[str, "PathLike[str]"]


class Diagnostic:
    """An error or warning of a domain, with its position (1-based lines and byte columns)."""
    @property
    def severity(self) -> Literal["error", "warning"]: ...
    @property
    def code(self) -> str: ...
    @property
    def message(self) -> str: ...
    @property
    def file(self) -> str: ...
    @property
    def line(self) -> int: ...
    @property
    def column(self) -> int: ...
    @property
    def end_line(self) -> int: ...
    @property
    def end_column(self) -> int: ...
    @property
    def notes(self) -> list[tuple[str, Optional[int], Optional[int]]]:
        """(message, line, column) per note; line and column are None without a position."""


class CheckError(ValueError):
    """A domain has errors; str() is one `FILE:LINE:COL: error: message [CODE]` line each."""
    diagnostics: list[Diagnostic]
    def __init__(self, diagnostics: Sequence[Diagnostic], renderings: Mapping[str, str]) -> None: ...
    @property
    def errors(self) -> list[Diagnostic]: ...
    @property
    def warnings(self) -> list[Diagnostic]: ...
    def render(self, style: Literal["human", "gnu", "json"] = "human") -> str:
        """The diagnostics as `hatp check` prints them."""


class StepperError(ValueError):
    """A stepper could not do what was asked (the message says why)."""


class InstanceValue:
    """An attribute instance and a value, as the domain writes them."""
    @property
    def instance(self) -> str: ...
    @property
    def value(self) -> str: ...


class Divergence:
    """A false belief of the human: what it believes versus the truth."""
    @property
    def instance(self) -> str: ...
    @property
    def believed(self) -> str: ...
    @property
    def truth(self) -> str: ...


class Metrics:
    """The 2023 rules' branch metrics (means over a human choice's children)."""
    @property
    def com(self) -> float: ...
    @property
    def human_wait(self) -> float: ...
    @property
    def length(self) -> float: ...
    @property
    def delay(self) -> float: ...


class Failure:
    """Why a branch or a plan fails."""
    @property
    def kind(self) -> Literal["NA", "IDL", "UNRESOLVED", "LOOP", "ERROR", "LIMIT"]: ...
    @property
    def step(self) -> str:
        """The failing step or task, e.g. 'H:pour_pasta()' (may be empty)."""
    @property
    def message(self) -> str:
        """For ERROR and LIMIT: what happened."""


class Step:
    """One step of a policy: an action, WAIT, IDLE, DELAY or a communication."""
    @property
    def agent(self) -> AgentWord: ...
    @property
    def kind(self) -> Literal["action", "wait", "idle", "communicate", "delay"]: ...
    @property
    def name(self) -> str:
        """The action's name; empty for WAIT, IDLE, DELAY and communications."""
    @property
    def args(self) -> list[str]: ...
    @property
    def cost(self) -> int: ...
    @property
    def payload(self) -> list[InstanceValue]:
        """A communication: what the robot tells."""
    @property
    def divergences(self) -> list[Divergence]:
        """The human's false beliefs after this step."""
    @property
    def text(self) -> str:
        """'R:move(kitchen)', 'H:WAIT', 'R:COM(stove=off)' …"""


class PolicyNode:
    """A run of consecutive steps, ending in a leaf or in a choice between children."""
    @property
    def steps(self) -> list[Step]: ...
    @property
    def choice(self) -> Literal["none", "robot", "human"]: ...
    @property
    def children(self) -> list[int]:
        """Indices into Policy.nodes."""
    @property
    def methods(self) -> list[str]:
        """An alternative of a choice: the methods that produced its first step, outermost first, as 'task.method'."""
    @property
    def selected_child(self) -> Optional[int]:
        """At a robot choice: the position in `children` of the alternative the robot takes (the node is nodes[children[selected_child]]), else None."""
    @property
    def failure(self) -> Optional[Failure]: ...
    @property
    def solved(self) -> bool: ...
    @property
    def value(self) -> float: ...
    @property
    def metrics(self) -> Optional[Metrics]: ...
    @property
    def weight(self) -> int:
        """As an alternative of a human choice: the product of the weights of the methods that produced it (the choice is worth the weighted mean); 1 elsewhere."""


class PlanStats:
    """What the search did."""
    @property
    def nodes(self) -> int: ...
    @property
    def states(self) -> int: ...
    @property
    def millis(self) -> float: ...


class Policy:
    """The robot's policy for one problem (Domain.plan). In Jupyter it draws itself."""
    @property
    def status(self) -> Literal["solved", "unsolved", "limit"]: ...
    @property
    def solved(self) -> bool: ...
    @property
    def failure(self) -> Optional[Failure]: ...
    @property
    def cost(self) -> float: ...
    @property
    def stats(self) -> PlanStats: ...
    @property
    def nodes(self) -> list[PolicyNode]: ...
    @property
    def root(self) -> int: ...
    @property
    def initial_divergences(self) -> list[Divergence]: ...
    @property
    def metrics(self) -> Optional[Metrics]: ...
    @property
    def communicates(self) -> bool: ...
    @property
    def human_waits(self) -> bool: ...
    @property
    def delayed(self) -> bool: ...
    @property
    def non_rel_div(self) -> bool: ...
    def plans(self) -> list[str]:
        """One string per branch, as `hatp plan --format plans` prints them."""
    def plans_truncated(self) -> bool:
        """Whether plans() was capped (some branches left out)."""
    def to_dict(self, stats: bool = True) -> dict[str, Any]:
        """The structure `hatp plan --format json` prints (stats=False: as with --no-stats)."""
    def to_json(self, stats: bool = True) -> str: ...
    def to_dot(self, selected_only: bool = False, domain: str = "", problem: str = "", rules: str = "") -> str: ...
    def to_tree(self, stats: bool = True) -> str: ...
    def to_svg(self, **dot_options: Any) -> str:
        """Drawn by Graphviz's `dot` (RuntimeError without Graphviz)."""
    def _repr_svg_(self) -> Optional[str]: ...


class SweepOutcome:
    """One sweep problem's result in one belief model."""
    @property
    def result(self) -> str:
        """'S' or the failure kind."""
    @property
    def communicates(self) -> bool: ...
    @property
    def human_waits(self) -> bool: ...
    @property
    def delayed(self) -> bool: ...
    @property
    def non_rel_div(self) -> bool: ...
    @property
    def metrics(self) -> Optional[Metrics]: ...
    @property
    def plans(self) -> list[str]: ...
    @property
    def cost(self) -> float: ...
    @property
    def communications(self) -> int:
        """The communications in the printed policy (each shared node once)."""
    @property
    def human_wait_steps(self) -> int:
        """The human WAIT steps in the printed policy (each shared node once)."""
    @property
    def failure(self) -> Optional[Failure]: ...
    @property
    def plans_truncated(self) -> bool: ...


class SweepRow:
    """One problem of a sweep."""
    @property
    def index(self) -> int: ...
    @property
    def values(self) -> list[str]:
        """The value of each dimension, in SweepResult.dimensions order."""
    @property
    def outcomes(self) -> list[SweepOutcome]:
        """One per belief model, in SweepResult.models order."""


class SweepResult:
    """Every problem of a sweep, planned (Domain.sweep); iterate for the rows."""
    @property
    def name(self) -> str: ...
    @property
    def dimensions(self) -> list[str]: ...
    @property
    def models(self) -> list[BeliefWord]: ...
    @property
    def rows(self) -> list[SweepRow]: ...
    @property
    def millis(self) -> float: ...
    @property
    def problems(self) -> int:
        """The problems planned (a shard's: only its own)."""
    def outcome(self, row: SweepRow, beliefs: BeliefWord) -> SweepOutcome: ...
    def __len__(self) -> int: ...
    def __getitem__(self, index: int) -> SweepRow: ...
    def __iter__(self) -> Iterator[SweepRow]: ...
    def to_table(self) -> str: ...
    def to_tsv(self) -> str: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...
    def to_pandas(self) -> Any:
        """A pandas DataFrame: n, the dimensions, then per model M: M, M_com, M_human_wait,
        M_delayed, M_non_rel_div, M_plans."""


class FunctionSignature:
    """An `extern function` declaration."""
    @property
    def name(self) -> str: ...
    @property
    def parameter_names(self) -> list[str]: ...
    @property
    def parameter_types(self) -> list[str]: ...
    @property
    def result_type(self) -> str: ...


class StepperAlternative:
    """One alternative of the next turn."""
    @property
    def steps(self) -> list[Step]: ...
    @property
    def methods(self) -> list[str]: ...
    @property
    def ends_in_success(self) -> bool: ...
    @property
    def failure(self) -> Optional[Failure]: ...
    @property
    def solved(self) -> bool: ...
    @property
    def value(self) -> float: ...
    @property
    def weight(self) -> int:
        """At a human turn: its weight (the product of its methods' weights); 1 at a robot turn."""
    @property
    def text(self) -> str: ...


class StepperOptions:
    """The next turn: who acts, the alternatives, the policy's pick."""
    @property
    def actor(self) -> Optional[AgentWord]: ...
    @property
    def communication(self) -> Optional[Step]: ...
    @property
    def alternatives(self) -> list[StepperAlternative]: ...
    @property
    def chosen(self) -> Optional[int]: ...
    @property
    def failure(self) -> Optional[Failure]: ...
    @property
    def at_end(self) -> bool: ...
    @property
    def error(self) -> str: ...
    @property
    def solved(self) -> bool: ...
    @property
    def value(self) -> float: ...
    @property
    def first_failure(self) -> Optional[Failure]: ...


class StepperExplanation:
    """Why the last communication on the path was needed."""
    @property
    def communication(self) -> Step: ...
    @property
    def step_number(self) -> int: ...
    @property
    def fixed(self) -> list[Divergence]: ...
    @property
    def replanned_from(self) -> int: ...
    @property
    def without(self) -> Policy: ...


class Stepper:
    """A position in a problem's joint tree (the engine of `hatp repl`)."""
    @property
    def problem(self) -> str: ...
    @property
    def step_number(self) -> int: ...
    @property
    def next_actor(self) -> Optional[AgentWord]: ...
    @property
    def at_end(self) -> bool: ...
    @property
    def end_failure(self) -> Optional[Failure]: ...
    @property
    def last_steps(self) -> list[Step]: ...
    def options(self) -> StepperOptions: ...
    def default_alternative(self) -> Optional[int]: ...
    def suggestion(self) -> list[Step]:
        """What the robot should do now (the policy's pick, or the communication before the human acts)."""
    def step(self, alternative: Union[int, str, None] = None) -> list[Step]:
        """Takes an alternative by 0-based index or step text ('H:grab_pasta()'); default: the policy's pick."""
    def back(self) -> None: ...
    def run(self) -> list[Step]: ...
    def state(self) -> dict[str, str]: ...
    def belief(self) -> dict[str, str]: ...
    def diff(self) -> list[Divergence]: ...
    def agenda(self) -> dict[AgentWord, list[str]]: ...
    def policy(self) -> Policy: ...
    def why(self) -> StepperExplanation: ...
    def set(self, instance: str, value: DomainValue, belief: bool = False) -> None: ...
    def instances(self) -> list[str]: ...
    def values(self, instance: str) -> list[str]: ...


class Domain:
    """A checked, compiled domain (hatp.load, hatp.loads)."""
    @property
    def name(self) -> str: ...
    @property
    def problems(self) -> list[str]: ...
    @property
    def sweeps(self) -> list[str]: ...
    @property
    def path(self) -> str: ...
    @property
    def warnings(self) -> list[Diagnostic]: ...
    @property
    def extern_functions(self) -> list[FunctionSignature]: ...
    def constant_id(self, name: str) -> Optional[int]: ...
    def constant_name(self, id: int) -> Optional[str]: ...
    def dump_ir(self) -> str: ...
    def register_function(self, name: str, function: Callable[..., DomainValue],
                          parameter_types: Optional[Sequence[str]] = None, result_type: Optional[str] = None) -> None:
        """Implements `extern function NAME` with a Python callable (checked against the declaration)."""
    def check_overrides(self, problem: str, init: Optional[Mapping[str, DomainValue]] = None,
                        belief: Optional[Mapping[str, DomainValue]] = None,
                        agenda: Optional[Mapping[AgentWord, Sequence[str]]] = None,
                        first: Optional[AgentWord] = None) -> str: ...
    def sweep_problem(self, sweep: str, n: int) -> dict[str, Any]:
        """Problem n of a sweep as plan()'s arguments: {'problem', 'init', 'belief', 'first'}."""
    def plan(self, problem: str, *, beliefs: BeliefWord = "observed", semantics: SemanticsWord = "2022",
             delay: bool = False, max_nodes: int = 0, timeout: float = 0.0, communicate: bool = True,
             init: Optional[Mapping[str, DomainValue]] = None, belief: Optional[Mapping[str, DomainValue]] = None,
             agenda: Optional[Mapping[AgentWord, Sequence[str]]] = None, first: Optional[AgentWord] = None) -> Policy:
        """Plans a problem (the GIL is released meanwhile)."""
    def sweep(self, name: str, *, beliefs: SweepBeliefs = "both", jobs: int = 0, semantics: SemanticsWord = "2022",
              delay: bool = False, max_nodes: int = 0, timeout: float = 0.0,
              shard: Optional[tuple[int, int]] = None,
              progress: Optional[Callable[[int, int], Any]] = None,
              on_row: Optional[Callable[[SweepRow], Any]] = None) -> SweepResult:
        """Plans every problem of a sweep (the GIL is released meanwhile)."""
    def stepper(self, problem: str, *, beliefs: BeliefWord = "observed", semantics: SemanticsWord = "2022",
                delay: bool = False, max_nodes: int = 0, timeout: float = 0.0,
                init: Optional[Mapping[str, DomainValue]] = None, belief: Optional[Mapping[str, DomainValue]] = None,
                agenda: Optional[Mapping[AgentWord, Sequence[str]]] = None,
                first: Optional[AgentWord] = None) -> Stepper: ...


def load(path: Path) -> Domain:
    """Loads and checks a .hatp file (CheckError on errors, OSError if unreadable)."""
def loads(text: str, name: str = "<string>") -> Domain:
    """Loads and checks .hatp text (CheckError on errors)."""
def check(path: Path) -> list[Diagnostic]:
    """Every error and warning of a file, without raising."""
def checks(text: str, name: str = "<string>") -> list[Diagnostic]:
    """Every error and warning of a text, without raising."""
def sweep_shard(domain_path: str, sweep: str, shard_index: int, shard_count: int,
                prepare: Optional[Callable[[Domain], Any]] = None, **options: Any) -> SweepResult:
    """Loads the domain and runs one shard of a sweep (what each Dask worker does)."""
def sweep_distributed(domain_path: Path, sweep: str, client: Any, shards: Optional[int] = None,
                      prepare: Optional[Callable[[Domain], Any]] = None, **options: Any) -> SweepResult:
    """Runs a sweep in shards on a Dask distributed.Client and merges them."""
