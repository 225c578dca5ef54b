"""The typer application: one module per command, each exposing ``register(app)``.

Commands import the library lazily inside their functions so that ``robokin --help`` stays fast.
A :class:`robokin.RobokinError` becomes one line on stderr and exit code 2; never a traceback.
"""

from __future__ import annotations

import functools
import importlib
import sys
from collections.abc import Callable
from typing import Any

import typer

from ..errors import RobokinError
from ..text import printable

_SETTINGS: dict[str, Any] = dict(
    name="robokin",
    help="Read, check and convert robot descriptions (URDF, xacro, DH); forward and inverse kinematics.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,   # plain click help: rich's help formatter costs 0.2 s of start-up
    context_settings={"help_option_names": ["-h", "--help"]},
)
app = typer.Typer(**_SETTINGS)

#: Command modules under robokin.cli, each with ``register(app)``; order is the --help order.
COMMAND_MODULES = [
    "check", "rules", "tree", "info", "fk", "ik", "solvers", "convert", "dh2urdf", "urdf2dh", "dh",
    "workspace", "plot", "diff", "view", "srdf",
]


def _user_errors(func: Callable[..., Any]) -> Callable[..., Any]:
    """A command whose RobokinError becomes ``robokin: error: ...`` on stderr and exit 2, however
    the app is invoked (console script, ``python -m robokin`` or typer's CliRunner). The message
    has its control characters escaped: it is one line whatever the names in it hold. A command
    that writes files declares ``follow_symlinks`` (``--follow-symlinks``); its writes follow
    symbolic links only when it is given."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            if "follow_symlinks" not in kwargs:
                return func(*args, **kwargs)
            from ..io.atomic import following_symlinks

            with following_symlinks(bool(kwargs["follow_symlinks"])):  # the command's --follow-symlinks
                return func(*args, **kwargs)
        except RobokinError as exc:
            typer.echo(f"robokin: error: {printable(exc)}", err=True)
            raise typer.Exit(2) from None

    return wrapper


def _wrap_commands(t: typer.Typer) -> None:
    for info in t.registered_commands:
        if info.callback is not None:
            info.callback = _user_errors(info.callback)
    for group in t.registered_groups:
        if group.typer_instance is not None:
            _wrap_commands(group.typer_instance)


def _register(target: typer.Typer, names: list[str]) -> None:
    for name in names:
        try:
            module = importlib.import_module(f"{__package__}.{name}")
        except ModuleNotFoundError as exc:
            if exc.name == f"{__package__}.{name}":
                continue  # a command that is not built yet
            raise
        module.register(target)
    _wrap_commands(target)


_register(app, COMMAND_MODULES)


def _app_for(args: list[str]) -> typer.Typer:
    """The application a command line needs: for ``robokin COMMAND ...``, one holding that command
    alone (typer turns every registered command's signature into click parameters on each run: 90 ms
    for all sixteen), else the whole one (``robokin --help``, a mistyped command)."""
    if not args or args[0] not in COMMAND_MODULES:
        return app
    single = typer.Typer(**_SETTINGS)

    @single.callback()
    def _group() -> None:   # keeps `robokin COMMAND` a subcommand of a group, as in the whole app
        pass

    _register(single, [args[0]])
    return single


def _compile_notice(text: str) -> None:
    typer.echo(f"robokin: {text}", err=True)


def main(argv: list[str] | None = None) -> None:
    """Console entry point: exit 0/1 from the command, 2 with one line on stderr for any user error."""
    from .._jit import set_compile_notice

    set_compile_notice(_compile_notice)
    try:
        args = sys.argv[1:] if argv is None else list(argv)
        code = _app_for(args)(args=args, prog_name="robokin", standalone_mode=False)
    except typer.TyperException as exc:  # typer's (vendored click's) usage errors
        ctx = getattr(exc, "ctx", None)
        if type(exc).__name__ == "NoArgsIsHelpError" and ctx is not None:
            typer.echo(ctx.get_help())
            sys.exit(2)
        where = f" {ctx.info_name}" if ctx is not None and ctx.parent is not None else ""
        message = exc.format_message() if hasattr(exc, "format_message") else str(exc)
        typer.echo(f"robokin{where}: error: {printable(message)} (see robokin{where} --help)", err=True)
        sys.exit(2)
    except RobokinError as exc:
        typer.echo(f"robokin: error: {printable(exc)}", err=True)
        sys.exit(2)
    except (typer.Abort, KeyboardInterrupt):
        typer.echo("robokin: interrupted", err=True)
        sys.exit(2)
    except BrokenPipeError:  # `robokin fk ... | head`
        sys.stderr.close()
        sys.exit(0)
    except Exception as exc:  # a bug in robokin: one line, exit 2; ROBOKIN_DEBUG=1 for the traceback
        import os

        if os.environ.get("ROBOKIN_DEBUG"):
            raise
        typer.echo(f"robokin: internal error: {type(exc).__name__}: {printable(exc)} "
                   "(set ROBOKIN_DEBUG=1 for the traceback, and please report it)", err=True)
        sys.exit(2)
    sys.exit(code if isinstance(code, int) else 0)
