"""Shared plumbing of the result figures: matplotlib without a display, atomic PNG writes."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

from draggn.fileio import write_bytes_atomic


def pyplot_agg() -> Any:
    """matplotlib's pyplot on the Agg backend (imported only when something is drawn)."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot

    return pyplot


def save_figure(figure: Any, path: Path) -> None:
    """Write ``figure`` as a PNG atomically and free it."""
    image = io.BytesIO()
    figure.savefig(image, format="png", dpi=110)
    pyplot_agg().close(figure)
    write_bytes_atomic(path, image.getvalue())
