"""The stream planning algorithms: adaptive (the default), focused and incremental.

See `reference/stream-planning.md` for the ideas; in short:
- incremental calls every stream instance once per round and plans on real values only;
- focused plans on optimistic facts, binds the plan's streams once, and replans, failed instances
  made more expensive; an instance that gave nothing but may give more is called again first,
  for as long as the search that would plan the skeleton again took (`search_sample_ratio`);
- adaptive keeps a queue of skeletons and their partial bindings, and alternates optimistic
  search with sampling of the queue, `search_sample_ratio` seconds of sampling per second of
  search (or `round_attempts` binding attempts per round), so that no skeleton starves and
  none hogs the time; while a round of sampling gets some binding further than any before it,
  the next round samples again instead of searching.
"""

from __future__ import annotations

import heapq
import itertools
import math
import sys
import time
from dataclasses import dataclass, replace

from tamp.deadline import Deadline
from tamp.errors import DeadlineExceeded, PlannerError
from tamp.grounding import Database
from tamp.search import PlanResult, PlanStep, plan
from tamp.streams._blocked import blocked_task
from tamp.streams._config import SolveConfig
from tamp.streams._context import SolveContext
from tamp.streams._effort import is_stream_action, priced_task, prices, uses
from tamp.streams._guard import GRACE, HardStop, hard_limit
from tamp.streams._optimistic import Optimistic, build_task, domain_join, instantiate, make_joins
from tamp.streams._problem import StreamProblem
from tamp.streams._skeleton import (
    PartialBinding,
    SharedConflict,
    Skeleton,
    advance,
    finish,
    remaining_effort,
    retrace,
)
from tamp.streams._trace import IterationTrace, PlanAction, SolveResult, SolveStatus

_MIN_SAMPLE_SECONDS = 0.002


@dataclass
class _Outcome:
    status: SolveStatus
    plan: list[PlanStep]
    cost: float | None
    reason: str = ""


class _SearchesSpent(Exception):
    """`SolveConfig.max_searches` searches were made; `solve` reports it."""


def _count_search(config: SolveConfig, made: int) -> None:
    """Before a search, `made` of them done: stop if they are all spent."""
    if config.max_searches is not None and made >= config.max_searches:
        raise _SearchesSpent


