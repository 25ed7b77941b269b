"""How accurate a Saltelli design is at a given size, on a test function with known indices.

Why the default uncertainty study keeps one Sobol' design (``uncertainty.sensitivity.replicates:
1``) and what a replicated design needs (README, Uncertainty and sensitivity). For the study's
25 inputs it measures, at n base points:

* **pairing**: the largest rank correlation over the inputs between an input's A and B columns
  (:func:`sidecrash.uncertainty.pairing_correlation`; the study's design,
  :func:`sidecrash.uncertainty.sensitivity_sample`, takes A and B from dimensions 1-25 and 26-50
  of one 50-dimensional scrambled Sobol' sequence; the total index compares A with A whose
  column i comes from B, so A_i and B_i should be independent), the median over the seeds,
  beside the study's limit 4 / sqrt(n) and the typical largest of 25 independent pairs,
  about 2.5 / sqrt(n);
* **error** of SALib's total-index estimator against the closed form of Sobol's G-function
  (Saltelli et al. 2010, Comput. Phys. Commun. 181, 259-270, test case of sect. 4; the
  coefficients a_i below are this tool's choice: five important inputs, five small, fifteen
  negligible, as in the study), the largest over the inputs of the bias and of the RMS error
  over the seeds, for the study's scrambled Sobol' design and for plain Monte Carlo
  (independent uniform A and B in the same row layout).

The G-function f = prod_i (|4 x_i - 2| + a_i) / (1 + a_i) on [0, 1]^25 has V_i = 1 / (3 (1 +
a_i)^2), V = prod_i (1 + V_i) - 1 and ST_i = V_i prod_{j != i} (1 + V_j) / V.

Run: ``.venv/bin/python tools/sobol_design_study.py [--seeds 16]`` (about 10 s).
"""
from __future__ import annotations

import argparse

import numpy as np

N_INPUTS = 25
#: G-function coefficients: small a_i = an important input.
G_COEFFICIENTS = np.array([0.0, 0.5, 1.0, 2.0, 4.5] + [9.0] * 5 + [99.0] * 15)
SIZES = (16, 32, 64, 128, 256, 512)


def g_function(x: np.ndarray) -> np.ndarray:
    return np.prod((np.abs(4.0 * x - 2.0) + G_COEFFICIENTS) / (1.0 + G_COEFFICIENTS), axis=1)


def g_total_indices() -> np.ndarray:
    v = 1.0 / (3.0 * (1.0 + G_COEFFICIENTS) ** 2)
    return v * np.prod(1.0 + v) / (1.0 + v) / (np.prod(1.0 + v) - 1.0)


def saltelli_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """SALib's row layout of one base point per block: A, A with column i from B (i = 1..D), B
    (for the Monte Carlo arm; the Sobol' arm is the study's own sample)."""
    n, d = a.shape
    x = np.repeat(a[:, None, :], d + 2, axis=1)
    x[:, -1] = b
    for i in range(d):
        x[:, 1 + i, i] = b[:, i]
    return x.reshape(-1, d)


def main() -> None:
    from SALib.analyze import sobol

    from sidecrash.uncertainty import PAIRING_LIMIT_SIGMAS, pairing_correlation, sensitivity_sample

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=16, help="independent scramblings and Monte Carlo samples per size")
    args = parser.parse_args()
    problem = {"num_vars": N_INPUTS, "names": [f"x{i + 1}" for i in range(N_INPUTS)], "bounds": [[0.0, 1.0]] * N_INPUTS}
    truth = g_total_indices()
    print(f"G-function, {N_INPUTS} inputs, {args.seeds} seeds per size; true ST of the first five: "
          + ", ".join(f"{v:.3f}" for v in truth[:5]))
    print("| base points n | A-B pairing, largest rank correlation (Sobol') | limit 4/sqrt(n) | independent, "
          "about 2.5/sqrt(n) | ST bias, Sobol' | ST RMS error, Sobol' | ST bias, Monte Carlo | ST RMS error, Monte Carlo |")
    print("|---|---|---|---|---|---|---|---|")
    for n in SIZES:
        pairing, qmc_st, mc_st = [], [], []
        for seed in range(args.seeds):
            x, replicate = sensitivity_sample(problem, n, 1, seed)
            pairing.append(float(np.max(pairing_correlation(x, replicate, N_INPUTS))))
            qmc_st.append(sobol.analyze(problem, g_function(x), calc_second_order=False, num_resamples=10, seed=1)["ST"])
            u = np.random.default_rng(seed).random((n, 2 * N_INPUTS))
            mc_st.append(sobol.analyze(problem, g_function(saltelli_rows(u[:, :N_INPUTS], u[:, N_INPUTS:])),
                                       calc_second_order=False, num_resamples=10, seed=1)["ST"])
        cells = []
        for est in (np.array(qmc_st), np.array(mc_st)):
            cells += [np.abs(est.mean(axis=0) - truth).max(), np.sqrt(((est - truth) ** 2).mean(axis=0)).max()]
        print(f"| {n} | {np.median(pairing):.2f} | {PAIRING_LIMIT_SIGMAS / np.sqrt(n):.2f} | {2.5 / np.sqrt(n):.2f} | "
              + " | ".join(f"{c:.3f}" for c in cells) + " |")


if __name__ == "__main__":
    main()
