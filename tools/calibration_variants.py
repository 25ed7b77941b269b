"""Fit the weighting variants of a calibration spec and compare what they give.

The variants are edits of the bundled spec listed in
``sidecrash/data/calibration/variants/<spec>.yaml`` (sidecrash.variants). Each is fitted with
``sidecrash calibrate``'s deterministic fit (16-32 s each here) and the fitted sets are compared
on every calibration metric and on risk curves fitted over a grid of their own collisions.

Run: ``.venv/bin/python tools/calibration_variants.py [--variants sedan-2001] [--out DIR] [NAME ...]``
(default DIR results/calibration/variants; names restrict the run). docs/calibration.md quotes
its ``comparison.md``.
"""
from __future__ import annotations

import argparse

from sidecrash.variants import run_variants


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", default="sedan-2001", help="variants file: a spec name or a YAML file")
    parser.add_argument("--out", default="results/calibration/variants", help="output folder")
    parser.add_argument("names", nargs="*", help="only these variants (default: all)")
    args = parser.parse_args()
    run_variants(args.variants, args.out, args.names or None)
    print(open(f"{args.out}/comparison.md").read())


if __name__ == "__main__":
    main()
