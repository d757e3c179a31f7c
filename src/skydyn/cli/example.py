"""``skydyn example NAME``: print a commented scenario file to start from."""

from __future__ import annotations

import argparse
from typing import Any

from ..checks import ParameterError
from ..examples import EXAMPLES, example


def add_parser(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "example",
        help="print a commented scenario file",
        description="Print a commented example scenario file: skydyn example fun-jump > jump.toml",
    )
    parser.add_argument("name", nargs="?", choices=list(EXAMPLES), help="which example")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    if args.name is None:
        raise ParameterError(f"give the example's name, one of: {', '.join(EXAMPLES)}")
    print(example(args.name), end="")
    return 0
