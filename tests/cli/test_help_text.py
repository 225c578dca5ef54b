"""Every option's help reaches the screen whole: rich reads ``[m]`` as markup and drops it."""

from __future__ import annotations

import json
import os
import subprocess
import sys

# Run in a fresh interpreter at a known width: typer's rich console takes the width from the
# environment of the process (and of earlier tests), and at narrow widths rich abbreviates words.
_PROBE = r'''
import json, re
import typer.main
from typer.testing import CliRunner
from robokin.cli.app import app

def flat(text):
    return re.sub(r"\s+", "", re.sub(r"[\u2502\u256d\u256e\u2570\u256f\u2500]", " ", text))

def commands():
    root = typer.main.get_command(app)
    for name, cmd in root.commands.items():
        subs = getattr(cmd, "commands", None)
        if subs:
            for sub_name, sub in subs.items():
                yield [name, sub_name], sub
        else:
            yield [name], cmd

runner = CliRunner()
report = {"commands": 0, "options": 0, "missing": [], "failed": []}
for argv, cmd in commands():
    result = runner.invoke(app, [*argv, "--help"], terminal_width=400)
    report["commands"] += 1
    if result.exit_code != 0:
        report["failed"].append(argv)
        continue
    shown = flat(result.output)
    for param in cmd.params:
        text = getattr(param, "help", None)
        if text:
            report["options"] += 1
            if flat(text) not in shown:
                report["missing"].append([" ".join(argv), param.name, text])
print(json.dumps(report))
'''


def test_every_option_help_is_printed_in_full():
    env = {**os.environ, "COLUMNS": "400", "TERMINAL_WIDTH": "400", "NO_COLOR": "1"}
    out = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    report = json.loads(out.stdout)
    assert report["commands"] >= 14 and report["options"] >= 100, report
    assert not report["failed"], report["failed"]
    assert not report["missing"], report["missing"]