class _Search:
    """Optimistic planning, shared by focused and adaptive."""

    def __init__(self, context: SolveContext, config: SolveConfig) -> None:
        self.context = context
        self.config = config
        self.joins = make_joins(context)
        self.uses = uses(context.problem.task)
        self.iteration = 0
        self.cost_bound = math.inf

    def plan(self, limit: int) -> tuple[Optimistic, PlanResult, float]:
        context, trace = self.context, self.context.trace
        _count_search(self.config, self.iteration)
        self.iteration += 1
        start = time.perf_counter()
        config = self.config
        optimistic = instantiate(context, limit, self.joins)
        found = prices(optimistic, self.uses, config.effort_weight, config.effort_threshold)
        instantiated = time.perf_counter()
        trace.add_time("instantiate", instantiated - start)
        # Until there is a plan to improve on, optimistic problems are searched by length, as
        # lama-first does: the first plan comes sooner, and its real cost is known only after
        # binding anyway. Once costs are to be improved, they are searched by cost. Either way
        # stream efforts are costs too: with a price to pay, unit costs are compiled in.
        by_length = config.unit_costs or (
            math.isinf(self.cost_bound) and math.isinf(config.success_cost)
        )
        cost_type = "unit" if by_length else config.planner.cost_type
        if found.any:
            task = priced_task(context, optimistic, self.uses, found, unit_costs=by_length)
            cost_type = "action"
        else:
            task = build_task(
                context,
                {**optimistic.real, **optimistic.facts},
                optimistic.function_values,
                "optimistic",
            )
        planner = replace(
            config.planner,
            cost_type=cost_type,
            timeout=max(context.deadline.remaining(), 0.001),
            cost_bound=self.cost_bound,
        )
        task = blocked_task(task, context.problem.streams.streams, context.blocked)
        result = plan(task, planner)
        if result.solved:
            result = replace(
                result, plan=tuple(s for s in result.plan if not is_stream_action(s.name))
            )
        searched = time.perf_counter()
        context.search_seconds += searched - instantiated
        context.searches += 1
        trace.add_time("search", searched - instantiated)
        trace.iterations.append(
            IterationTrace(
                index=self.iteration,
                complexity_limit=limit,
                optimistic_facts=len(optimistic.facts),
                optimistic_plan=tuple(str(s) for s in result.plan) if result.solved else None,
                search_seconds=searched - start,
                grounded_actions=result.statistics.grounded_actions,
                expansions=result.statistics.expansions,
            )
        )
        return optimistic, result, searched - start

    def skeleton(self, optimistic: Optimistic, result: PlanResult) -> Skeleton | None:
        """The plan's skeleton; None if it used a stream's shared placeholders for two things,
        which makes those streams' placeholders their instances' own from now on (the next
        search plans with them)."""
        start = time.perf_counter()
        trace = self.context.trace
        try:
            skeleton = retrace(
                self.context,
                optimistic,
                result.plan,
                len(trace.skeletons),
                self.iteration,
                self.config,
            )
        except SharedConflict as conflict:
            self.context.unique_streams |= conflict.streams
            trace.add_time("retrace", time.perf_counter() - start)
            return None
        trace.skeletons.append(skeleton.trace)
        trace.iterations[-1].skeleton = skeleton.trace.index
        trace.add_time("retrace", time.perf_counter() - start)
        return skeleton

    def record(self, outcome: tuple[list[PlanStep], float]) -> None:
        """Keep a plan found if it is the cheapest yet; later searches must beat its cost."""
        best = self.context.best
        if best is None or outcome[1] < best[1]:
            self.context.best = outcome
            self.cost_bound = outcome[1]
            self.context.trace.solutions.append((self.context.elapsed(), outcome[1]))


def _finish(context: SolveContext, binding: PartialBinding) -> tuple[list[PlanStep], float] | str:
    start = time.perf_counter()
    outcome = finish(context, binding)
    context.trace.add_time("validate", time.perf_counter() - start)
    binding.skeleton.trace.outcome = (
        "solved" if not isinstance(outcome, str) else f"failed: {outcome}"
    )
    return outcome


def _no_plan(
    best: tuple[list[PlanStep], float] | None, status: SolveStatus, reason: str
) -> _Outcome:
    if best is not None:
        return _Outcome(SolveStatus.SOLVED, best[0], best[1], f"best plan found; then: {reason}")
    return _Outcome(status, [], None, reason)


def _timed_out(context: SolveContext, config: SolveConfig) -> _Outcome:
    """The best plan found, if any, once the time limit is reached."""
    reason = f"the time limit of {config.timeout:g} s was reached"
    return _no_plan(context.best, SolveStatus.TIMEOUT, reason)


