"""Readers: TSV, compound TSV, original pickles and .en/.ml pairs; errors name file and line."""

from __future__ import annotations

import os
import pickle
import pickletools
from collections.abc import Callable
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from draggn.errors import DataError
from draggn.language.readers import (
    SPLIT_PARTS,
    Example,
    detect_layout,
    explode_segments,
    format_tsv,
    load_split,
    read_compound,
    read_file,
    read_parallel,
    read_pickle,
    read_tsv,
    write_tsv,
)
from draggn.language.schema import CallableUnit, UnitKind, parse_label


def write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def test_read_simple_tsv(tmp_path: Path) -> None:
    path = write(
        tmp_path / "a.tsv",
        "text\tlabel\ngo  up three\tUp 3\nenter the  pink room\tagentInRegion  roomIsRed\n",
    )
    first, second = read_tsv(path)
    assert first.text == "go up three" and first.label == "Up 3"
    assert first.kind is UnitKind.ACTION and second.kind is UnitKind.GOAL
    assert second.task.steps[0].unit is CallableUnit.AGENT_IN_ROOM
    assert (first.source, first.line, second.line) == (str(path), 2, 3)
    assert first.aliased_from is None


def test_alias_is_recorded_not_silent(tmp_path: Path) -> None:
    path = write(tmp_path / "a.tsv", "text\tlabel\nwest three\tWest 3\n")
    (example,) = read_tsv(path)
    assert example.label == "Left 3"
    assert example.aliased_from == "West 3"


def test_compound_tsv_keeps_segments_and_reward(tmp_path: Path) -> None:
    path = write(
        tmp_path / "c.tsv",
        "segmented_text\tsegment_labels\treward_function\n"
        "go down two | then left three\tDown 2 | Left 3\tagentInRoom agent0 room1\n",
    )
    (example,) = read_tsv(path)
    assert example.text == "go down two then left three"
    assert example.segments == ("go down two", "then left three")
    assert example.label == "Down 2 | Left 3"
    assert example.kind == "compound"
    assert example.reward_function == "agentInRoom agent0 room1"
    parts = explode_segments([example])
    assert [(p.text, p.label) for p in parts] == [
        ("go down two", "Down 2"),
        ("then left three", "Left 3"),
    ]


@pytest.mark.parametrize(
    ("content", "line", "message"),
    [
        ("text\tlabel\ngo up\n", 2, "columns"),
        ("text\tlabel\ngo up\tUp 1\ngo down\tSideways 2\n", 3, "outside the schema"),
        ("text\tlabel\n \tUp 1\n", 2, "empty command text"),
        ("words\tlabel\ngo up\tUp 1\n", 1, "unexpected header"),
        ("", 1, "empty file"),
        ("text\tlabel\ngo up\tUp 1\tx\n", 2, "columns"),
        ("text\tlabel\ngo\tagentInRegion roomIsPink\n", 2, "room descriptor"),
        (
            "segmented_text\tsegment_labels\treward_function\na | b\tUp 1\tx\n",
            2,
            "2 text segment",
        ),
        (
            "segmented_text\tsegment_labels\treward_function\na | | b\tUp 1 | Up 1 | Up 1\tx\n",
            2,
            "empty segment",
        ),
    ],
)
def test_malformed_tsv_reports_file_and_line(
    tmp_path: Path, content: str, line: int, message: str
) -> None:
    path = write(tmp_path / "bad.tsv", content)
    with pytest.raises(DataError, match=message) as caught:
        read_tsv(path)
    assert f"{path}:{line}:" in str(caught.value)


def test_non_utf8_reports_line(tmp_path: Path) -> None:
    path = tmp_path / "latin.tsv"
    path.write_bytes(b"text\tlabel\ngo up\tUp 1\ngo \xe9ast\tRight 1\n")
    with pytest.raises(DataError, match=r"latin\.tsv:3: not valid UTF-8"):
        read_tsv(path)


def test_skipped_rows_are_collected_not_lost(tmp_path: Path) -> None:
    path = write(tmp_path / "a.tsv", "text\tlabel\ngo up\tUp 1\nx\tDELETED\ngo down\tDown 1\n")
    skipped: list[DataError] = []
    examples = read_tsv(path, skipped=skipped)
    assert [e.label for e in examples] == ["Up 1", "Down 1"]
    assert len(skipped) == 1 and f"{path}:3:" in str(skipped[0])


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="not found"):
        read_tsv(tmp_path / "nope.tsv")


