"""The Table 3 report: the paper's numbers, the verdict per cell, Markdown and figures.

:mod:`draggn.models.reproduce` runs the training and summarises the runs into a plain dict;
this module only reads such a summary (``table3.json`` has the same shape), so a report can be
rendered again from a saved summary without training anything.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from draggn.models.config import ACTION_TEXT_CHARACTERS, Architecture
from draggn.models.figures import pyplot_agg, save_figure

#: the paper's Table 3 (mean, std) in percent; ``None`` std where the paper gives none
PAPER_TABLE3: dict[Architecture, dict[str, tuple[float, float | None]]] = {
    Architecture.SINGLE_RNN: {
        "action": (95.8, 0.1), "goal": (87.2, 0.9), "unseen": (0.0, None), "overall": (80.0, 0.2),
    },
    Architecture.J_DRAGGN: {
        "action": (96.6, 0.2), "goal": (87.9, 1.9), "unseen": (20.2, 20.4),
        "overall": (83.7, 2.8),
    },
    Architecture.I_DRAGGN: {
        "action": (97.0, 0.2), "goal": (84.9, 1.8), "unseen": (97.0, None),
        "overall": (94.7, 0.5),
    },
}  # fmt: skip
TABLE_COLUMNS = ("action", "goal", "unseen", "overall")
#: the architectures the paper reports, in its order: what ``draggn reproduce`` trains by default
PAPER_ARCHITECTURES: tuple[Architecture, ...] = tuple(PAPER_TABLE3)


def within_target(arch: Architecture, per_seed: dict[str, list[float]]) -> dict[str, bool]:
    """Is our mean within the paper's mean ± max(2 std, 2 points)? No verdict (an empty dict)
    for an architecture the paper does not have (H-DRAGGN)."""
    verdict = {}
    for column, (mean, std) in PAPER_TABLE3.get(arch, {}).items():
        values = per_seed[column]
        if values:
            tolerance = max(2 * (std or 0.0), 2.0)
            verdict[column] = abs(sum(values) / len(values) - mean) <= tolerance
    return verdict


def _cell(stats: dict[str, float] | None) -> str:
    if not stats:
        return "—"
    return f"{stats['mean']:.1f} ± {stats['std']:.1f}"


def _paper_cell(stats: dict[str, Any] | None) -> str:
    """The paper's number in brackets, or nothing for a model the paper does not have."""
    if stats is None:
        return ""
    std = stats["std"]
    return f" ({stats['mean']:.1f}" + ("" if std is None else f" ± {std:.1f}") + ")"


def _action_text_note(action_text: str) -> list[str]:
    if action_text == ACTION_TEXT_CHARACTERS:
        return [
            "Action-oriented commands are read character by character and goal sentences word",
            "by word, as in the authors' released code (its action segments were stored as",
            "strings and its encoder iterated over them; goal sentences were word lists). That",
            "input is what makes J-DRAGGN's shared encoder fail on unseen unit-argument pairs;",
            "`--action-text words` reads both as words (J-DRAGGN then generalises far better).",
        ]
    return [
        "Action-oriented commands are read as words (`--action-text words`); the authors'",
        "released code read them character by character (the default `characters`).",
    ]


def render_markdown(summary: dict[str, Any]) -> str:
    counts = summary.get("test_counts", {})
    lines = [
        "# Table 3 reproduction",
        "",
        "Exact-match accuracy (%), mean ± sample std over seeds; the paper's number in",
        "brackets; ✓ = within the paper's mean ± max(2 std, 2 points). Overall is the mean",
        f"weighted by test counts (action {counts.get('action', '?')}, goal "
        f"{counts.get('goal', '?')}, unseen {counts.get('unseen', '?')}).",
        "",
        f"Training: Adam, batch {summary.get('batch_size')}, learning rate "
        f"{summary.get('learning_rate')}, {summary.get('epochs')} epochs, seeds "
        f"{', '.join(map(str, summary.get('seeds', [])))}. The paper states a learning rate of",
        "1e-4; the authors' released code trains with TensorFlow's Adam default, 1e-3, and that",
        "is the rate that reproduces the published numbers (1e-4 leaves goal accuracy ~25",
        "points short after 125 epochs). `--learning-rate 1e-4` runs the paper's stated rate.",
        "The one training row labelled `West 3` is left out, as the authors' code kept `West`",
        "as a unit of its own (mapped to `Left 3` it would leak an unseen pair into training).",
        "",
        *_action_text_note(summary.get("action_text", ACTION_TEXT_CHARACTERS)),
        "",
        "| model | action | goal | action (unseen) | overall | unseen goal |",
        "|---|---|---|---|---|---|",
    ]
    for arch, row in summary["table"].items():
        cells = []
        for column in TABLE_COLUMNS:
            ok = row["within_target"].get(column)
            mark = "" if ok is None else (" ✓" if ok else " ✗")
            ours = _cell(row["columns"].get(column))
            cells.append(f"{ours}{_paper_cell(row['paper'].get(column))}{mark}")
        cells.append(_cell(row["columns"].get("unseen_goal")))
        lines.append(f"| {arch} | " + " | ".join(cells) + " |")
    missing = [arch for arch, row in summary["table"].items() if not row["paper"]]
    if missing:
        lines += [
            "",
            f"Not in the paper (no bracket, no verdict): {', '.join(missing)}.",
        ]
    lines += [
        "",
        "Per-seed values and timings: table3.json. Figures: table3.png, learning_curve.png.",
    ]
    return "\n".join(lines) + "\n"


