"""TAMP-gated demonstration collection: TAMP runs each episode up to a handoff section, the
demonstrator (a scripted expert, or a person at the keyboard) controls the section, and the
section is recorded and written to the demo file as soon as it ends."""

from __future__ import annotations

import sys
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from learning.datasets.hdf5 import Demo, DemoWriter, recorded_seeds
from learning.episode import EpisodeConfig, run_task
from learning.seeds import DEMONSTRATIONS, require_seeds, spans
from skills.experts import ExpertConfig
from skills.observation import Observation
from skills.section import Section
from skills.skill import SectionResult, Step
from tamp.errors import DatasetError, require
from tamp.execution import RunConfig


@dataclass(frozen=True)
class CollectConfig:
    task: str = "square"
    episodes: int = 10
    """Episodes run (each gives one demo per handoff section it reaches)."""
    out: Path = Path("demos.hdf5")
    """The demo file: created, or appended to. A run into a file that holds some of its episodes
    already plays only the others (an episode a kill cut short is played again), so no seed is
    ever written twice."""
    source: str = "scripted"
    """``scripted`` experts or a person at the ``keyboard``."""
    variant: str = "default"
    """The task's placement ranges: ``default``, or ``broad``'s wider ones."""
    seed: int = DEMONSTRATIONS.first
    """The first episode's seed; episode k uses seed + k, each a demonstration seed
    (`learning.seeds`): what BC trains on is never what evaluates it."""
    experts: ExpertConfig = field(default_factory=ExpertConfig)
    run: RunConfig = field(default_factory=RunConfig)

    def __post_init__(self) -> None:
        require(self.episodes >= 1, self, "episodes", "at least 1")
        require_seeds(self, "seed", self.episodes, DEMONSTRATIONS)


class DemoRecorder:
    """Buffers a section's steps and writes the demo when it ends."""

    def __init__(self, writer: DemoWriter, seed: int) -> None:
        self.writer, self.seed = writer, seed
        self.steps: list[Step] = []
        self.written: list[tuple[str, bool]] = []

    def step(self, section: Section, step: Step) -> None:
        self.steps.append(step)

    def end(self, section: Section, observation: Observation, result: SectionResult) -> None:
        steps, self.steps = self.steps, []
        observations = [s.observation for s in steps] + [observation]
        learned = section.instance.definition.learned
        demo = Demo(
            action=section.name,
            section=learned.index(section.name) if section.name in learned else -1,
            task=section.instance.definition.name,
            seed=self.seed,
            success=result.success,
            observations={k: np.stack([o[k] for o in observations]) for k in observation},
            actions=_stack([s.action for s in steps], (0, 7)),
            rewards=np.array([s.reward for s in steps], dtype=np.float64),
            dones=np.array([s.done for s in steps], dtype=bool),
            states=_stack([s.state for s in steps], (0, 0)),
        )
        self.writer.add(demo)
        self.written.append((section.name, result.success))


def _stack(rows: list[NDArray[np.float64]], empty: tuple[int, int]) -> NDArray[np.float64]:
    return np.stack(rows) if rows else np.zeros(empty)


def collect(config: CollectConfig, progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Run `config.episodes` episodes, writing every section; a summary of what was written."""
    env_args = {
        "env_name": config.task,
        "type": "spire-tamp",
        "env_kwargs": {"variant": config.variant, "source": config.source},
        # Timed budgets let a loaded machine change the plans, and so the demos.
        "planning": "counted" if config.run.is_counted else "timed",
    }
    if config.source == "keyboard" and not sys.stdin.isatty():
        raise DatasetError(
            "--source keyboard reads the keys of a terminal, and stdin is not one", str(config.out)
        )
    return _collect(config, DemoWriter(config.out, env_args), progress)


def _collect(
    config: CollectConfig, writer: DemoWriter, progress: Callable[[str], None] | None
) -> dict[str, Any]:
    sections: Counter[str] = Counter()
    successes: Counter[str] = Counter()
    outcomes: Counter[str] = Counter()
    done = writer.episodes
    recorded = recorded_seeds(writer.path)
    skipped = []
    for k in range(config.episodes):
        seed = config.seed + k
        if seed in done:
            skipped.append(seed)
            continue
        if seed in recorded:  # cut short by a kill: its sections are played again
            writer.forget(seed)
        recorder = DemoRecorder(writer, seed)
        episode = EpisodeConfig(
            task=config.task,
            seed=seed,
            variant=config.variant,
            skills=config.source,
            run=config.run,
            experts=config.experts,
        )
        _, report = run_task(episode, recorder)
        writer.episode_done(seed)
        outcomes[report.outcome.value] += 1
        for name, success in recorder.written:
            sections[name] += 1
            successes[name] += success
        if progress is not None:
            progress(f"episode {k + 1}/{config.episodes} (seed {seed}): {report.outcome.value}")
    return {
        "file": str(config.out),
        "episodes": config.episodes - len(skipped),
        "already_in_file": [f"{r.first}-{r.last}" for r in spans(skipped)],
        "outcomes": dict(outcomes),
        "sections": dict(sections),
        "successful_sections": dict(successes),
        "demos_in_file": writer.count,
    }
