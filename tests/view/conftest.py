"""The browser the view tests drive: Debian's Chromium, one per session. A missing browser fails the
tests (it never skips them): CI installs it (.ci/run)."""

from __future__ import annotations

import pytest

from .page import launch


@pytest.fixture(scope="session")
def browser():  # type: ignore[no-untyped-def]
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = launch(p)
        yield b
        b.close()
