"""The paper's main table from the RL runs kept under benchmarks/results/history (issue 8):

    python benchmarks/rl_summary.py

Each benchmarks/rl.py run writes its own JSON, one per variant and task, so the current
comparison is spread over several history folders. `CELLS` names, per task and method, the file
and row that stand for it, `ABLATION` the KL ablation's; this script only reads them (it trains
and evaluates nothing) and writes benchmarks/results/rl-summary.md, the paper's layout with the
paper's figures beside ours. A method with no run kept says so rather than leaving a gap.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
HISTORY = ROOT / "benchmarks" / "results" / "history"
METHODS = ("bc", "scratch", "spire")
# docs/tasks.md: success (mean over 5 seeds) and steps (best seed), per method; None where the paper
# gives none. Keyed as the results are: a broad variant as TASK-broad.
PAPER: dict[str, dict[str, tuple[float | None, float | None]]] = {
    "square": {"bc": (92.4, 18.1), "scratch": (83.6, 8.3), "spire": (99.2, 11.6)},
    "square-broad": {"bc": (96.4, 24.5), "scratch": (100.0, 8.4), "spire": (96.4, 13.6)},
    "coffee": {"bc": (96.8, 63.1), "scratch": (40.0, 15.0), "spire": (88.0, 38.4)},
    "coffee-broad": {"bc": (41.6, 80.6), "scratch": (23.2, 25.7), "spire": (84.4, 61.3)},
    "coffee_preparation": {"bc": (None, 193.3), "scratch": (None, None), "spire": (None, 168.5)},
    "three_piece": {"bc": (63.6, 58.7), "scratch": (0.0, None), "spire": (84.0, 34.0)},
    "three_piece-broad": {"bc": (25.2, 62.2), "scratch": (0.0, None), "spire": (78.4, 38.1)},
    "tool_hang": {"bc": (9.2, 81.8), "scratch": (0.0, None), "spire": (54.0, 61.7)},
    "tool_hang-broad": {"bc": (None, 130.5), "scratch": (None, None), "spire": (None, 109.8)},
}
# (task, method) -> (file under history/; its row: a benchmarks/rl.py row, or None for a
# `tamp eval --json` file). Each is today's evaluation of that method; the tables after the
# first keep the earlier ones. Policies before 7e07a3c observed object poses in G only (`ObservationSpec.relative` false): Three Piece's
# RL-from-scratch run is of that time.
CELLS: dict[tuple[str, str], tuple[str, str | None]] = {
    ("square", "bc"): ("rl-square-demos/square-spire-demos.json", "bc"),
    ("square", "scratch"): ("rl-scratch-counted/square.json", "scratch-counted"),
    ("square", "spire"): ("rl-square-demos/square-spire-demos.json", "init-demos-counted"),
    ("square-broad", "bc"): ("rl-broad/square-broad-insert.json", "bc"),
    ("square-broad", "scratch"): ("rl-broad/square-broad-scratch.json", "scratch-counted"),
    ("square-broad", "spire"): ("rl-broad/square-broad-insert.json", "init-counted"),
    ("coffee", "bc"): ("rl-coffee-approach/coffee-close-defaults.json", "bc"),
    ("coffee", "scratch"): ("rl-scratch-counted/coffee.json", "scratch-counted"),
    ("coffee", "spire"): ("rl-coffee-approach/coffee-both-finetuned-1000.json", None),
    ("coffee-broad", "bc"): ("rl-coffee-broad-both/coffee-broad-insert.json", "bc"),
    ("coffee-broad", "spire"): ("rl-coffee-broad-both/coffee-broad-both-1000.json", None),
    ("coffee-broad", "scratch"): ("rl-broad/coffee-broad-scratch.json", "scratch-counted"),
    ("coffee_preparation", "bc"): ("rl-coffee_preparation/open-lid.json", "bc"),
    ("coffee_preparation", "scratch"): (
        "rl-scratch-counted/coffee_preparation.json",
        "scratch-counted",
    ),
    ("coffee_preparation", "spire"): ("rl-coffee_preparation/both-finetuned-1000.json", None),
    ("three_piece", "bc"): ("leave-released/three_piece-bc-1000.json", None),
    ("three_piece", "scratch"): ("rl-scratch-counted/three_piece.json", "scratch-counted"),
    ("three_piece", "spire"): ("leave-released/three_piece-spire-1000.json", None),
    ("three_piece-broad", "bc"): ("reachable-starts/three_piece-broad-bc.json", None),
    ("three_piece-broad", "spire"): (
        "reachable-starts/three_piece-broad-place-on-demos.json",
        None,
    ),
    ("three_piece-broad", "scratch"): (
        "rl-broad/three_piece-broad-scratch.json",
        "scratch-counted",
    ),
    ("tool_hang", "bc"): ("rl-tool_hang-demos/tool_hang-spire-demos.json", "bc"),
    ("tool_hang", "scratch"): ("rl-scratch-counted/tool_hang.json", "scratch-counted"),
    ("tool_hang", "spire"): (
        "rl-tool_hang-demos/tool_hang-spire-demos.json",
        "init-demos-repeats4-counted",
    ),
    ("tool_hang-broad", "bc"): ("rl-tool_hang-broad-demos/tool_hang-broad-hang-demos.json", "bc"),
    ("tool_hang-broad", "scratch"): ("rl-broad/tool_hang-broad-scratch.json", "scratch-counted"),
    ("tool_hang-broad", "spire"): (
        "rl-tool_hang-broad-demos/tool_hang-broad-hang-demos.json",
        "init-demos-repeats4-counted-hang",
    ),
}
# the KL ablation: task -> (label, file, row), the paper's (with, without) success beside it
ABLATION: dict[str, list[tuple[str, str, str | None]]] = {
    "three_piece": [
        ("BC", "rl-gentle-expert/three_piece-place-on-defaults.json", "bc"),
        (
            "place-on finetuned, KL 0.05",
            "rl-gentle-expert/three_piece-place-on-defaults.json",
            "init-repeats4-place-on",
        ),
        (
            "place-on finetuned, no KL",
            "rl-gentle-expert/three_piece-place-on-kl0.json",
            "init-kl0-repeats4-place-on",
        ),
        ("BC, counted", "rl-kl-counted/three_piece-place-on-kl.json", "bc"),
        (
            "place-on finetuned, KL 0.05, counted",
            "rl-kl-counted/three_piece-place-on-kl.json",
            "init-repeats4-counted-place-on",
        ),
        (
            "place-on finetuned, no KL, counted",
            "rl-kl-counted/three_piece-place-on-kl.json",
            "init-kl0-repeats4-counted-place-on",
        ),
    ],
    "tool_hang": [
        ("BC", "rl-tool_hang-gentle-expert/hang-defaults.json", "bc"),
        (
            "hang finetuned, KL 0.05",
            "rl-tool_hang-gentle-expert/hang-defaults.json",
            "init-repeats4-hang",
        ),
        ("hang finetuned, no KL", "rl-gentle-expert/tool_hang-hang-kl0.json", None),
        ("BC, counted", "rl-kl-counted/tool_hang-hang-defaults.json", "bc"),
        (
            "hang finetuned, KL 0.05, counted",
            "rl-kl-counted/tool_hang-hang-defaults.json",
            "init-repeats4-counted-hang",
        ),
        (
            "hang finetuned, no KL, counted",
            "rl-kl-counted/tool_hang-hang-kl0.json",
            "init-kl0-repeats4-counted-hang",
        ),
    ],
}
PAPER_ABLATION = {"three_piece": (84.0, 17.6), "tool_hang": (74.4, 0.0)}
# The same policies evaluated again with counted planning budgets (`tamp eval`'s default since
# db3490f): task -> (label, `tamp eval --json` file under history/), BC first.
COUNTED: dict[str, list[tuple[str, str]]] = {
    "coffee": [
        ("BC", "counted-budgets/coffee-bc-counted-1000.json"),
        ("SPIRE (close finetuned, defaults)", "counted-budgets/coffee-spire-defaults.json"),
        (
            "close finetuned, demos, 40k frames, selection",
            "counted-budgets/coffee-close-demos-40k-counted-1000.json",
        ),
    ],
    "three_piece": [
        ("BC", "counted-budgets/three_piece-bc.json"),
        ("SPIRE (place-on finetuned, defaults)", "counted-budgets/three_piece-spire.json"),
    ],
    "tool_hang": [
        ("BC", "counted-budgets/tool_hang-bc.json"),
        ("SPIRE (both finetuned, defaults)", "counted-budgets/tool_hang-both.json"),
        ("hang finetuned, defaults", "counted-budgets/tool_hang-hang-only.json"),
        (
            "hang finetuned, demos, 30k frames, selection",
            "rl-select/tool_hang-hang-demos-30k-select-counted.json",
        ),
    ],
}

HELD_OUT_SEEDS = ("1050-1149", "1150-1249")


def eval_file(folder: str, task: str, name: str, seeds: str) -> str:
    """FOLDER/TASK-NAME-SEED.json: a `tamp eval` file as named since `rl-tool_hang-demos/`."""
    return f"{folder}/{task}-{name}-{seeds[:4]}.json"


def held_out_rows(
    folder: str, task: str, *finetuned: tuple[str, str]
) -> list[tuple[str, str, str, str | None]]:
    """A task's `AGAIN` rows on the held-out seeds: BC's, then each (label, file name) given."""
    return [
        (label, seeds, eval_file(folder, task, name, seeds), None)
        for seeds in HELD_OUT_SEEDS
        for label, name in (("BC", "bc"), *finetuned)
    ]


# Coffee broad's both-finetuned run was evaluated on two seed sets new to every policy; BC's
# and the close-only policies' runs on the first two sets are in the folder before it.
COFFEE_BROAD_BOTH = "rl-coffee-broad-both"
COFFEE_BROAD_NEW_SEEDS = ("1250-1349", "1350-1449")


def coffee_broad_folder(seeds: str) -> str:
    """Where BC's and the close-only policies' evaluation of Coffee broad on `seeds` is."""
    return "rl-coffee-broad-held-out" if seeds in HELD_OUT_SEEDS else COFFEE_BROAD_BOTH


def run_rows(
    folder: str, task: str, out: str, row: str, label: str, held_out_name: str
) -> list[tuple[str, str, str, str | None]]:
    """One `benchmarks/rl.py` run's `AGAIN` rows: its BC and `row` on 1000-1049 (its `--out`
    file), then both on the held-out seeds."""
    return [
        ("BC", "1000-1049", f"{folder}/{out}", "bc"),
        (label, "1000-1049", f"{folder}/{out}", row),
        *held_out_rows(folder, task, (label, held_out_name)),
    ]


# A task evaluated again after a change to its episodes or its demos, counted: (task, title,
# what changed, rows of (label, seeds, file under history/, its row as in `CELLS`)). Tool
# Hang's policies are those of the rows above with the same names, but for the hang trained
# from the levers' starts; Coffee's were trained again on the new demos.
AGAIN: list[tuple[str, str, str, list[tuple[str, str, str, str | None]]]] = [
    (
        "coffee_preparation",
        "Coffee Preparation, its weakest sections finetuned",
        "From the BC of `bc-coffee_preparation.json` (d04e480): first the open-lid, BC's weak "
        "section, then the mug's place-on, each in its own run (`history/rl-coffee_preparation/`).",
        [
            ("BC", "1000-1049", "rl-coffee_preparation/open-lid.json", "bc"),
            (
                "open-lid finetuned, defaults",
                "1000-1049",
                "rl-coffee_preparation/open-lid.json",
                "init-repeats4-counted-open-lid",
            ),
            (
                "SPIRE (place-on and open-lid finetuned, defaults)",
                "1000-1049",
                "rl-coffee_preparation/both-finetuned-1000.json",
                None,
            ),
        ],
    ),
    (
        "three_piece-broad",
        "Three Piece broad, its place-on trained on to 40,000 frames",
        "The SPIRE run of the main table resumed from its checkpoint at 20,000 frames "
        "(`history/rl-broad/`); BC evaluated again beside it.",
        [
            (label, "1000-1049", f"rl-broad/three_piece-broad-place-on{suffix}.json", row)
            for suffix in ("", "-40k")
            for label, row in (
                ("BC", "bc"),
                (
                    f"place-on finetuned, {'40k' if suffix else '20k'} frames",
                    "init-repeats4-counted-place-on",
                ),
            )
        ],
    ),
    (
        "three_piece-broad",
        "Three Piece broad, its place-on finetuned with the demos, and the reach check",
        "A second SPIRE run, with the demos in half of every batch (`history/rl-broad/`); then "
        "all three evaluated again after `sample_task`'s reach check drew seed 1021 anew "
        "(`history/reachable-starts/`).",
        [
            ("BC", "1000-1049", "rl-broad/three_piece-broad-place-on-demos.json", "bc"),
            (
                "place-on finetuned with the demos, 20k frames",
                "1000-1049",
                "rl-broad/three_piece-broad-place-on-demos.json",
                "init-demos-repeats4-counted-place-on",
            ),
            *(
                (f"{label}, after the reach check", "1000-1049", f"reachable-starts/{name}", None)
                for label, name in (
                    ("BC", "three_piece-broad-bc.json"),
                    ("place-on finetuned, 40k frames", "three_piece-broad-place-on-40k.json"),
                    ("place-on finetuned with the demos", "three_piece-broad-place-on-demos.json"),
                )
            ),
        ],
    ),
    (
        "tool_hang-broad",
        "Tool Hang broad, its hang trained on to 40,000 frames",
        "The SPIRE run of the main table resumed from its checkpoint at 20,000 frames "
        "(`history/rl-broad/`); BC's evaluation read back, the same policies and packages.",
        [
            ("BC", "1000-1049", "rl-broad/tool_hang-broad-hang.json", "bc"),
            *(
                (
                    f"hang finetuned, {frames} frames",
                    "1000-1049",
                    f"rl-broad/tool_hang-broad-hang{suffix}.json",
                    "init-repeats4-counted-hang",
                )
                for suffix, frames in (("", "20k"), ("-40k", "40k"))
            ),
        ],
    ),
    (
        "square",
        "Square on fresh demos",
        "At d04e480 Square's BC was trained again on 200 demos of that commit's experts "
        "(`bc.json`; `history/rl-square-relative/` had the old servo expert's), and its "
        "insert finetuned from it with the defaults (`history/rl-square-d04e480/`).",
        [
            *(
                (label, seeds, f"rl-square-d04e480/square-{name}-{seeds[:4]}.json", None)
                for seeds in ("1000-1049", "1050-1149")
                for label, name in (("BC", "bc"), ("SPIRE (insert finetuned, defaults)", "spire"))
            ),
            (
                "SPIRE resumed to 40,000 frames",
                "1000-1049",
                "rl-square-d04e480/square-spire-40k.json",
                "init-counted",
            ),
        ],
    ),
    (
        "tool_hang",
        "Tool Hang, its frame and tool held near their centres of mass",
        "From 96e9d77 Tool Hang grasps its frame within 3 cm of its centre of mass and its "
        "tool within 3.5 cm (`history/grasp-lever/`). The tool's window was chosen from BC's "
        "episodes on seeds 1000-1049; 1050-1149 were held out. The same policies as above.",
        [
            ("BC", "1000-1049", "grasp-lever/bc-levers-1000.json", None),
            (
                "SPIRE (both finetuned, defaults)",
                "1000-1049",
                "grasp-lever/spire-levers-1000.json",
                None,
            ),
            (
                "hang finetuned, defaults",
                "1000-1049",
                "grasp-lever/hang-only-levers-1000.json",
                None,
            ),
            (
                "hang finetuned, demos, 30k frames, selection",
                "1000-1049",
                "grasp-lever/hang30k-levers-1000.json",
                None,
            ),
            (
                "hang finetuned from the levers' starts, demos, 20k frames, selection",
                "1000-1049",
                "grasp-lever/hang-levers-20k.json",
                "init-demos-repeats4-select5000x20-counted-hang",
            ),
            ("BC", "1050-1149", "grasp-lever/bc-levers-1050.json", None),
            (
                "hang finetuned, defaults",
                "1050-1149",
                "grasp-lever/hang-only-levers-1050.json",
                None,
            ),
            (
                "hang finetuned, demos, 30k frames, selection",
                "1050-1149",
                "grasp-lever/hang30k-levers-1050.json",
                None,
            ),
            (
                "hang finetuned from the levers' starts, demos, 20k frames, selection",
                "1050-1149",
                "grasp-lever/hang-levers-20k-1050.json",
                None,
            ),
        ],
    ),
    (
        "tool_hang",
        "Tool Hang, the hand backed away and the frame's bar tested by its line",
        "From 3595cbe the hand backs away from what a section let go of before the next "
        "motion, and from fd38906 Tool Hang's success asks robosuite's bar-between-the-walls "
        "line instead of the bar's face point to 6 mm (`history/leave-released/`). The "
        "levers stay. The same policies as above.",
        [
            (label, seeds, f"leave-released/tool_hang-{name}-{seeds[:4]}.json", None)
            for label, name, seeds in (
                ("BC", "bc", "1000-1049"),
                ("SPIRE (both finetuned, defaults)", "spire", "1000-1049"),
                ("hang finetuned, demos, 30k frames, selection", "hang30k", "1000-1049"),
                (
                    "hang finetuned from the levers' starts, demos, 20k frames, selection",
                    "hang-levers",
                    "1000-1049",
                ),
                ("BC", "bc", "1050-1149"),
                ("hang finetuned, demos, 30k frames, selection", "hang30k", "1050-1149"),
                (
                    "hang finetuned from the levers' starts, demos, 20k frames, selection",
                    "hang-levers",
                    "1050-1149",
                ),
            )
        ]
        + [
            (
                "insert finetuned, demos, 10k frames, selection (kept frame 0: BC's mean)",
                "1000-1049",
                "leave-released/insert-10k.json",
                "init-demos-repeats4-select5000x20-counted-insert",
            ),
            (
                "insert finetuned, demos, 10k frames, selection (kept frame 0: BC's mean)",
                "1050-1149",
                "leave-released/insert-10k-1050.json",
                None,
            ),
        ],
    ),
    (
        "tool_hang",
        "Tool Hang on fresh demos",
        "At 8868b53 Tool Hang's BC was trained again on 200 demos of that commit's experts "
        "and episodes (the levers, the back-off, the bar's line), and both its learned actions "
        "finetuned from it with the defaults, each section start played 4 times "
        "(`history/rl-tool_hang-8868b53/`). The policies above had been trained before those "
        "changes.",
        [
            ("BC", "1000-1049", "rl-tool_hang-8868b53/tool_hang-spire.json", "bc"),
            (
                "SPIRE (both finetuned, defaults)",
                "1000-1049",
                "rl-tool_hang-8868b53/tool_hang-spire.json",
                "init-repeats4-counted",
            ),
            ("BC", "1050-1149", "rl-tool_hang-8868b53/tool_hang-bc-1050.json", None),
            (
                "SPIRE (both finetuned, defaults)",
                "1050-1149",
                "rl-tool_hang-8868b53/tool_hang-spire-1050.json",
                None,
            ),
            *(
                (
                    "hang finetuned, BC's insert",
                    seeds,
                    f"rl-tool_hang-8868b53/tool_hang-hang-only-{seeds[:4]}.json",
                    None,
                )
                for seeds in ("1000-1049", "1050-1149")
            ),
            *(
                (
                    "insert finetuned with selection, hang finetuned",
                    seeds,
                    f"rl-tool_hang-8868b53/tool_hang-select-both-{seeds[:4]}.json",
                    None,
                )
                for seeds in ("1000-1049", "1050-1149")
            ),
        ],
    ),
    (
        "tool_hang",
        "Tool Hang with the demos in every batch",
        "At d682cb3 the pipeline ran again from 200 new demos (the same seeds, timed: a "
        "weaker BC, 90 % here against 94 % above), both learned actions finetuned with the "
        "defaults and the BC policy's demos in half of every batch (`--with-demos`), and "
        "evaluated on a third seed set, 1150-1249, as well (`history/rl-tool_hang-demos/`). "
        "The main table's Tool Hang row.",
        [
            ("BC", "1000-1049", "rl-tool_hang-demos/tool_hang-spire-demos.json", "bc"),
            (
                "SPIRE (both finetuned, demos)",
                "1000-1049",
                "rl-tool_hang-demos/tool_hang-spire-demos.json",
                "init-demos-repeats4-counted",
            ),
            (
                "hang finetuned, BC's insert",
                "1000-1049",
                "rl-tool_hang-demos/tool_hang-hang-only-demos-1000.json",
                None,
            ),
            *held_out_rows(
                "rl-tool_hang-demos",
                "tool_hang",
                ("SPIRE (both finetuned, demos)", "spire-demos"),
                ("hang finetuned, BC's insert", "hang-only-demos"),
            ),
        ],
    ),
    (
        "coffee",
        "Coffee on the demos of the expert that comes in behind the lid",
        "From fe55ef7 the scripted close waits behind the open lid instead of above it "
        "(`history/coffee-close-approach/`: its own close 146/146 against 134/146 on seeds "
        "1000-1149). BC was trained again on 200 new demos (`bc-coffee.json`), and its insert "
        "and its close finetuned from it with the defaults, each in its own run "
        "(`history/rl-coffee-approach/`).",
        [
            ("BC", "1000-1049", "rl-coffee-approach/coffee-close-defaults.json", "bc"),
            (
                "close finetuned, defaults",
                "1000-1049",
                "rl-coffee-approach/coffee-close-defaults.json",
                "init-counted-close",
            ),
            (
                "insert finetuned, defaults",
                "1000-1049",
                "rl-coffee-approach/coffee-insert-defaults.json",
                "init-counted-insert",
            ),
            (
                "SPIRE (both finetuned, defaults)",
                "1000-1049",
                "rl-coffee-approach/coffee-both-finetuned-1000.json",
                None,
            ),
            (
                "BC",
                "1050-1149",
                "coffee-close-approach/bc-fe55ef7-seeds-1050-1149.json",
                None,
            ),
            (
                "close finetuned, defaults",
                "1050-1149",
                "rl-coffee-approach/coffee-close-defaults-1050.json",
                None,
            ),
            (
                "SPIRE (both finetuned, defaults)",
                "1050-1149",
                "rl-coffee-approach/coffee-both-finetuned-1050.json",
                None,
            ),
        ],
    ),
    (
        "square",
        "Square with the demos in every batch",
        "At ea96f94 the BC above was trained again on 200 demos collected counted (as many "
        "samples, 3,657, and the same evaluations episode for episode), and its insert finetuned "
        "with the defaults and the BC policy's demos in half of every batch "
        "(`--with-demos`; `history/rl-square-demos/`). The main table's Square row.",
        run_rows(
            "rl-square-demos",
            "square",
            "square-spire-demos.json",
            "init-demos-counted",
            "SPIRE (insert finetuned, demos)",
            "spire-demos",
        ),
    ),
    (
        "tool_hang-broad",
        "Tool Hang broad with the demos in every batch",
        "At ea96f94 a fresh BC (200 demos collected counted; 96 % here against 172cd3f's "
        "98 % above) and its hang finetuned with the defaults and the BC policy's demos in "
        "half of every batch (`--with-demos`; `history/rl-tool_hang-broad-demos/`); the "
        "insert keeps its BC policy. The main table's Tool Hang broad row.",
        run_rows(
            "rl-tool_hang-broad-demos",
            "tool_hang-broad",
            "tool_hang-broad-hang-demos.json",
            "init-demos-repeats4-counted-hang",
            "hang finetuned, demos",
            "spire-demos",
        ),
    ),
    (
        "coffee-broad",
        "Coffee broad, its close finetuned again",
        "At ea96f94 the pipeline of `history/rl-broad/` ran again, the defaults on the close, "
        "from a BC trained again on 200 demos collected counted (as many samples as "
        "1adf4b4's timed ones), and both were evaluated on held-out seeds too, since BC fails none of "
        "1000-1049 (`history/rl-coffee-broad-held-out/`). Its SPIRE is the close of the "
        "section below.",
        run_rows(
            "rl-coffee-broad-held-out",
            "coffee-broad",
            "coffee-broad-close.json",
            "init-counted-close",
            "close finetuned, defaults",
            "spire",
        ),
    ),
    (
        "coffee-broad",
        "Coffee broad, both its actions finetuned",
        "At 491b828 the insert of the BC above was finetuned too, with the defaults, after the "
        "close-only policies' held-out failures, all in BC's insert, had been seen; 1250-1449 "
        "were new to every policy (`history/rl-coffee-broad-both/`). The close is that of the "
        "section above. The main table's Coffee broad row.",
        [
            ("BC", "1000-1049", f"{COFFEE_BROAD_BOTH}/coffee-broad-insert.json", "bc"),
            (
                "insert finetuned, defaults",
                "1000-1049",
                f"{COFFEE_BROAD_BOTH}/coffee-broad-insert.json",
                "init-counted-insert",
            ),
            (
                "SPIRE (both finetuned, defaults)",
                "1000-1049",
                eval_file(COFFEE_BROAD_BOTH, "coffee-broad", "both", "1000-1049"),
                None,
            ),
            *(
                (label, seeds, eval_file(folder, "coffee-broad", name, seeds), None)
                for seeds in (*HELD_OUT_SEEDS, *COFFEE_BROAD_NEW_SEEDS)
                for label, name, folder in (
                    ("BC", "bc", coffee_broad_folder(seeds)),
                    ("close finetuned, defaults", "spire", coffee_broad_folder(seeds)),
                    ("SPIRE (both finetuned, defaults)", "both", COFFEE_BROAD_BOTH),
                )
            ),
        ],
    ),
]


HELD_OUT: list[tuple[str, str, str, str]] = [
    (
        "coffee",
        "1050-1149",
        "coffee-close-approach/bc-fe55ef7-seeds-1050-1149.json",
        "rl-coffee-approach/coffee-both-finetuned-1050.json",
    ),
    *(
        (
            task,
            seeds,
            eval_file(folder, task, "bc", seeds),
            eval_file(folder, task, spire, seeds),
        )
        for task, folder, spire in (
            ("square", "rl-square-demos", "spire-demos"),
            ("tool_hang", "rl-tool_hang-demos", "spire-demos"),
            ("tool_hang-broad", "rl-tool_hang-broad-demos", "spire-demos"),
        )
        for seeds in HELD_OUT_SEEDS
    ),
    *(
        (
            "coffee-broad",
            seeds,
            eval_file(coffee_broad_folder(seeds), "coffee-broad", "bc", seeds),
            eval_file(COFFEE_BROAD_BOTH, "coffee-broad", "both", seeds),
        )
        for seeds in (*HELD_OUT_SEEDS, *COFFEE_BROAD_NEW_SEEDS)
    ),
]
"""The main table's BC and SPIRE policies on held-out seeds: task, seeds, BC's file, SPIRE's."""


