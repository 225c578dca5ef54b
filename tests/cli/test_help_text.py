"""Every option's help reaches the screen whole: rich reads ``[m]`` as markup and drops it."""

from __future__ import annotations

import re

import typer.main
from typer.testing import CliRunner

from robokin.cli.app import app


def _commands():
    root = typer.main.get_command(app)
    for name, cmd in root.commands.items():
        subs = getattr(cmd, "commands", None)
        if subs:
            for sub_name, sub in subs.items():
                yield [name, sub_name], sub
        else:
            yield [name], cmd


def _flat(text: str) -> str:
    return re.sub(r"\s+", " ", re.sub(r"[│╭╮╰╯─]", " ", text))


def test_every_option_help_is_printed_in_full():
    runner = CliRunner()
    missing = []
    for argv, cmd in _commands():
        result = runner.invoke(app, [*argv, "--help"], terminal_width=400, env={"COLUMNS": "400"})
        assert result.exit_code == 0, argv
        shown = _flat(result.output)
        for param in cmd.params:
            help_text = getattr(param, "help", None)
            if help_text and _flat(help_text).strip() not in shown:
                missing.append((" ".join(argv), param.name, help_text))
    assert not missing, missing
