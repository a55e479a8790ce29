"""Figures made without pyplot, so that drawing changes no global state."""

from __future__ import annotations

from matplotlib.axes import Axes
from matplotlib.figure import Figure


def axes_on(ax: Axes | None, size: tuple[float, float]) -> tuple[Figure, Axes]:
    """`ax` and the figure it belongs to, or a new figure of `size` inches with one axes."""
    if ax is None:
        figure = Figure(figsize=size, layout="constrained")
        return figure, figure.add_subplot()
    root = ax.get_figure(root=True)
    assert isinstance(root, Figure)
    return root, ax