def cell(task: str, method: str) -> dict[str, Any] | None:
    """The evaluation standing for `method` on `task`, with its source; None if none is kept."""
    if (task, method) not in CELLS:
        return None
    return read(task, *CELLS[(task, method)])


def read(task: str, name: str, row: str | None) -> dict[str, Any]:
    """Row `row` of `task` in the history file `name` (None: a `tamp eval --json` file)."""
    payload = json.loads((HISTORY / name).read_text())
    result = payload if row is None else payload["tasks"][task][row]
    return {
        "success_rate": result["success_rate"],
        "mean_steps": result["mean_steps"],
        "episodes": result["episodes"],
        "source": f"{name}" + ("" if row is None else f" [{row}]"),
    }


def shown(source: str) -> str:
    """A source as the summary prints it: its path under benchmarks/results/."""
    return f"`history/{source}`"


def ours(result: dict[str, Any] | None) -> tuple[str, str]:
    """Success and mean steps as printed; steps '-' when nothing succeeded."""
    if result is None:
        return "not run", "-"
    steps = result["mean_steps"]
    return f"{result['success_rate']:.0%}", "-" if steps is None else f"{steps:.1f}"


def figure(result: dict[str, Any] | None, paper: tuple[float | None, float | None]) -> list[str]:
    """Success and steps as 'ours (paper)'."""
    success, steps = ours(result)
    return [
        f"{success} ({'-' if paper[0] is None else f'{paper[0]:g} %'})",
        f"{steps} ({'-' if paper[1] is None else f'{paper[1]:g}'})",
    ]


