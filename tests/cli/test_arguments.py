"""Bounded number types for argparse."""

from __future__ import annotations

import argparse

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.cli.arguments import float_within, int_within, positive_float, probability


@given(st.integers(-50, 50), st.integers(-50, 50), st.integers(-100, 100))
def test_int_within_accepts_exactly_the_range(low: int, span: int, value: int) -> None:
    high = low + abs(span)
    parse = int_within(low, high)
    if low <= value <= high:
        assert parse(str(value)) == value
    else:
        with pytest.raises(argparse.ArgumentTypeError, match=str(value)):
            parse(str(value))


@given(st.floats(allow_nan=False, allow_infinity=False, min_value=-5, max_value=5))
def test_probability(value: float) -> None:
    if 0.0 <= value <= 1.0:
        assert probability(repr(value)) == value
    else:
        with pytest.raises(argparse.ArgumentTypeError, match="within"):
            probability(repr(value))


@pytest.mark.parametrize("text", ["", "abc", "1.5x", "nan"])
def test_bad_text(text: str) -> None:
    with pytest.raises(argparse.ArgumentTypeError):
        float_within(0.0, 1.0)(text)
    with pytest.raises(argparse.ArgumentTypeError):
        int_within(0)(text)


def test_positive_float_excludes_zero() -> None:
    with pytest.raises(argparse.ArgumentTypeError):
        positive_float("0")
    assert positive_float("0.5") == 0.5
