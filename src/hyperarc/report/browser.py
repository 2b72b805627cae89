"""Opening a report in a real browser: Debian's Chromium, headless, driven by Playwright.

Used by the browser tests and by the script that regenerates the README's screenshot.
Playwright's own browser download is not used: the system ``chromium`` (installed by
``scripts/setup.sh``) is its executable. Playwright is a development dependency.
"""

from __future__ import annotations

import contextlib
import os
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from hyperarc.errors import MissingTool

CHROMIUM_ARGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
)
CHROMIUM_CANDIDATES = ("/usr/bin/chromium", "chromium", "chromium-browser")


def chromium_executable() -> str | None:
    """The system Chromium's path, or None when it is not installed."""
    for candidate in CHROMIUM_CANDIDATES:
        found = shutil.which(candidate)
        if found:
            return found
    return None


def browser_missing() -> str | None:
    """Why a browser cannot be driven here (None when it can)."""
    if chromium_executable() is None:
        return "Debian's chromium is not installed (scripts/setup.sh installs it as root)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "the playwright package is not installed (pip install -e '.[dev]')"
    return None


@contextlib.contextmanager
def open_page(
    html: str | os.PathLike[str], *, width: int = 1400, height: int = 1000
) -> Iterator[Any]:
    """A Playwright page showing the report file `html`, with page errors collected in
    ``page.errors`` (a list of strings)."""
    reason = browser_missing()
    if reason is not None:
        raise MissingTool(reason)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(
            executable_path=chromium_executable(), args=list(CHROMIUM_ARGS)
        )
        try:
            page = browser.new_page(viewport={"width": width, "height": height})
            errors: list[str] = []
            page.on("pageerror", lambda error: errors.append(str(error)))
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            setattr(page, "errors", errors)  # noqa: B010  (Page has no slot for it)
            page.goto(Path(html).resolve().as_uri())
            yield page
        finally:
            browser.close()


def screenshot_graph(
    html: str | os.PathLike[str],
    png: str | os.PathLike[str],
    *,
    node: int = 0,
    plan: int | None = 1,
    repair: bool = False,
    width: int = 1400,
) -> None:
    """Save a picture of the report's graph section: node `node` clicked (its splits in the
    side panel) and plan `plan` (or the repair's trees) highlighted, in a window `width`
    pixels wide."""
    with open_page(html, width=width) as page:
        page.locator(f'.node[data-node="{node}"]').click()
        if repair:
            page.locator("button.show-repair").click()
        elif plan is not None:
            page.locator(f'button.show-plan[data-plan="{plan}"]').click()
        page.wait_for_timeout(400)  # the smooth scroll
        page.locator("#graph").screenshot(path=str(png))


__all__ = [
    "CHROMIUM_ARGS",
    "browser_missing",
    "chromium_executable",
    "open_page",
    "screenshot_graph",
]
