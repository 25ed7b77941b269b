"""``sidecrash calibrate``: refit the estimated parameters of a parameter set."""
from __future__ import annotations

import argparse
from pathlib import Path

from ..atomic import atomic_write_text
from ..filecheck import check_output_file, path_argument, prefixed


def register(subparsers) -> None:
    """Add the ``calibrate`` command."""
    p = subparsers.add_parser(
        "calibrate",
        help="refit the estimated zone and dummy parameters to the paper's targets",
        description=(
            "Fit the estimated parameters of a parameter set (side- and front-zone "
            "characteristics, door-to-torso stiffness) to the targets of a calibration spec, "
            "starting from its prior, and write the fitted set (by default to "
            "results/calibration/, never over the bundled set unless --overwrite-bundled). "
            "Deterministic: the same spec gives the same set. Takes a few minutes; progress on "
            "stderr (a bar on a terminal, a line every 30 s otherwise)."
        ),
    )
    p.add_argument("--spec", default="sedan-2001", metavar="NAME|FILE",
                   help="calibration spec: a name in sidecrash/data/calibration/ or a YAML file (default: sedan-2001)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--output", type=path_argument, metavar="FILE",
                       help=f"where to write the fitted parameter set (default: {DEFAULT_OUTPUT_DIR}/<spec output>.yaml)")
    where.add_argument("--overwrite-bundled", action="store_true",
                       help="replace the bundled set sidecrash/data/params/<spec output>.yaml (the committed "
                            "default; compare the new set with it first)")
    p.add_argument("--report", type=path_argument, metavar="PREFIX", default=None,
                   help="also write the fit report as PREFIX.csv and PREFIX.md")
    p.set_defaults(handler=run)


#: Folder of a calibration's output unless asked otherwise (never the bundled set).
DEFAULT_OUTPUT_DIR = Path("results/calibration")


def output_path(args: argparse.Namespace, spec) -> Path:
    """Where the fitted set goes: ``--output``, the bundled file with ``--overwrite-bundled``,
    else :data:`DEFAULT_OUTPUT_DIR`/<spec output>.yaml."""
    from ..params import PARAMS_DIR

    if args.output is not None:
        return args.output
    if args.overwrite_bundled:
        return PARAMS_DIR / f"{spec.output}.yaml"
    return DEFAULT_OUTPUT_DIR / f"{spec.output}.yaml"


def run(args: argparse.Namespace) -> int:
    """Handler of ``sidecrash calibrate``."""
    from .. import calibration
    from ..calibration import calibrate, load_spec, write_fit_report, write_parameter_set
    from .. import batch
    from ..progress import Progress, count_calls

    spec = load_spec(args.spec)
    check_output_file(output_path(args, spec), "--output")  # before any collision is simulated
    if args.report is not None:
        for suffix in (".csv", ".md"):
            check_output_file(prefixed(args.report, suffix), "--report")
    with Progress("calibrate", unit="collisions simulated") as progress, \
            count_calls(batch, "simulate_many", progress, size=_n_scenarios):
        result = calibrate(spec)
    output = write_parameter_set(result, spec, output_path(args, spec))
    print(result.report.to_string(index=False))
    for note in result.notes:
        print(note)
    print(f"wrote {output} ({result.nfev} model evaluations)")
    if args.report is not None:
        write_fit_report(result, prefixed(args.report, ".csv"))
        atomic_write_text(prefixed(args.report, ".md"), result.report.to_markdown(index=False) + "\n")
    return 0


def _n_scenarios(args, kwargs) -> int:
    """Collisions of one ``simulate_many`` call (its first argument)."""
    scenarios = args[0] if args else kwargs.get("scenarios", ())
    return len(scenarios)