def _adaptive(context: SolveContext, config: SolveConfig) -> _Outcome:
    search = _Search(context, config)
    deadline = context.deadline
    limit = config.initial_complexity
    queue: list[tuple[float, int, int, PartialBinding]] = []
    counter = itertools.count()
    skeletons: dict[tuple[str, ...], Skeleton] = {}
    order: list[Skeleton] = []
    stale_version: tuple[int, int] | None = None

    def push(binding: PartialBinding) -> None:
        # Fewest visits plus least remaining effort first: a new skeleton is bound at once, a
        # binding whose sampler keeps giving values that fail downstream yields to its parents
        # (depth first on an endless sampler never came back up: Tight's second block sampled
        # for ever beside a first one placed where it left no room), and a skeleton whose
        # remaining streams keep failing yields to others.
        priority = binding.visits + remaining_effort(context, binding)
        heapq.heappush(queue, (priority, -binding.index, next(counter), binding))

    progressed = False  # a binding got further than any before it in the last round
    search_seconds = _MIN_SAMPLE_SECONDS
    while not deadline.expired():
        version = (len(context.trace.calls), limit)
        # While a skeleton binds further each round, it is finished before another is looked
        # for: Coffee Preparation's first plan searched five more times while its first
        # skeleton bound, at ever higher complexities, and got that skeleton back
        # (docs/experiments.md, adaptive-finish-first). Search resumes after a round
        # without progress; a round lasts as long as the last search.
        finishing = progressed and bool(queue)
        if not finishing and version != stale_version:
            optimistic, result, search_seconds = search.plan(limit)
            if result.solved:
                skeleton = search.skeleton(optimistic, result)
                if skeleton is None:
                    continue  # search again, with the conflated streams' placeholders apart
                existing = skeletons.get(skeleton.key)
                if existing is None or existing.alive <= 0 or existing.retired:
                    skeletons[skeleton.key] = skeleton
                    order.append(skeleton)
                    skeleton.alive = 1
                    push(PartialBinding(skeleton))
                    live = [s for s in order if s.alive > 0 and not s.retired]
                    if config.max_skeletons is not None and len(live) > config.max_skeletons:
                        live[0].retire("dropped: too many skeletons")
                else:
                    skeleton.trace.outcome = "duplicate"
                stale_version = None
            elif result.status.value == "timeout":
                break
            elif optimistic.cut and limit < config.max_complexity:
                limit += 1
                continue
            elif not queue:
                return _no_plan(
                    context.best, SolveStatus.INFEASIBLE, _infeasible(optimistic, limit, config)
                )
            else:
                stale_version = version
        elif not queue:
            return _no_plan(
                context.best,
                SolveStatus.INFEASIBLE,
                "every skeleton failed and nothing new can be sampled",
            )
        sample_until = time.perf_counter() + max(
            config.search_sample_ratio * search_seconds, _MIN_SAMPLE_SECONDS
        )
        sample_start = time.perf_counter()
        processed = 0
        progressed = False
        while queue and _round_on(config, processed, sample_until) and not deadline.expired():
            _, _, _, binding = heapq.heappop(queue)
            skeleton = binding.skeleton
            if skeleton.optimistic_cost >= search.cost_bound:
                skeleton.retire("pruned: cannot beat the best plan")
            if skeleton.retired:
                skeleton.alive -= 1
                continue
            skeleton.trace.attempts += 1
            binding.visits += 1
            processed += 1
            reached = skeleton.trace.bound
            child: PartialBinding | None
            if binding.complete:  # nothing to sample: the optimistic plan was real already
                child, alive = binding, False
            else:
                child, alive = advance(context, binding)
                skeleton.tried(context, binding.index, child is not None)
            if skeleton.trace.bound > reached:
                skeleton.progressed_at = skeleton.trace.attempts
                progressed = True
            elif (
                skeleton.trace.attempts - skeleton.progressed_at
                > config.stall_attempts_per_stream * len(skeleton.stream_plan)
            ):
                # No binding got further for a long time: set it aside. Its instances were called,
                # so their complexity rose and the optimistic planner will look elsewhere.
                skeleton.retire("stalled")
            elif skeleton.hopeless(context, config.stall_attempts_per_stream):
                skeleton.retire("stalled: an entry keeps failing")
            if alive:
                push(binding)
            else:
                skeleton.alive -= 1
            if child is None:
                if skeleton.alive <= 0 and skeleton.trace.outcome == "queued":
                    skeleton.trace.outcome = "exhausted"
                continue
            if not child.complete:
                skeleton.alive += 1
                push(child)
                continue
            outcome = _finish(context, child)
            if isinstance(outcome, str):
                continue
            search.record(outcome)
            if outcome[1] <= config.success_cost:
                context.trace.add_time("sample", time.perf_counter() - sample_start)
                return _Outcome(SolveStatus.SOLVED, outcome[0], outcome[1])
        context.trace.add_time("sample", time.perf_counter() - sample_start)
    return _timed_out(context, config)


def _round_on(config: SolveConfig, processed: int, until: float) -> bool:
    """Whether a round of sampling that has made `processed` attempts goes on."""
    if config.round_attempts is not None:
        return processed < config.round_attempts
    return processed == 0 or time.perf_counter() < until


