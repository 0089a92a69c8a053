"""``draggn data``: describe command data sets and write synthetic ones.

- ``draggn data stats (--data DIR | --file FILE) [--json]``: sizes, vocabulary,
  out-of-vocabulary rates and label counts of a release directory (TSV folders or the
  original pickles) or of one ``.tsv``/``.pik``/``.en`` file.
- ``draggn data synth --n N --seed S [--layout classic|PATH] --out FILE.tsv``: a seeded
  synthetic corpus in the dataset's TSV syntax, written atomically.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from draggn.cli.arguments import add_layout_flag, layout_limits, positive_int, probability
from draggn.cli.output import add_json_flag, print_json
from draggn.language.readers import write_tsv
from draggn.language.stats import dataset_stats, file_stats, kind_counts
from draggn.language.synth import MIXES, generate_corpus
from draggn.world.io import load_world


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    data = subparsers.add_parser("data", help="describe command data sets, write synthetic ones")
    commands = data.add_subparsers(dest="data_command", metavar="SUBCOMMAND", required=True)

    stats = commands.add_parser(
        "stats",
        help="counts, vocabulary, OOV rates and labels of a data set",
        description=(
            "Describe a release directory (TSV layout: standard/ unseen/ compound/; or the "
            "original layout: vanilla/ unseen/ with .pik files) or a single file. The "
            "original layout has no compound commands: 'compound' is then null. Vocabulary "
            "counts distinct word types of the standard train split."
        ),
    )
    source = stats.add_mutually_exclusive_group(required=True)
    source.add_argument("--data", type=Path, metavar="DIR", help="a release directory")
    source.add_argument("--file", type=Path, metavar="FILE", help="one .tsv, .pik or .en file")
    stats.add_argument(
        "--normalize-numbers",
        action="store_true",
        help="count number words and digits as one token form ('three' = '3')",
    )
    add_json_flag(stats)
    stats.set_defaults(handler=run_stats)

    synth = commands.add_parser(
        "synth",
        help="write a seeded synthetic command corpus as TSV",
        description="Generate N synthetic commands for a layout and write them as TSV.",
    )
    synth.add_argument("--n", type=positive_int, required=True, help="number of commands")
    synth.add_argument("--seed", type=int, required=True, help="random seed")
    add_layout_flag(
        synth, help="the world whose rooms and blocks the commands talk about (default: classic)"
    )
    synth.add_argument("--out", type=Path, required=True, metavar="FILE.tsv", help="output file")
    synth.add_argument(
        "--mix",
        choices=sorted(MIXES),
        default="default",
        help="'single' leaves out compound and mixed commands (default: default)",
    )
    synth.add_argument(
        "--typo-rate",
        type=probability,
        default=0.015,
        help="probability that a word gets a typo (default: 0.015)",
    )
    synth.add_argument(
        "--segmented",
        action="store_true",
        help="write the compound header (segmented_text, segment_labels, reward_function) "
        "so segment boundaries are kept",
    )
    add_json_flag(synth)
    synth.set_defaults(handler=run_synth)


def run_stats(args: argparse.Namespace) -> int:
    if args.data is not None:
        payload = dataset_stats(args.data, normalize_numbers=args.normalize_numbers)
        lines = _dataset_table(payload)
    else:
        payload = file_stats(args.file, normalize_numbers=args.normalize_numbers)
        lines = _file_table(payload)
    if args.json:
        print_json(payload)
    else:
        print("\n".join(lines))
    return 0


def _dataset_table(stats: dict[str, Any]) -> list[str]:
    lines = [f"data: {stats['data']} ({stats['layout']} layout)", ""]
    lines.append(f"{'split':<10} {'part':<6} {'action':>7} {'goal':>7} {'OOV':>7}")
    for name in ("standard", "unseen"):
        split = stats["splits"][name]
        for part in ("train", "test"):
            counts = split[part]
            oov = f"{stats['oov_rate'][name]['all']:.1%}" if part == "test" else ""
            lines.append(f"{name:<10} {part:<6} {counts['action']:>7} {counts['goal']:>7} {oov:>7}")
    compound = stats["splits"]["compound"]
    if compound is None:
        lines.append("compound   (none in this layout)")
    else:
        lines.append(
            f"compound   all    {compound['all']:>7} commands, {compound['skipped']} skipped"
        )
    lines += ["", f"vocabulary (standard train): {stats['vocabulary']} word types", ""]
    lines += _labels_table(stats["labels"], "labels (standard split)")
    lines += _notes(stats)
    return lines


def _file_table(stats: dict[str, Any]) -> list[str]:
    kinds = ", ".join(f"{kind} {count}" for kind, count in stats["kinds"].items())
    lines = [
        f"file: {stats['file']}",
        f"examples: {stats['examples']} ({kinds})",
        f"vocabulary: {stats['vocabulary']} word types",
        "",
    ]
    lines += _labels_table(stats["labels"], "labels")
    lines += _notes(stats)
    return lines


def _labels_table(labels: dict[str, int], title: str) -> list[str]:
    width = max((len(label) for label in labels), default=5)
    lines = [f"{title}:"]
    lines += [f"  {label:<{width}}  {count:>6}" for label, count in labels.items()]
    return lines


def _notes(stats: dict[str, Any]) -> list[str]:
    lines: list[str] = []
    if stats["aliased"]:
        lines += ["", "labels read through the alias table:"]
        lines += [
            f"  {row['source']}:{row['line']}: {row['label']!r} -> {row['read_as']!r}"
            for row in stats["aliased"]
        ]
    if stats["skipped"]:
        lines += ["", "rows skipped (unusable):"]
        lines += [f"  {message}" for message in stats["skipped"]]
    return lines


# -- synth ---------------------------------------------------------------------------------


def run_synth(args: argparse.Namespace) -> int:
    state = load_world(args.layout, layout_limits(args))
    examples = generate_corpus(
        args.n,
        args.seed,
        state,
        mix=MIXES[args.mix],
        typo_rate=args.typo_rate,
        progress=args.n >= 50_000 and sys.stderr.isatty(),
    )
    path = write_tsv(examples, args.out, segmented=args.segmented)
    summary = {
        "out": str(path),
        "examples": len(examples),
        "seed": args.seed,
        "layout": args.layout,
        "kinds": kind_counts(examples),
    }
    if args.json:
        print_json(summary)
    else:
        kinds = ", ".join(f"{kind} {count}" for kind, count in summary["kinds"].items())
        print(f"wrote {len(examples)} synthetic commands to {path} ({kinds})")
    return 0
