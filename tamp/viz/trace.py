"""Pictures of a stream-planner `Trace`: what was instantiated, what the search proposed, how far
each skeleton bound, which streams failed, where the time went.

Each ``draw_*`` function draws on a matplotlib `Axes` it is given (or on a new figure) and returns
the figure; `draw_trace` puts them all on one page. Figures are made without pyplot, so nothing
global changes: a notebook shows a returned figure as it shows any other value.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from dataclasses import dataclass

from matplotlib.axes import Axes
from matplotlib.figure import Figure

from tamp.streams import SolveResult, Trace
from tamp.viz._figures import axes_on

_GOOD, _EMPTY, _ERROR, _PLAIN = "#4c9a5b", "#d9a13b", "#c0392b", "#8a8f98"
_OUTCOME_COLOURS = {"solved": _GOOD, "failed": _ERROR, "exhausted": _ERROR}


@dataclass(frozen=True)
class StreamSummary:
    """How one stream fared over a solve."""

    stream: str
    calls: int
    produced: int
    """Calls that produced at least one output tuple (for a test: that held)."""
    errors: int
    """Calls whose binding raised."""
    seconds: float

    @property
    def failed(self) -> int:
        return self.calls - self.produced


def stream_summaries(trace: Trace) -> tuple[StreamSummary, ...]:
    """One row per stream, in the order the streams were first called."""
    rows: dict[str, list[float]] = {}
    for call in trace.calls:
        row = rows.setdefault(call.stream, [0, 0, 0, 0.0])
        row[0] += 1
        row[1] += not call.failed
        row[2] += bool(call.error)
        row[3] += call.seconds
    return tuple(
        StreamSummary(name, int(c), int(p), int(e), s) for name, (c, p, e, s) in rows.items()
    )


@dataclass(frozen=True)
class StreamGraph:
    """The stream-instantiation graph of the calls made: objects feed stream instances, which
    make new objects. `layer` is the column each node is drawn in (objects even, instances odd)."""

    objects: dict[str, int]
    """Object name -> layer."""
    instances: dict[tuple[str, tuple[str, ...]], int]
    """(stream, inputs) -> layer."""
    outputs: dict[tuple[str, tuple[str, ...]], tuple[str, ...]]
    """The objects each instance made."""
    calls: Counter[tuple[str, tuple[str, ...]]]
    produced: Counter[tuple[str, tuple[str, ...]]]
    errors: Counter[tuple[str, tuple[str, ...]]]


def stream_graph(trace: Trace) -> StreamGraph:
    """The graph of `trace`'s calls; objects no call made (the problem's own) are in layer 0."""
    objects: dict[str, int] = {}
    instances: dict[tuple[str, tuple[str, ...]], int] = {}
    outputs: dict[tuple[str, tuple[str, ...]], tuple[str, ...]] = defaultdict(tuple)
    calls: Counter[tuple[str, tuple[str, ...]]] = Counter()
    produced: Counter[tuple[str, tuple[str, ...]]] = Counter()
    errors: Counter[tuple[str, tuple[str, ...]]] = Counter()
    for call in trace.calls:  # calls come in causal order: an input exists before it is used
        key = (call.stream, call.inputs)
        for name in call.inputs:
            objects.setdefault(name, 0)
        layer = 1 + max((objects[name] for name in call.inputs), default=0)
        instances.setdefault(key, layer)
        calls[key] += 1
        produced[key] += not call.failed
        errors[key] += bool(call.error)
        for output in call.outputs:
            for name in output:
                if name not in objects:
                    objects[name] = instances[key] + 1
                    outputs[key] += (name,)
    return StreamGraph(objects, instances, dict(outputs), calls, produced, errors)


def draw_stream_graph(trace: Trace, ax: Axes | None = None, *, max_instances: int = 40) -> Figure:
    """Objects (grey) and stream instances, coloured by how their calls went: green made
    something, amber never did, red raised. Each instance says ``made/calls``."""
    figure, ax = axes_on(ax, (12, 6))
    graph = stream_graph(trace)
    shown = dict(list(graph.instances.items())[:max_instances])
    names = {n for key in shown for n in (*key[1], *graph.outputs.get(key, ()))}
    columns: dict[int, list[str]] = defaultdict(list)
    position: dict[str, tuple[float, float]] = {}
    for name, layer in graph.objects.items():
        if name in names:
            columns[layer].append(name)
    for key, layer in shown.items():
        columns[layer].append(_instance_id(key))
    for layer, nodes in columns.items():
        for row, node in enumerate(nodes):
            position[node] = (float(layer), -row + (len(nodes) - 1) / 2)
    for key in shown:
        x, y = position[_instance_id(key)]
        for name in key[1]:
            ax.annotate(
                "", (x, y), position[name], arrowprops={"arrowstyle": "->", "color": "#bbb"}
            )
        for name in graph.outputs.get(key, ()):
            ax.annotate(
                "", position[name], (x, y), arrowprops={"arrowstyle": "->", "color": "#bbb"}
            )
    for name in names:
        ax.text(*position[name], name, ha="center", va="center", fontsize=7,
                bbox={"boxstyle": "round", "fc": "#eceff3", "ec": _PLAIN})  # fmt: skip
    for key in shown:
        colour = _ERROR if graph.errors[key] else _GOOD if graph.produced[key] else _EMPTY
        label = f"{key[0]}\n{graph.produced[key]}/{graph.calls[key]}"
        ax.text(*position[_instance_id(key)], label, ha="center", va="center", fontsize=7,
                color="white", bbox={"boxstyle": "square", "fc": colour, "ec": colour})  # fmt: skip
    hidden = len(graph.instances) - len(shown)
    title = f"stream instances: {len(graph.instances)}, calls: {len(trace.calls)}"
    ax.set_title(title + (f" ({hidden} instances not drawn)" if hidden else ""), fontsize=9)
    if position:
        xs = [x for x, _ in position.values()]
        ys = [y for _, y in position.values()]
        ax.set_xlim(min(xs) - 0.6, max(xs) + 0.6)
        ax.set_ylim(min(ys) - 0.8, max(ys) + 0.8)
    ax.set_axis_off()
    return figure


def _instance_id(key: tuple[str, tuple[str, ...]]) -> str:
    return f"{key[0]}({' '.join(key[1])})"


def draw_skeletons(trace: Trace, ax: Axes | None = None) -> Figure:
    """Each skeleton's stream plan (grey) and the steps its bindings reached (coloured by its
    outcome), with the binding attempts made; skeletons the search found again are counted in
    the title, not drawn."""
    figure, ax = axes_on(ax, (6, 3))
    skeletons = [s for s in trace.skeletons if s.outcome != "duplicate"]
    for row, skeleton in enumerate(skeletons):
        ax.barh(row, len(skeleton.stream_plan), color="#e3e6ea")
        colour = _OUTCOME_COLOURS.get(skeleton.outcome, _EMPTY)
        ax.barh(row, skeleton.bound, color=colour, height=0.5)
        ax.text(len(skeleton.stream_plan) + 0.1, row,
                f"{skeleton.outcome}, {skeleton.attempts} attempts", va="center", fontsize=7)  # fmt: skip
    labels = [f"#{s.index} (it. {s.iteration})" for s in skeletons]
    ax.set_yticks(range(len(skeletons)), labels, fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("stream plan steps bound")
    again = len(trace.skeletons) - len(skeletons)
    ax.set_title(
        f"skeletons: {len(skeletons)}" + (f" ({again} found again)" if again else ""), fontsize=9
    )
    if not skeletons:
        ax.text(0.5, 0.5, "no optimistic plan was found", ha="center", transform=ax.transAxes)
    return figure


def draw_calls(trace: Trace, ax: Axes | None = None) -> Figure:
    """Calls per stream: those that made something, those that made nothing, those that raised;
    and the seconds they took."""
    figure, ax = axes_on(ax, (6, 3))
    rows = stream_summaries(trace)
    for row, summary in enumerate(rows):
        empty = summary.failed - summary.errors
        ax.barh(row, summary.produced, color=_GOOD)
        ax.barh(row, empty, left=summary.produced, color=_EMPTY)
        ax.barh(row, summary.errors, left=summary.produced + empty, color=_ERROR)
        ax.text(summary.calls + 0.2, row, f"{summary.seconds:.2f} s", va="center", fontsize=7)
    ax.set_yticks(range(len(rows)), [r.stream for r in rows], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("calls (made something / nothing / raised)")
    ax.set_title(f"stream calls: {len(trace.calls)}", fontsize=9)
    return figure


def draw_phases(trace: Trace, ax: Axes | None = None) -> Figure:
    """Wall time per phase of the solve."""
    figure, ax = axes_on(ax, (6, 2))
    phases = {k: v for k, v in trace.seconds.items() if k != "total"}
    ax.barh(list(phases), list(phases.values()), color=_PLAIN)
    ax.invert_yaxis()
    ax.set_xlabel("seconds")
    ax.set_title(f"time per phase (total {trace.seconds.get('total', 0.0):.2f} s)", fontsize=9)
    return figure


def draw_iterations(
    trace: Trace, ax: Axes | None = None, *, width: int = 70, rows: int = 24
) -> Figure:
    """Each iteration's complexity limit, optimistic problem size, search effort and the
    optimistic plan it found (shortened to `width` characters); the last `rows` iterations
    when there are more."""
    shown = trace.iterations[-rows:]
    figure, ax = axes_on(ax, (12, 0.4 + 0.3 * len(shown)))
    header = [
        "it.",
        "limit",
        "facts",
        "actions",
        "expanded",
        "search s",
        "skeleton",
        "optimistic plan",
    ]
    cells = [
        [
            str(i.index),
            str(i.complexity_limit),
            str(i.optimistic_facts),
            str(i.grounded_actions),
            str(i.expansions),
            f"{i.search_seconds:.3f}",
            "" if i.skeleton is None else f"#{i.skeleton}",
            _shorten(" ".join(i.optimistic_plan), width) if i.optimistic_plan else "none",
        ]
        for i in shown
    ]
    ax.set_axis_off()
    if cells:
        table = ax.table(cells, colLabels=header, loc="upper left", cellLoc="left")
        table.auto_set_font_size(False)
        table.set_fontsize(7)
        table.auto_set_column_width(list(range(len(header))))
    hidden = len(trace.iterations) - len(shown)
    ax.set_title(
        f"iterations: {len(trace.iterations)}" + (f" (the last {len(shown)})" if hidden else ""),
        fontsize=9,
    )
    return figure


def _shorten(text: str, width: int) -> str:
    return text if len(text) <= width else text[: width - 1] + "…"


def draw_trace(result: SolveResult) -> Figure:
    """Every picture of `result`'s trace on one page, titled with the status and reason."""
    trace = result.trace
    figure = Figure(figsize=(14, 11), layout="constrained")
    grid = figure.add_gridspec(3, 2, height_ratios=[1.4, 1.0, 0.9])
    draw_stream_graph(trace, figure.add_subplot(grid[0, :]))
    draw_skeletons(trace, figure.add_subplot(grid[1, 0]))
    draw_calls(trace, figure.add_subplot(grid[1, 1]))
    draw_iterations(trace, figure.add_subplot(grid[2, 0]))
    draw_phases(trace, figure.add_subplot(grid[2, 1]))
    status = result.status.value + (f": {result.reason}" if result.reason else "")
    figure.suptitle(f"{status}; plan of {len(result.plan)} actions", fontsize=11)
    return figure
