"""``sidecrash validate``: the validation table of a parameter set against the paper's targets."""
from __future__ import annotations

import argparse
from pathlib import Path

from ..atomic import atomic_write_csv, atomic_write_text
from ..filecheck import check_output_file, path_argument, prefixed
from ..params import available_parameter_sets

#: Exit status when a required target fails (2 is reserved for bad input).
EXIT_TARGET_FAILED = 1


def register(subparsers) -> None:
    """Add the ``validate`` command."""
    p = subparsers.add_parser(
        "validate",
        help="recompute the validation table of a parameter set",
        description=(
            "Recompute every calibration target (value achieved by the parameter set, tolerance, "
            "pass or fail) and write it as PREFIX.csv and PREFIX.md with columns target, source, "
            "expected, achieved, tolerance, passed, required, description. Exit status 0 only when "
            f"every required target passes, {EXIT_TARGET_FAILED} otherwise, 2 for bad input."
        ),
    )
    p.add_argument("--params", default="sedan-2001", metavar="NAME|FILE",
                   help="parameter set: " + ", ".join(available_parameter_sets()) + " or a YAML file (default: sedan-2001)")
    p.add_argument("--spec", default="sedan-2001", metavar="NAME|FILE", help="calibration spec with the targets")
    p.add_argument("--out", type=path_argument, default=Path("results/validation"), metavar="PREFIX",
                   help="output prefix (default: results/validation -> .csv and .md)")
    p.add_argument("--sensitivity", action="store_true",
                   help="also write PREFIX-sensitivity.csv/.md: response to +-20 %% in each parameter group")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Handler of ``sidecrash validate``."""
    from .. import calibration
    from ..calibration import sensitivity, write_validation
    from .. import batch
    from ..progress import Progress, count_calls

    stem = prefixed(prefixed(args.out, ""), "-sensitivity")
    for path in (prefixed(args.out, ".csv"), prefixed(args.out, ".md"),
                 *((prefixed(stem, ".csv"), prefixed(stem, ".md")) if args.sensitivity else ())):
        check_output_file(path, "--out")  # before any collision is simulated
    with Progress("validate", unit="collisions simulated") as progress, count_calls(batch, "simulate_many", progress, size=_n_scenarios):
        table = write_validation(args.params, args.spec, prefixed(args.out, ".csv"), prefixed(args.out, ".md"))
    print(table[["target", "expected", "achieved", "tolerance", "passed", "required"]].to_string(index=False))
    if args.sensitivity:
        with Progress("sensitivity", unit="collisions simulated") as progress, \
                count_calls(batch, "simulate_many", progress, size=_n_scenarios):
            sens = sensitivity(args.params, spec=args.spec)
        atomic_write_csv(prefixed(stem, ".csv"), sens)
        atomic_write_text(prefixed(stem, ".md"), sens.to_markdown(index=False, floatfmt=".4g") + "\n")
        print(sens.to_string(index=False))
    failed = table[table.required & ~table.passed]
    if len(failed):
        print("required targets failed: " + ", ".join(failed.target))
        return EXIT_TARGET_FAILED
    return 0


def _n_scenarios(args, kwargs) -> int:
    """Collisions of one ``simulate_many`` call (its first argument)."""
    scenarios = args[0] if args else kwargs.get("scenarios", ())
    return len(scenarios)