def plot_learning_curve(summary: dict[str, Any], path: Path) -> None:
    """Action and goal test accuracy against the number of training examples (Agg backend)."""
    plt = pyplot_agg()
    figure, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for arch, points in summary["curve"].items():
        for axis, column in zip(axes, ("action", "goal"), strict=True):
            by_size: dict[int, list[float]] = {}
            for point in points:
                by_size.setdefault(int(point["examples"]), []).append(point[column])
            sizes = sorted(by_size)
            means = [sum(by_size[s]) / len(by_size[s]) for s in sizes]
            axis.plot(sizes, means, marker="o", label=arch)
    for axis, column in zip(axes, ("action", "goal"), strict=True):
        axis.set_title(f"{column.capitalize()}-oriented test accuracy")
        axis.set_xlabel("training examples (actions + goals)")
        axis.set_ylim(0, 100)
        axis.grid(alpha=0.3)
    axes[0].set_ylabel("exact-match accuracy (%)")
    axes[1].legend(loc="lower right")
    figure.tight_layout()
    save_figure(figure, path)


def plot_table3(summary: dict[str, Any], path: Path) -> None:
    """Grouped bars of our mean ± std per column and model, the paper's numbers as diamonds."""
    plt = pyplot_agg()
    rows = summary["table"]
    figure, axis = plt.subplots(figsize=(11, 4.2))
    width = 0.8 / max(len(rows), 1)
    paper_labelled = False
    for index, (arch, row) in enumerate(rows.items()):
        offsets = [c + (index - (len(rows) - 1) / 2) * width for c in range(len(TABLE_COLUMNS))]
        ours = [row["columns"].get(column, {}) for column in TABLE_COLUMNS]
        bars = axis.bar(
            offsets, [s.get("mean", 0.0) for s in ours], width * 0.9,
            yerr=[s.get("std", 0.0) for s in ours], capsize=3, label=arch, alpha=0.85,
        )  # fmt: skip
        if row["paper"]:  # a model the paper does not have gets bars only
            paper = [row["paper"][column] for column in TABLE_COLUMNS]
            axis.errorbar(
                offsets, [p["mean"] for p in paper], yerr=[p["std"] or 0.0 for p in paper],
                fmt="D", color="black", markersize=4, capsize=2, linewidth=1,
                label="paper" if not paper_labelled else None,
            )  # fmt: skip
            paper_labelled = True
        for bar, stats in zip(bars, ours, strict=True):
            if stats:
                _label_bar(axis, bar, stats["mean"])
    labels = {"action": "action", "goal": "goal", "unseen": "action (unseen)"}
    axis.set_xticks(range(len(TABLE_COLUMNS)))
    axis.set_xticklabels([labels.get(column, column) for column in TABLE_COLUMNS])
    axis.set_ylabel("exact-match accuracy (%)")
    axis.set_ylim(0, 105)
    axis.set_title("Table 3: ours (bars, mean ± std over seeds) and the paper (diamonds)")
    axis.grid(axis="y", alpha=0.3)
    axis.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    figure.tight_layout()
    save_figure(figure, path)


def _label_bar(axis: Any, bar: Any, value: float) -> None:
    """The value, written up the middle of its bar (above it when the bar is too short)."""
    x = bar.get_x() + bar.get_width() / 2
    inside = value >= 15
    axis.annotate(
        f"{value:.1f}", (x, value / 2 if inside else value + 2), ha="center",
        va="center" if inside else "bottom", fontsize=7, rotation=90,
        color="white" if inside else "black",
    )  # fmt: skip