SUMMARY = ROOT / "benchmarks" / "results" / "rl-summary.md"


def render() -> str:
    """The summary's Markdown, from the history files the tables above name."""
    summary: dict[str, dict[str, Any]] = {}
    lines = [
        "| task | BC success | RL success | SPIRE success | BC steps | RL steps | SPIRE steps |",
        "|---|---|---|---|---|---|---|",
    ]
    for task, paper in PAPER.items():
        summary[task] = {m: cell(task, m) for m in METHODS}
        pairs = [figure(summary[task][m], paper[m]) for m in METHODS]
        lines.append(
            f"| {task} | " + " | ".join([p[0] for p in pairs] + [p[1] for p in pairs]) + " |"
        )
    ablation = ["| task | policies | success | steps | source |", "|---|---|---|---|---|"]
    for task, (with_kl, without) in PAPER_ABLATION.items():
        for label, name, row in ABLATION.get(task, []):
            result = read(task, name, row)
            success, steps = ours(result)
            ablation.append(
                f"| {task} | {label} | {success} | {steps} | {shown(result['source'])} |"
            )
        ablation.append(f"| {task} | paper: with KL, without | {with_kl:g} %, {without:g} % | | |")

    held_out = [
        "| task | seeds | BC success | SPIRE success | BC steps | SPIRE steps | sources |",
        "|---|---|---|---|---|---|---|",
    ]
    for task, seeds, bc_name, spire_name in HELD_OUT:
        bc, spire = (ours(read(task, name, None)) for name in (bc_name, spire_name))
        held_out.append(
            f"| {task} | {seeds} | {bc[0]} | {spire[0]} | {bc[1]} | {spire[1]} | "
            f"{shown(bc_name)}, {shown(spire_name)} |"
        )

    sources = [
        f"- {task} {method}: {shown(c['source'])}, {c['episodes']} rollouts"
        for task, row in summary.items()
        for method, c in row.items()
        if c is not None
    ]
    text = (
        "# RL finetuning against BC and RL from scratch (ours, the paper's in brackets)\n\n"
        "Written by `python benchmarks/rl_summary.py` from the runs it names below; "
        "each history folder's README gives the command behind its file. Ours: 50 rollouts "
        "from seed 1000, one trained policy per action, each method's latest evaluation "
        "(counted planning budgets). "
        "The paper's success: the mean over its 5 seeds; its steps: those of its best seed "
        "(docs/tasks.md). SPIRE is the defaults "
        "(`AgentConfig`: the actor initialised from BC, KL weight 0.05) on the learned actions "
        "its source names, the others keeping their BC policies, but on Square, Three Piece "
        "broad, Tool Hang and Tool Hang broad, whose finetuning had the demos in half of "
        "every batch (`--with-demos`; the defaults runs, below: Square 98 %; Three Piece "
        "broad 88 %; Tool Hang, from another BC, 96 % here but 91 % against BC's 94 % on "
        "seeds 1050-1149; Tool Hang broad, from another BC, 98 % against its BC's 98 %); "
        "other variants are in the history folders. Three "
        "Piece broad's rows are of `sample_task`'s reach check (1e89819), which drew its "
        "seed 1021 anew; the other tasks' seeds 1000-1049 are as they were. "
        "RL from scratch was run once per "
        "default task but Coffee Preparation, timed, on the experts and episodes of its day, "
        "and again, counted, on Square, Coffee and Tool Hang (96b6102) and Three Piece "
        "(8f2c8af); once on Coffee Preparation (c7e097c, five learned actions, 100,000 "
        "frames), Square broad, Coffee broad, Three Piece broad and Tool Hang broad, counted "
        "(c7e097c, 1e89819, 4f9bf6d, 96b6102, 96b6102). Every RL run behind the table, "
        "finetuning or from scratch, trained each of its learned actions for 20,000 frames "
        "(environment steps) on 2 CPU cores; each run's wall time is in the README of the "
        "history folder it trained in, and in its JSON's `training_seconds`. The tables after the "
        "KL ablation keep the earlier evaluations, the last of each task being the one above; "
        "the held-out seeds' table evaluates the same policies on 100 more seeds or 200."
        "\n\n"
        + "\n".join(lines)
        + "\n\nSources:\n\n"
        + "\n".join(sources)
        + "\n\n## Held-out seeds\n\nThe main table's BC and SPIRE policies on the seeds "
        "after 1000-1049, 100 rollouts per set, counted; no policy or configuration was "
        "chosen on them, but Coffee broad's SPIRE: its insert was finetuned after the "
        "close-only policies' failures on 1050-1249 had been seen, and 1250-1449 were new to "
        "it and to BC. Coffee's BC row is the same BC policy's, evaluated at fe55ef7.\n\n"
        + "\n".join(held_out)
        + "\n\n## The KL ablation\n\nThe rows not marked counted began from the BC of their "
        "folders, timed, before the later changes to their episodes; the other learned action "
        "kept its BC policy. The no-KL run's own evaluation of Three Piece's BC read 88 %. "
        "The counted rows (`history/rl-kl-counted/`): Tool Hang's are two runs at c7e097c in "
        "one clone, both from the BC of `history/rl-tool_hang-8868b53/`; Three Piece's one run "
        "at 84a53cd from a fresh BC."
        "\n\n" + "\n".join(ablation) + "\n"
    )
    counted = ["| task | policies | success | steps | source |", "|---|---|---|---|---|"]
    for task, rows in COUNTED.items():
        for label, name in rows:
            success, steps = ours(read(task, name, None))
            counted.append(f"| {task} | {label} | {success} | {steps} | {shown(name)} |")
    text += (
        "\n## With counted planning budgets\n\nThe same policies evaluated again, 50 rollouts "
        "from seed 1000, with the planning budgets counted in work (`tamp eval`'s default "
        "since db3490f; the KL ablation's timed them). Rows of one task share every plan and "
        "start up to the first action whose policy differs, so they differ only from where "
        "their policies do. Square's policies were not kept.\n\n" + "\n".join(counted) + "\n"
    )
    for task, title, changed, again in AGAIN:
        table = ["| policies | seeds | success | steps | source |", "|---|---|---|---|---|"]
        for label, seeds, name, row in again:
            success, steps = ours(read(task, name, row))
            table.append(f"| {label} | {seeds} | {success} | {steps} | {shown(name)} |")
        text += f"\n## {title}\n\n{changed} Counted.\n\n" + "\n".join(table) + "\n"
    return text


def main() -> int:
    text = render()
    SUMMARY.write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
