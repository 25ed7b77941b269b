"""``sidecrash injury``: ES-2re head, torso and joint injury risks from HIC36 and rib deflection.

Prints P(AIS n+) per level as an aligned table (paper eqs. 21, 22 and 28, plus the Kuppa 2004
AIS2+/AIS4+ curves); see :mod:`sidecrash.injury` for the curves and their sources.
"""
from __future__ import annotations

import argparse

from .. import injury, injurycurves

__all__ = ["register", "run", "format_report"]

#: Decimals printed for a probability [-] (0.001 = 0.1 %).
PROBABILITY_DECIMALS = 3

#: Shown where a level has no curve for that body region.
MISSING = "-"

#: Column gap of the tables [characters].
COLUMN_GAP = "  "

_DESCRIPTION = """\
Injury risk of the ES-2re dummy, P(AIS n+) as a fraction, from the head injury criterion HIC36
and the maximum rib deflection:

  head  (lognormal):  P = Phi((ln HIC36 - mu) / sigma)          paper eq. 21 for AIS3+
  torso (logistic):   P = 1 / (1 + exp(c0 - c1 * D_mm))         paper eq. 22 for AIS3+
  joint:              P = 1 - (1 - P_head) (1 - P_torso)        paper eq. 28

Default curves: S. Kuppa, "Injury criteria for side impact dummies", NHTSA 2004 (docket
NHTSA-2004-17694): head AIS2+/3+/4+, thorax AIS3+/4+ (sidecrash/data/risk_curves.yaml)."""

_EPILOG = """\
A curve file (--curves) has the schema of sidecrash/data/risk_curves.yaml: a list `curves` of
entries with name, body_region, ais_level, predictor, form (lognormal | logistic |
prasad_mertz), parameters, source and status, and optionally `es2re_mapping`, e.g.
{P_torso_AIS3: my_curve}, whose keys replace the same keys of the default ES-2re set.
Example: sidecrash injury --hic36 1000 --rib-mm 42"""


def register(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Add the ``injury`` command to the CLI's subparsers; returns its parser."""
    parser = subparsers.add_parser(
        "injury",
        help="ES-2re head/torso/joint injury risk from HIC36 and rib deflection",
        description=_DESCRIPTION,
        epilog=_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "--hic36", type=float, required=True, metavar="VALUE",
        help="HIC36 of the resultant head acceleration (a in g, t in s; paper eq. 18), "
             "a finite number >= 0 (required)",
    )
    parser.add_argument(
        "--rib-mm", dest="rib_mm", type=float, required=True, metavar="VALUE",
        help="maximum rib deflection [mm] (paper eq. 20), a finite number >= 0 (required)",
    )
    parser.add_argument(
        "--curves", metavar="FILE", default=None,
        help="extra risk-curve YAML file: its curves are added to the built-in ones, its "
             "es2re_mapping (if any) overrides keys of the default ES-2re set, and its other "
             "curves with predictor HIC36 or rib_deflection_mm are listed below the table "
             "(default: built-in curves only)",
    )
    parser.set_defaults(handler=run)
    return parser


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    """Left-aligned text table with columns as wide as their widest cell."""
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
    return [COLUMN_GAP.join(cell.ljust(w) for cell, w in zip(r, widths)).rstrip()
            for r in [header, *rows]]


def _p(value: float | None) -> str:
    return MISSING if value is None else f"{value:.{PROBABILITY_DECIMALS}f}"


def format_report(hic36: float, rib_mm: float, curve_set: injurycurves.CurveSet,
                  extra: injurycurves.CurveSet | None = None) -> str:
    """Text report of the ES-2re risks (and of the extra file's own curves).

    Parameters
    ----------
    hic36 : float
        HIC36 [-].
    rib_mm : float
        Maximum rib deflection [mm].
    curve_set : CurveSet
        Curves and ES-2re mapping to use.
    extra : CurveSet, optional
        Curves of a user file; those with predictor HIC36 or rib_deflection_mm that the
        mapping does not use are evaluated and listed.

    Returns
    -------
    str
        The report, lines joined by ``\\n`` (no trailing newline).
    """
    risks = injury.es2re_risks(hic36, rib_mm, curves=curve_set)
    mapping = curve_set.es2re_mapping
    levels = sorted({int(k.rsplit("AIS", 1)[1]) for k in risks})
    rows = [
        [f"AIS{n}+", _p(risks.get(f"P_head_AIS{n}")), _p(risks.get(f"P_torso_AIS{n}")),
         _p(risks.get(f"P_joint_AIS{n}"))]
        for n in levels
    ]
    lines = [
        f"ES-2re injury risk P(AIS n+) for HIC36 = {hic36:g}, "
        f"maximum rib deflection = {rib_mm:g} mm",
        *_table(["level", "head", "torso", "joint"], rows),
        "curves:",
        *(f"  {key}: {name} ({curve_set[name].status})" for key, name in mapping.items()),
    ]
    if extra is not None:
        inputs = {"HIC36": hic36, "rib_deflection_mm": rib_mm}
        used = set(mapping.values())
        evaluable = [c for c in extra.values() if c.predictor in inputs and c.name not in used]
        skipped = [c.name for c in extra.values() if c.predictor not in inputs]
        if evaluable:
            lines.append("other curves from the curve file:")
            lines += _table(
                ["curve", "region", "level", "predictor", "value", "risk", "status"],
                [[c.name, c.body_region, f"AIS{c.ais_level}+", c.predictor,
                  f"{inputs[c.predictor]:g}",
                  _p(injury.risk(c.name, inputs[c.predictor], curve_set)), c.status]
                 for c in evaluable],
            )
        if skipped:
            lines.append("not evaluated (predictor not given): " + ", ".join(skipped))
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Handler of ``sidecrash injury``: print the risk table; returns exit status 0.

    Raises
    ------
    InputError
        Bad values or a bad curve file (the CLI prints one line and exits with status 2).
    """
    extra = None
    curve_set = injurycurves.builtin_curves()
    if args.curves is not None:
        extra = injurycurves.load_curves(args.curves)
        curve_set = injurycurves.combine_curves(curve_set, extra)
    report = format_report(args.hic36, args.rib_mm, curve_set, extra)  # all checks before output
    print(report)
    return 0
