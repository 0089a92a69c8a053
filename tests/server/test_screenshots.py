"""The screenshot command: it brings the page into each state before it takes the picture."""

from __future__ import annotations

from pathlib import Path

import pytest
from cdp import CHROMIUM, BrowserError
from PIL import Image

from draggn.pipeline import Predictor
from draggn.server.app import create_app
from draggn.server.screenshots import STATES, PageState, write_screenshots

pytestmark = pytest.mark.xdist_group("default_model")


def test_states_are_named_once_and_cover_the_issue() -> None:
    names = [state.name for state in STATES]
    assert len(set(names)) == len(names)
    expected = {"idle", "running", "done", "unsure", "cut-short", "refused", "temporal"}
    assert expected <= set(names)


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed")
def test_pictures_are_written_small_and_of_the_state_named(
    default_model_dir: Path, tmp_path: Path
) -> None:
    predictor = Predictor.from_directory(default_model_dir)
    chosen = tuple(s for s in STATES if s.name in {"idle", "refused"})
    written = write_screenshots(
        tmp_path, lambda: create_app(lambda: predictor), ((400, 800),), chosen
    )
    assert [p.name for p in written] == ["idle-400x800.png", "refused-400x800.png"]
    for path in written:
        with Image.open(path) as image:
            # the page's width: the window's 400 px less a scrollbar, if one is drawn
            assert 380 <= image.width <= 400 and image.height >= 600 and image.mode == "P"
        assert path.stat().st_size < 100_000

    # the refused page has red in it (its verdict); the idle page has none of that red
    def red_pixels(path: Path) -> int:
        with Image.open(path) as image:
            data = image.convert("RGB").tobytes()
        pixels = zip(data[0::3], data[1::3], data[2::3], strict=True)
        return sum(1 for r, g, b in pixels if r > 150 and g < 60 and b < 60)

    assert red_pixels(written[1]) > red_pixels(written[0]) + 50


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed")
def test_a_state_that_never_comes_is_an_error(default_model_dir: Path, tmp_path: Path) -> None:
    predictor = Predictor.from_directory(default_model_dir)
    wrong = PageState("wrong", "a refusal that is really done", {"command": "go up"}, "false")
    with pytest.raises(BrowserError, match="timed out"):
        write_screenshots(
            tmp_path, lambda: create_app(lambda: predictor), ((400, 800),), (wrong,), timeout=3
        )
    assert not (tmp_path / "wrong-400x800.png").exists()
