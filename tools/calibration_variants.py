"""Fit the weighting variants of a calibration spec and compare what they give.

The variants are edits of the bundled spec listed in
``sidecrash/data/calibration/variants/<spec>.yaml`` (sidecrash.variants). Each is fitted with
``sidecrash calibrate``'s deterministic fit (about 23 s each here at load 1.0, 2026-12-25) and the fitted sets are compared
on every calibration metric and on risk curves fitted over a grid of their own collisions.

Run: ``.venv/bin/python tools/calibration_variants.py [--variants sedan-2001] [--out DIR] [NAME ...]``
(default DIR results/calibration/variants; names restrict the run). docs/calibration.md quotes
its ``comparison.md``.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from sidecrash.errors import EXIT_BAD_INPUT, InputError
from sidecrash.variants import run_variants


def main(argv: list[str] | None = None) -> int:
    """Run the variants; bad input (a variants file, a name) is one line on stderr and status 2."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", default="sedan-2001", help="variants file: a spec name or a YAML file")
    parser.add_argument("--out", default="results/calibration/variants", help="output folder")
    parser.add_argument("names", nargs="*", help="only these variants (default: all)")
    args = parser.parse_args(argv)
    try:
        run_variants(args.variants, args.out, args.names or None)
    except InputError as exc:
        print(f"calibration_variants: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print((Path(args.out) / "comparison.md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