def _infeasible(optimistic: Optimistic, limit: int, config: SolveConfig) -> str:
    if optimistic.cut:
        return f"no optimistic plan up to complexity {limit} (max_complexity = {config.max_complexity})"
    return "no plan exists even if every stream instance succeeded"


def _focused(context: SolveContext, config: SolveConfig) -> _Outcome:
    search = _Search(context, config)
    limit = config.initial_complexity
    while not context.deadline.expired():
        optimistic, result, search_seconds = search.plan(limit)
        if not result.solved:
            if result.status.value == "timeout":
                break
            if optimistic.cut and limit < config.max_complexity:
                limit += 1
                continue
            return _no_plan(
                context.best, SolveStatus.INFEASIBLE, _infeasible(optimistic, limit, config)
            )
        skeleton = search.skeleton(optimistic, result)
        if skeleton is None:
            continue
        start = time.perf_counter()
        until = start + config.search_sample_ratio * search_seconds
        binding: PartialBinding | None = PartialBinding(skeleton)
        retries = 0
        while binding is not None and not binding.complete and not context.deadline.expired():
            skeleton.trace.attempts += 1
            child, alive = advance(context, binding, fresh=True)
            if child is None and alive and _round_on(config, retries + 1, until):
                # Nothing this call, but the instance may give more: calling it again costs
                # less than the search that would plan this skeleton again (an inverse
                # kinematics found once in a hundred calls made focused replan 500 times in
                # 30 s, docs/experiments.md).
                retries += 1
                continue
            binding = child
        context.trace.add_time("sample", time.perf_counter() - start)
        if binding is None or not binding.complete:
            skeleton.trace.outcome = "failed"
            continue
        outcome = _finish(context, binding)
        if isinstance(outcome, str):
            continue
        search.record(outcome)
        if outcome[1] <= config.success_cost:
            return _Outcome(SolveStatus.SOLVED, outcome[0], outcome[1])
    return _timed_out(context, config)


def _incremental(context: SolveContext, config: SolveConfig) -> _Outcome:
    if any(s.fluents for s in context.problem.streams.streams):
        raise PlannerError(
            "the incremental algorithm does not support fluent streams; use adaptive or focused"
        )
    joins = make_joins(context)
    files = context.problem.streams
    iteration = 0
    while not context.deadline.expired():
        _count_search(config, iteration)
        iteration += 1
        database = Database()
        for atom in context.facts:
            database.add(atom[0], atom[1:])
        start = time.perf_counter()
        values: dict[tuple[str, tuple[str, ...]], float] = {}
        for function in files.functions:
            for binding in joins[function.name].bindings(database):
                inputs = tuple(binding[p.name] for p in function.inputs)
                value = context.evaluate_function(function.name, inputs)
                if value is not None:
                    values[(function.name, inputs)] = value
        for predicate in files.predicates:
            join = joins.get(predicate.name)
            if join is None:
                join = joins[predicate.name] = domain_join(
                    context, predicate.inputs, predicate.domain
                )
            for binding in join.bindings(database):
                context.evaluate_external(
                    (predicate.name, *(binding[p.name] for p in predicate.inputs))
                )
        task = build_task(context, list(context.facts), values, "incremental")
        planner = replace(
            config.planner,
            cost_type="unit" if config.unit_costs else config.planner.cost_type,
            timeout=max(context.deadline.remaining(), 0.001),
        )
        result = plan(task, planner)
        seconds = time.perf_counter() - start
        context.trace.add_time("search", seconds)
        context.trace.iterations.append(
            IterationTrace(
                iteration,
                iteration - 1,
                0,
                tuple(str(s) for s in result.plan) if result.solved else None,
                seconds,
            )
        )
        if result.solved:
            return _Outcome(SolveStatus.SOLVED, list(result.plan), result.cost)
        if result.status.value == "timeout":
            break
        start = time.perf_counter()
        called = 0
        for stream in files.streams:
            for binding in list(joins[stream.name].bindings(database)):
                instance = context.instance(stream, tuple(binding[p.name] for p in stream.inputs))
                if not instance.exhausted:
                    context.call(instance)
                    called += 1
                if context.deadline.expired():
                    break
        context.trace.add_time("sample", time.perf_counter() - start)
        if called == 0:
            return _Outcome(
                SolveStatus.INFEASIBLE,
                [],
                None,
                "every stream instance is exhausted and no plan exists",
            )
    return _timed_out(context, config)


