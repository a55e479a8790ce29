import math

from learning.curves import plotted


def test_columns_never_logged_or_only_nan_get_no_panel() -> None:
    rows = [
        {"frame": 1.0, "success_rate": 0.5, "deviation": math.nan},
        {"frame": 2.0, "success_rate": 0.6, "deviation": math.nan, "eval_success": 0.4},
    ]
    columns = ["success_rate", "deviation", "eval_success", "steps"]
    assert plotted(rows, columns) == ["success_rate", "eval_success"]
