"""``python -m knotwork.studio [--port N] [--no-browser] [FILE.json]``."""

from __future__ import annotations

import argparse
import sys

from .cli import add_parser


def main() -> int:
    parser = argparse.ArgumentParser(prog="python -m knotwork.studio")
    sub = parser.add_subparsers(dest="command")
    add_parser(sub)
    args = parser.parse_args(["studio", *sys.argv[1:]])
    status: int = args.run(args)
    return status


if __name__ == "__main__":
    sys.exit(main())
