"""`robokin COMMAND ...` builds an application holding that command alone (start-up: typer turns every
registered command's signature into click parameters on each run); it must behave as the whole one."""

from __future__ import annotations

import pytest

from robokin.cli import app as cli


def _run(application, args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[object, str, str]:
    try:
        code = application(args=args, prog_name="robokin", standalone_mode=False)
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("name", cli.COMMAND_MODULES)
def test_a_command_alone_has_the_help_of_the_whole_application(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    single = cli._app_for([name, "--help"])
    assert single is not cli.app
    assert len(single.registered_commands) + len(single.registered_groups) == 1
    assert _run(single, [name, "--help"], capsys) == _run(cli.app, [name, "--help"], capsys)


def test_the_top_level_and_unknown_commands_use_the_whole_application() -> None:
    assert cli._app_for([]) is cli.app
    assert cli._app_for(["--help"]) is cli.app
    assert cli._app_for(["ikk", "x"]) is cli.app


def test_a_command_alone_runs_as_in_the_whole_application(capsys: pytest.CaptureFixture[str], tmp_path) -> None:
    from pathlib import Path

    robot = Path(__file__).resolve().parents[2] / "robots" / "ur5.urdf"
    args = ["fk", str(robot), "0", "0.1", "0.2", "0.3", "0.4", "0.5", "--link", "tool0", "--format", "json"]
    assert _run(cli._app_for(args), args, capsys) == _run(cli.app, args, capsys)
    with pytest.raises(SystemExit) as exc:
        cli.main(["fk", str(robot), "0", "0.1"])      # too few values: one line, exit 2
    assert exc.value.code == 2
    assert "robokin: error:" in capsys.readouterr().err
