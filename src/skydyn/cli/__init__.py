"""The ``skydyn`` command line: ``main(argv) -> int``, a thin layer over the public API.

Each subcommand lives in its own module with ``add_parser(subparsers)`` and
``run(args) -> int``. Errors in the user's input are reported as one line on
stderr with exit status 2, never a traceback.
"""

from __future__ import annotations

import argparse
import difflib
import os
import re
import signal
import sys
import threading
from collections.abc import Sequence
from typing import Any

from .. import __version__
from ..checks import ParameterError
from ..core.run import IntegrationError
from ..io.unit_text import restate_message
from . import (
    atmosphere,
    example,
    log,
    montecarlo,
    openings,
    presets,
    reproduce,
    simulate,
    spot,
    sweep,
    validate,
)

__all__ = ["main"]

_COMMANDS = (
    simulate,
    sweep,
    montecarlo,
    openings,
    atmosphere,
    presets,
    example,
    reproduce,
    validate,
    log,
    spot,
)

EPILOG = """examples:
  skydyn simulate                              the paper's jumper, 25 m² canopy, exit 5 000 m
  skydyn simulate --jumper belly --exit-altitude 13500ft --deploy-altitude 3000ft --units imperial
  skydyn example fun-jump > jump.toml && skydyn simulate jump.toml --plot jump.png
  skydyn sweep --vary canopy_area=15,25,33 --vary exit_altitude=5000,20000
  skydyn atmosphere --altitude 0 5000 11000 20000
  skydyn reproduce --out out                   the paper's Table 2, Figures 4–7 and a report

'skydyn COMMAND --help' describes each command.
"""


class _Parser(argparse.ArgumentParser):
    """argparse, with usage errors reported on one line, and negative quantities as values.

    argparse takes a token for a value rather than an option when it looks like a negative
    number, by a pattern of its own (``-1500``, ``-.5``) that a unit defeats: ``--exit-east
    -1500ft`` was refused as a missing value. No option of skydyn's starts with a digit, so any
    token of a minus and a digit (or a point and a digit) is a value here.
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        # argparse's own attribute (CPython 3.8-3.14); without it the default stays.
        self._negative_number_matcher = re.compile(r"^-\.?\d")

    def error(self, message: str) -> None:  # type: ignore[override]
        hint = ""
        if message.startswith("unrecognized arguments: "):
            unknown = message.split(": ", 1)[1].split()[0].split("=")[0]
            options = [o for action in self._actions for o in action.option_strings]
            close = difflib.get_close_matches(unknown, options, n=1, cutoff=0.6)
            hint = f"; did you mean {close[0]}?" if close else ""
        self.exit(2, f"{self.prog}: error: {message}{hint} (see '{self.prog} --help')\n")

    def parse_known_args(self, args: Any = None, namespace: Any = None) -> Any:
        # Report unknown options from the subcommand's parser, which knows its options.
        parsed, extras = super().parse_known_args(args, namespace)
        if extras and getattr(parsed, "subparser", None) is not None:
            parsed.subparser.error("unrecognized arguments: " + " ".join(extras))
        return parsed, extras


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="skydyn",
        description="Simulate skydives: freefall through a real atmosphere, canopy opening, descent.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"skydyn {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for command in _COMMANDS:
        command.add_parser(subparsers)
    for subparser in subparsers.choices.values():
        subparser.set_defaults(subparser=subparser)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line with ``argv`` (default ``sys.argv[1:]``); return the exit status."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as stop:  # argparse has printed its one-line usage error or help
        return int(stop.code or 0)
    if args.command is None:
        parser.print_help()
        return 2
    previous = _on_sigterm()
    try:
        code = int(args.run(args))
        sys.stdout.flush()  # a closed pipe shows here, not at exit
        return code
    except BrokenPipeError:
        return _pipe_closed()
    except (ValueError, IntegrationError, OSError) as error:
        message = str(error)
        system = getattr(args, "resolved_units", None)
        if isinstance(error, ParameterError) and system:
            message = restate_message(message, system)  # in the units the user reads
        print(f"skydyn {args.command}: error: {message}", file=sys.stderr)
        return 2
    except Terminated:
        print(f"skydyn {args.command}: terminated", file=sys.stderr)
        return 128 + signal.SIGTERM
    except KeyboardInterrupt:
        print(f"skydyn {args.command}: interrupted", file=sys.stderr)
        return 130
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where the program is, so that it unwinds as after Ctrl-C (temporary files removed)."""


def _raise_terminated(signum: int, frame: Any) -> None:
    raise Terminated


def _on_sigterm() -> Any:
    """Make SIGTERM raise :class:`Terminated` for the run; the handler it replaces (None: none set)."""
    if threading.current_thread() is not threading.main_thread():
        return None
    return signal.signal(signal.SIGTERM, _raise_terminated)


def _pipe_closed() -> int:
    """The reader of stdout has gone (``skydyn simulate | head -1``): stop quietly.

    As the Python documentation advises (library/signal, "Note on SIGPIPE"): point stdout at
    devnull, so that flushing it at exit raises nothing, and exit with 128 + SIGPIPE, the status
    of a program the pipe stopped.
    """
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):  # stdout is not a file (a test's capture)
        pass
    return 128 + 13  # SIGPIPE


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
