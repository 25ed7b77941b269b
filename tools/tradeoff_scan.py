"""Scan the struck side's spring-back against the calibration targets (sidecrash.tradeoff).

Issue 20 asks for the NCAP test's derived time of maximum crush within 55-95 ms and its peak
Delta-V within 10 % of 6.6 m/s. Both depend on how much the side springs back and how fast
(its largest elastic recovery e_max and its unloading exponent n). This scan scores a grid of
the two, every other value as the bundled set has it, on every structure-stage target of the
spec, and states the frontier between those two targets. The default 33 points take about 6 s
here (load about 0.8, 2026-12-25).

Run: ``.venv/bin/python tools/tradeoff_scan.py [--out DIR] [--axis NAME=V1,V2,...]``
(default DIR docs; each ``--axis`` replaces the default grid's axes). It writes
``tradeoff-side-recovery.csv`` and ``.md``; docs/calibration.md quotes the markdown.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from sidecrash.atomic import atomic_write_csv, atomic_write_text
from sidecrash.calibration import load_spec
from sidecrash.errors import EXIT_BAD_INPUT, InputError
from sidecrash.tradeoff import frontier, parameter_scan, scan_markdown

#: The default grid: e_max up to the spec's bound (0.15 m), n around the fitted 5.5 (finer
#: where the two targets meet: 6 and 6.5).
AXES = {"side_elastic_limit_m": [0.04, 0.07, 0.10, 0.15],
        "side_unloading_exponent": [3.0, 4.0, 5.5, 6.0, 6.5, 8.0, 12.0, 20.0]}
#: The targets shown in the markdown table (all are in the CSV).
SHOWN = ["ncap_t_max_crush_accel_ms", "ncap_peak_delta_v_m_s", "ncap_t_half_delta_v_ms", "ncap_static_crush_mm",
         "restitution_30kmh", "restitution_60kmh", "restitution_drop_30_60kmh", "E_SI_example_kJ",
         "iihs_b_pillar_to_seat_centreline_cm"]
TIME, DELTA_V = "ncap_t_max_crush_accel_ms", "ncap_peak_delta_v_m_s"
#: The calibration spec and the parameter set the scan varies (the bundled ones).
SPEC = "sedan-2001"


def _axis(text: str) -> tuple[str, list[float]]:
    name, _, values = text.partition("=")
    try:
        return name.strip(), [float(v) for v in values.split(",") if v.strip()]
    except ValueError:
        raise InputError(f"--axis {name.strip()}", values, "comma-separated numbers") from None


def main(argv: list[str] | None = None) -> int:
    """Run the scan; bad input is one line on stderr and status 2."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="docs", help="output folder")
    parser.add_argument("--axis", action="append", default=[], help="NAME=V1,V2,... (repeatable)")
    args = parser.parse_args(argv)
    try:
        axes = dict(_axis(a) for a in args.axis) if args.axis else AXES
        spec = load_spec(SPEC)
        scan = parameter_scan(axes, params=SPEC, spec=spec)
        time_front = frontier(scan, TIME, DELTA_V, maximise=True)
        dv_front = frontier(scan, DELTA_V, TIME, maximise=False)
    except InputError as exc:
        print(f"tradeoff_scan: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_csv(out / "tradeoff-side-recovery.csv", scan, float_format="%.6g")
    time_target, dv_target = spec.target(TIME), spec.target(DELTA_V)
    summary = (f"Points scored: {time_front['points']}. Passing both the derived time of maximum crush "
               f"({time_target.expected_text} ms) and the peak Delta-V ({dv_target.expected_text} "
               f"{dv_target.tolerance_text} m/s): {time_front['both']}. "
               f"Latest derived time where the peak Delta-V holds: {time_front['best']:.1f} ms; "
               f"least peak Delta-V where the derived time holds: {dv_front['best']:.3f} m/s.\n")
    text = ("<!-- Written by tools/tradeoff_scan.py (sidecrash.tradeoff); a value outside its target is "
            "marked *. -->\n\n" + scan_markdown(scan, [*axes, *SHOWN]) + "\n" + summary)
    atomic_write_text(out / "tradeoff-side-recovery.md", text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