_ALGORITHMS = {"adaptive": _adaptive, "focused": _focused, "incremental": _incremental}


def solve(problem: StreamProblem, config: SolveConfig | None = None) -> SolveResult:
    """Find a plan whose continuous arguments come from the problem's streams."""
    config = config or SolveConfig()
    _check_names(problem, config)
    start = time.perf_counter()
    context = SolveContext(
        problem,
        config.seed,
        Deadline.after(config.timeout),
        timed=config.round_attempts is None,
        isolate=config.isolate_bindings,
        shared=config.shared_placeholders,
        on_error=_to_stderr if config.report_binding_errors else None,
    )
    outcome: _Outcome | None = None
    try:
        with hard_limit(config.timeout + GRACE):
            outcome = _ALGORITHMS[config.algorithm](context, config)
    except DeadlineExceeded:
        outcome = _timed_out(context, config)
    except _SearchesSpent:
        reason = f"the search limit of {config.max_searches} was reached"
        outcome = _no_plan(context.best, SolveStatus.SEARCH_LIMIT, reason)
    except HardStop:
        if outcome is None:  # else the limit passed just as the solve ended
            outcome = _stopped(context, config)
    finally:
        if context.isolated is not None:
            context.isolated.close()
    assert outcome is not None
    outcome = _blame_errors(context, outcome)
    context.trace.seconds["total"] = time.perf_counter() - start
    steps = tuple(PlanAction(s.name, s.args, context.describe_values(s.args)) for s in outcome.plan)
    made = {a for s in outcome.plan for a in s.args if a in set(context.new_objects)}
    return SolveResult(
        outcome.status,
        steps,
        outcome.cost,
        context.trace,
        outcome.reason,
        {name: context.values[name] for name in sorted(made)},
    )


def _to_stderr(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def _stopped(context: SolveContext, config: SolveConfig) -> _Outcome:
    """The outcome of a solve stopped from outside (`hard_limit`): what was running, and why."""
    reason = f"the time limit of {config.timeout:g} s was reached"
    instance = context.calling
    if instance is not None:
        reason += (
            f" while the binding of '{instance.stream.name}' ran on ({' '.join(instance.inputs)}):"
            " it did not return"
        )
        if not config.isolate_bindings:
            reason += (
                " (a binding in native code that holds the interpreter needs isolate_bindings)"
            )
    return _no_plan(context.best, SolveStatus.TIMEOUT, reason)


def _blame_errors(context: SolveContext, outcome: _Outcome) -> _Outcome:
    """If every stream failure was a binding raising, the outcome says so, not "infeasible"."""
    if outcome.status is SolveStatus.SOLVED or not context.errors:
        return outcome
    first = context.errors[0]
    if outcome.status is SolveStatus.INFEASIBLE and context.failures == context.error_failures:
        return _Outcome(
            SolveStatus.BINDING_ERROR,
            [],
            None,
            f"every stream call that failed raised ({len(context.errors)}); the first: {first}",
        )
    note = f"; {len(context.errors)} binding call(s) raised, the first: {first}"
    return _Outcome(outcome.status, outcome.plan, outcome.cost, outcome.reason + note)


def _check_names(problem: StreamProblem, config: SolveConfig) -> None:
    """The config's stream and action names are the problem's (a typo would defer nothing)."""
    for field_name, given, known in (
        ("deferred_streams", config.deferred_streams, {s.name for s in problem.streams.streams}),
        ("replan_after", config.replan_after, set(problem.task.domain.actions_by_name)),
    ):
        unknown = sorted(set(given) - known)
        if unknown:
            raise ValueError(
                f"SolveConfig.{field_name} names {', '.join(unknown)}, which the problem does "
                f"not declare (it has: {', '.join(sorted(known))})"
            )
