"""The browser tests' Chromium driver, :mod:`draggn.server.cdp` (the screenshots use it too)."""

from draggn.server.cdp import CHROMIUM, FLAGS, HEADLESS, BrowserError, Page

__all__ = ["CHROMIUM", "FLAGS", "HEADLESS", "BrowserError", "Page"]
