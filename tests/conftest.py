"""Fixtures for the whole suite."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True, scope="session")
def _private_mesh_cache(tmp_path_factory):
    """The mesh cache of the test run lives in a temporary folder, never in the user's cache."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("ROBOKIN_CACHE_DIR", str(tmp_path_factory.mktemp("robokin-cache")))
        mp.delenv("ROBOKIN_NO_CACHE", raising=False)
        yield


@pytest.fixture(autouse=True, scope="session")
def _one_click_command_per_app():
    """typer's ``CliRunner.invoke(app, ...)`` turns the whole application into a click command on every
    call (each command's signature and type hints: about 70 ms for robokin's sixteen), which was most of
    the time of the tests that invoke it a thousand times. The command is built once per application
    and its set of commands, as the console script's process builds it once."""
    import typer.main
    import typer.testing

    build = typer.main.get_command
    built: dict[tuple, object] = {}

    def once(app):  # type: ignore[no-untyped-def]
        key = (id(app), tuple(id(c.callback) for c in app.registered_commands),
               tuple(id(g.typer_instance) for g in app.registered_groups))
        if key not in built:
            built[key] = (app, build(app))   # the app is kept: its id stays its own
        return built[key][1]

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(typer.testing, "_get_command", once, raising=False)   # a typer without it: only slower
        yield