def test_unknown_extension(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="unknown data file type"):
        read_file(write(tmp_path / "a.csv", "x"))


# -- .en / .ml ---------------------------------------------------------------------------


def test_read_parallel(tmp_path: Path) -> None:
    write(tmp_path / "x.en", "go up\ngo to the red room\n")
    write(tmp_path / "x.ml", "Up 1\nagentInRegion roomIsRed\n")
    examples = read_parallel(tmp_path / "x.en")
    assert [e.label for e in examples] == ["Up 1", "agentInRegion roomIsRed"]
    assert read_file(tmp_path / "x.en") == examples


def test_read_parallel_line_count_mismatch_names_both(tmp_path: Path) -> None:
    en = write(tmp_path / "x.en", "go up\ngo down\n")
    ml = write(tmp_path / "y.ml", "Up 1\n")
    with pytest.raises(DataError) as caught:
        read_parallel(en, ml)
    message = str(caught.value)
    assert str(en) in message and str(ml) in message and "2" in message and "1" in message


def test_read_parallel_bad_label_line(tmp_path: Path) -> None:
    en = write(tmp_path / "x.en", "go up\ngo down\n")
    write(tmp_path / "x.ml", "Up 1\nDown x\n")
    with pytest.raises(DataError, match=r"x\.ml:2:"):
        read_parallel(en)
    write(tmp_path / "x.ml", "Up 1\nDown 1\n")
    write(tmp_path / "x.en", "go up\n \n")
    with pytest.raises(DataError, match=r"x\.en:2: empty command text"):
        read_parallel(en)


# -- pickles -----------------------------------------------------------------------------


def test_read_python2_style_pickle(tmp_path: Path) -> None:
    records = [
        ("go  right", "Right 1"),
        (["go", "to", "the", "red", "room"], "agentInRegion  roomIsRed"),
    ]
    path = tmp_path / "a.pik"
    path.write_bytes(pickle.dumps(records, protocol=0))
    first, second = read_pickle(path)
    assert (first.text, first.label, first.line) == ("go right", "Right 1", 1)
    assert (second.text, second.label) == ("go to the red room", "agentInRegion roomIsRed")


def test_pickle_of_bytes_strings(tmp_path: Path) -> None:
    path = tmp_path / "b.pik"
    path.write_bytes(pickle.dumps([(b"go up", b"Up 1")], protocol=3))
    (example,) = read_pickle(path)
    assert (example.text, example.label) == ("go up", "Up 1")


@pytest.mark.parametrize(
    ("payload", "message"),
    [
        ({"a": 1}, "list of"),
        ([("only text",)], "pair"),
        ([(3, "Up 1")], "string"),
        ([("go", "Nope 1")], "outside"),
    ],
)
def test_pickle_with_wrong_structure(tmp_path: Path, payload: object, message: str) -> None:
    path = tmp_path / "w.pik"
    path.write_bytes(pickle.dumps(payload, protocol=2))
    with pytest.raises(DataError, match=message):
        read_pickle(path)


def test_truncated_pickle(tmp_path: Path) -> None:
    path = tmp_path / "t.pik"
    path.write_bytes(pickle.dumps([("go", "Up 1")] * 5)[:-7])
    with pytest.raises(DataError, match=r"t\.pik"):
        read_pickle(path)


def _hostile_pickles(marker: Path) -> dict[str, bytes]:
    """Pickles that, if loaded by a plain unpickler, would create ``marker``."""
    command = f"touch {marker}".encode()
    code = f"open({str(marker)!r}, 'w').close()".encode()

    class Reduce:
        def __reduce__(self):
            import os

            return (os.system, (f"touch {marker}",))

    return {
        "reduce-os-system": pickle.dumps(Reduce(), protocol=2),
        "reduce-protocol-0": pickle.dumps(Reduce(), protocol=0),
        "stack-global": pickle.dumps(Reduce(), protocol=4),
        "global-eval": b"cbuiltins\neval\n(V" + code + b"\ntR.",
        "global-exec": b"c__builtin__\nexec\n(V" + code + b"\ntR.",
        "reduce-subprocess": b"csubprocess\ncall\n((S'sh'\nS'-c'\nS'" + command + b"'\nltR.",
        "inst-os-system": b"(S'" + command + b"'\nios\nsystem\n.",
        "obj": b"\x80\x02(cos\nsystem\nV" + command + b"\no.",
        "newobj": b"\x80\x02cbuiltins\nobject\n)\x81.",
        "persid": b"\x80\x02Pfoo\n.",
        "nested-in-list": b"\x80\x02]q\x00(cos\nsystem\nV" + command + b"\n\x85Re.",
    }


