"""Bindings of the grid: places are (row, column) cells of a map with walls (#); a path is the
tuple of cells a breadth-first search goes through."""

from __future__ import annotations

from collections import deque

from tamp.streams import from_fn

MAP = ["........", ".######.", ".#....#.", ".#.##.#.", "...#..#.", "#.##.###", "....#..#"]

Cell = tuple[int, int]


def find_path(start: Cell, goal: Cell) -> tuple[tuple[Cell, ...]] | None:
    parents: dict[Cell, Cell | None] = {start: None}
    frontier = deque([start])
    while frontier:
        cell = frontier.popleft()
        if cell == goal:
            path = [cell]
            while parents[path[-1]] is not None:
                path.append(parents[path[-1]])  # type: ignore[arg-type]
            return (tuple(reversed(path)),)
        row, column = cell
        for step in ((row - 1, column), (row + 1, column), (row, column - 1), (row, column + 1)):
            r, c = step
            if (
                0 <= r < len(MAP)
                and 0 <= c < len(MAP[r])
                and MAP[r][c] != "#"
                and step not in parents
            ):
                parents[step] = cell
                frontier.append(step)
    return None  # walled off


def length(path: tuple[Cell, ...]) -> float:
    return float(len(path) - 1)


STREAMS = {"find-path": from_fn(find_path)}
FUNCTIONS = {"length": length}
VALUES = {"start": (0, 0), "dock": (3, 5), "office": (6, 1), "vault": (6, 5)}
