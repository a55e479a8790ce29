"""Which seeds belong to which use, disjoint by construction.

An episode's seed fixes its scene and every sample its plans draw, so a seed that both trains a
policy and measures it makes the measurement a training score. Every use draws from its own
range, and every range is one of these:

    demonstrations    0 .. 999          `tamp collect`, and what BC trains on
    evaluation        1000 .. 1999      `tamp eval`, the table's figures
    validation        2000 .. 2999      every choice: candidates, checkpoints, options
    held out          3000 .. 999 999   spare evaluation sets, new to every policy
    RL training       1 000 000 ..      the TAMP workers' episodes, worker w from
                                        1 000 000 + w * 100 000 000

A policy records the ranges it was trained and selected on (`SeedRanges`), and an evaluation
whose seeds overlap them is refused (`check_disjoint`).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from tamp.errors import SeedError, require


@dataclass(frozen=True, order=True)
class SeedRange:
    """The seeds ``first`` .. ``last`` (both included) of one `use`."""

    first: int
    last: int
    use: str = ""

    def __post_init__(self) -> None:
        if not 0 <= self.first <= self.last:
            raise ValueError(f"seed range {self.first}..{self.last}: 0 <= first <= last")

    def __contains__(self, seed: object) -> bool:
        return isinstance(seed, int) and self.first <= seed <= self.last

    def __iter__(self) -> Iterator[int]:
        return iter(range(self.first, self.last + 1))

    def __len__(self) -> int:
        return self.last - self.first + 1

    def __str__(self) -> str:
        span = str(self.first) if self.first == self.last else f"{self.first}-{self.last}"
        return f"{self.use} {span}" if self.use else span

    def overlaps(self, other: SeedRange) -> bool:
        return self.first <= other.last and other.first <= self.last

    def episodes(self, first: int, count: int, use: str | None = None) -> SeedRange:
        """The `count` seeds from `first`, which must all lie in this range (`SeedError`
        naming both otherwise)."""
        if count < 1:
            raise ValueError(f"{count} episodes: at least 1")
        wanted = SeedRange(first, first + count - 1, self.use if use is None else use)
        if wanted.first not in self or wanted.last not in self:
            raise SeedError(
                f"seeds {wanted.first}-{wanted.last} are not all {self.use} seeds", self
            )
        return wanted

    def to_json(self) -> dict[str, Any]:
        return {"use": self.use, "first": self.first, "last": self.last}

    @classmethod
    def from_json(cls, payload: dict[str, Any]) -> SeedRange:
        return cls(int(payload["first"]), int(payload["last"]), str(payload.get("use", "")))


DEMONSTRATIONS = SeedRange(0, 999, "demonstrations")
EVALUATION = SeedRange(1000, 1999, "evaluation")
VALIDATION = SeedRange(2000, 2999, "validation")
HELD_OUT = SeedRange(3000, 999_999, "held out")
RL_TRAINING = SeedRange(1_000_000, 2**62, "RL training")
RANGES = (DEMONSTRATIONS, EVALUATION, VALIDATION, HELD_OUT, RL_TRAINING)

WORKER_SPAN = 100_000_000
"""Episodes each RL worker has to itself: worker w plays from RL_TRAINING.first + w * span."""


def rl_worker_seed(worker: int, episode: int) -> int:
    """The seed of RL worker `worker`'s `episode`-th episode (from 0, counted over the whole
    run, resumes included): in the worker's own part of `RL_TRAINING`."""
    if worker < 0 or not 0 <= episode < WORKER_SPAN:
        raise ValueError(f"worker {worker}, episode {episode}: out of the workers' ranges")
    return RL_TRAINING.first + worker * WORKER_SPAN + episode


def require_seeds(config: object, option: str, count: int, seeds: SeedRange) -> None:
    """`ConfigError` for `config`'s `option` (a first seed) unless its `count` episodes (at
    least one) all lie in `seeds`: one line per seed option in a config's ``__post_init__``."""
    first = getattr(config, option)
    last = first + max(count, 1) - 1
    ok = first in seeds and last in seeds
    require(ok, config, option, f"its episodes ({first}-{last}) among the {seeds} seeds")


def use_of(seed: int) -> SeedRange:
    """The range `seed` belongs to."""
    for seeds in RANGES:
        if seed in seeds:
            return seeds
    raise ValueError(f"seed {seed}: not a seed (0 or more)")


def spans(seeds: Iterable[int]) -> tuple[SeedRange, ...]:
    """`seeds` as the fewest ranges of consecutive seeds of one use each, in order, each named
    by its use."""
    result: list[SeedRange] = []
    for seed in sorted(set(seeds)):
        use = use_of(seed).use
        if result and seed == result[-1].last + 1 and result[-1].use == use:
            result[-1] = SeedRange(result[-1].first, seed, use)
        else:
            result.append(SeedRange(seed, seed, use))
    return tuple(result)


@dataclass(frozen=True)
class SeedRanges:
    """The seeds a policy has seen: those it was trained on (its demonstrations, its RL
    episodes) and those it was selected on (validations), its predecessors' included."""

    trained: tuple[SeedRange, ...] = ()
    selected: tuple[SeedRange, ...] = ()

    def __bool__(self) -> bool:
        return bool(self.trained or self.selected)

    @property
    def all(self) -> tuple[SeedRange, ...]:
        return (*self.trained, *self.selected)

    def merged(self, other: SeedRanges) -> SeedRanges:
        return SeedRanges(
            _union(self.trained, other.trained), _union(self.selected, other.selected)
        )

    def to_json(self) -> dict[str, Any]:
        return {
            "trained": [r.to_json() for r in self.trained],
            "selected": [r.to_json() for r in self.selected],
        }

    @classmethod
    def from_json(cls, payload: dict[str, Any] | None) -> SeedRanges:
        if not payload:
            return cls()
        return cls(
            tuple(SeedRange.from_json(r) for r in payload.get("trained", ())),
            tuple(SeedRange.from_json(r) for r in payload.get("selected", ())),
        )


def _union(a: Sequence[SeedRange], b: Sequence[SeedRange]) -> tuple[SeedRange, ...]:
    """The ranges of `a` and `b`, those of one use that overlap or touch joined."""
    merged: list[SeedRange] = []
    for seeds in sorted({*a, *b}, key=lambda r: (r.use, r.first)):
        last = merged[-1] if merged else None
        if last is not None and last.use == seeds.use and seeds.first <= last.last + 1:
            merged[-1] = SeedRange(last.first, max(last.last, seeds.last), last.use)
        else:
            merged.append(seeds)
    return tuple(sorted(merged))


def check_disjoint(evaluated: SeedRange, seen: SeedRanges, owner: str) -> None:
    """`SeedError` naming both ranges if the seeds `evaluated` overlap any `owner` (a policy
    file) was trained or selected on."""
    for seeds in seen.all:
        if evaluated.overlaps(seeds):
            raise SeedError(
                f"evaluation seeds {evaluated.first}-{evaluated.last} overlap the "
                f"{seeds} seeds {owner} was {'trained' if seeds in seen.trained else 'selected'} on",
                seeds,
            )