@pytest.mark.parametrize("name", sorted(_hostile_pickles(Path("/unused"))))
def test_hostile_pickles_are_refused_without_side_effects(tmp_path: Path, name: str) -> None:
    marker = tmp_path / "pwned"
    payload = _hostile_pickles(marker)[name]
    pickletools.dis(payload, out=open(tmp_path / "dis.txt", "w"))  # noqa: SIM115 - it is valid
    path = tmp_path / f"{name}.pik"
    path.write_bytes(payload)
    with pytest.raises(DataError, match="refused") as caught:
        read_pickle(path)
    assert str(path) in str(caught.value)
    assert not marker.exists()


def test_refusal_names_the_global(tmp_path: Path) -> None:
    path = tmp_path / "g.pik"
    path.write_bytes(b"cos\nsystem\n(S'true'\ntR.")
    with pytest.raises(DataError, match=r"os\.system"):
        read_pickle(path)


# -- whole releases ----------------------------------------------------------------------


#: a tiny release, written in both layouts by the ``write_release`` fixture
RELEASE_PARTS = {
    "train_actions": [("go up three", "Up 3"), ("west three", "West 3")],
    "train_goals": [(["go", "to", "the", "pink", "room"], "agentInRegion  roomIsRed")],
    "test_actions": [("down", "Down 1")],
    "test_goals": [(["push", "it", "to", "green"], "blockInRegion roomIsGreen")],
}


def test_both_layouts_give_identical_examples(
    tmp_path: Path, write_release: Callable[..., None]
) -> None:
    write_release(tmp_path, RELEASE_PARTS)
    assert detect_layout(tmp_path / "tsv") == "tsv"
    assert detect_layout(tmp_path / "original") == "original"
    for split in ("standard", "unseen"):
        a = load_split(tmp_path / "tsv", split)
        b = load_split(tmp_path / "original", split)
        assert a.parts() == b.parts()
        assert a.train[0].source != b.train[0].source  # provenance differs, content does not
        assert [e.aliased_from for e in a.train] == [None, "West 3", None]
        assert a.train == [*a.train_actions, *a.train_goals]


def test_not_a_data_directory(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="not a command data directory"):
        load_split(tmp_path, "standard")
    with pytest.raises(DataError, match="unknown split"):
        load_split(tmp_path, "vanilla")


def test_original_layout_has_no_compound(
    tmp_path: Path, write_release: Callable[..., None]
) -> None:
    write_release(tmp_path, RELEASE_PARTS)
    with pytest.raises(DataError, match="no compound commands"):
        read_compound(tmp_path / "original")


def test_real_layouts_identical(real_data_dir: Path) -> None:
    expected = {
        "standard": {
            "train_actions": 2660,
            "train_goals": 1017,
            "test_actions": 295,
            "test_goals": 114,
        },
        "unseen": {
            "train_actions": 2889,
            "train_goals": 942,
            "test_actions": 66,
            "test_goals": 189,
        },
    }
    for split, counts in expected.items():
        tsv = load_split(real_data_dir, split)
        original = load_split(real_data_dir / "original", split)
        for part in SPLIT_PARTS:
            assert len(tsv.parts()[part]) == counts[part]
            assert tsv.parts()[part] == original.parts()[part]
        assert all(e.kind is UnitKind.ACTION for e in tsv.train_actions + tsv.test_actions)
        assert all(e.kind is UnitKind.GOAL for e in tsv.train_goals + tsv.test_goals)
        aliased = [e for e in tsv.train if e.aliased_from is not None]
        assert [(e.aliased_from, e.label) for e in aliased] == [("West 3", "Left 3")]


def test_real_compound_file(real_data_dir: Path) -> None:
    skipped: list[DataError] = []
    examples = read_compound(real_data_dir, skipped=skipped)
    assert len(examples) + len(skipped) == 629
    assert all(str(error).count(":") >= 2 for error in skipped)
    for example in examples:
        assert " ".join(example.segments or (example.text,)) == example.text
        assert len(example.segments or (example.text,)) == len(example.task.steps)
    with pytest.raises(DataError, match=r"segmented_commands\.tsv:"):
        read_compound(real_data_dir)


# -- writing -----------------------------------------------------------------------------


def test_write_and_read_back(tmp_path: Path) -> None:
    examples = [
        Example("go up three", parse_label("Up 3")),
        Example(
            "go down two then left",
            parse_label("Down 2 | Left 1"),
            segments=("go down two", "then left"),
        ),
    ]
    plain = write_tsv(examples, tmp_path / "plain.tsv")
    assert [(e.text, e.label) for e in read_tsv(plain)] == [(e.text, e.label) for e in examples]
    segmented = write_tsv(examples, tmp_path / "seg.tsv", segmented=True)
    assert read_tsv(segmented) == examples
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plain.tsv", "seg.tsv"]
    umask = os.umask(0)
    os.umask(umask)
    assert plain.stat().st_mode & 0o777 == 0o666 & ~umask  # not a temp file's private 0600


def test_write_refuses_tabs(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="example 1"):
        format_tsv([Example("go\tup", parse_label("Up 1"))])
    with pytest.raises(DataError, match="without segment"):
        format_tsv([Example("a b", parse_label("Up 1 | Up 1"))], segmented=True)


# -- fuzzing: bad bytes are DataError, never another exception ---------------------------

TSV_PIECES = st.sampled_from(
    ["text\tlabel\n", "segmented_text\tsegment_labels\treward_function\n", "go up", "\t", "\n",
     "Up 3", "West 2", " | ", "agentInRegion roomIsRed", "\xff", "\r\n", "", "DELETED", "|"]
)  # fmt: skip


@settings(max_examples=150, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(TSV_PIECES, max_size=20).map("".join), st.binary(max_size=8))
def test_any_tsv_bytes_read_or_fail_cleanly(tmp_path: Path, text: str, noise: bytes) -> None:
    path = tmp_path / "fuzz.tsv"
    path.write_bytes(text.encode("utf-8", "surrogateescape") + noise)
    try:
        examples = read_tsv(path)
    except DataError as error:
        assert str(path) in str(error)
        return
    for example in examples:
        assert example.text and parse_label(example.label) == example.task


@settings(max_examples=150, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.binary(max_size=64))
def test_any_pickle_bytes_read_or_fail_cleanly(tmp_path: Path, payload: bytes) -> None:
    path = tmp_path / "fuzz.pik"
    path.write_bytes(payload)
    try:
        read_pickle(path)
    except DataError as error:
        assert str(path) in str(error)


def test_temporal_directory_reads_formulas_as_callable_units(tmp_path: Path) -> None:
    rows = [
        ("go to the green room but avoid the red room", "& F C G ! R"),
        ("go through the red or yellow room to the green room", "F & | R Y F C"),
        ("go to the blue room", "F B"),
    ]
    body = "".join(f"{text}\t{ltl}\n" for text, ltl in rows)
    (tmp_path / "train.tsv").write_text("text\tltl\n" + body, encoding="utf-8")
    assert detect_layout(tmp_path) == "temporal"
    split = load_split(tmp_path, "standard")
    assert split.test == [] and split.train_actions == []
    units = [example.task.steps[0].unit.value for example in split.train]
    assert units == ["reachAvoiding", "reachThroughEither", "agentInRoom"]
    # the label is the formula back in the data's syntax (or, for F a, the paper's goal)
    assert [example.label for example in split.train][:2] == ["& F C G ! R", "F & | R Y F C"]


@pytest.mark.parametrize(
    ("ltl", "message"),
    [("G ! R", "has no callable unit"), ("F & B", "ends early"), ("F Q", "unknown proposition")],
)
def test_temporal_rows_with_bad_formulas_name_their_line(
    tmp_path: Path, ltl: str, message: str
) -> None:
    (tmp_path / "train.tsv").write_text(f"text\tltl\ngo\tF C\ngo\t{ltl}\n", encoding="utf-8")
    with pytest.raises(DataError, match=rf"train.tsv:3: .*{message}"):
        load_split(tmp_path, "standard")
