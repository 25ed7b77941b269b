"""What the study's results are turned into: the paper's fits, tables and reconstruction.

:mod:`~sidecrash.analysis.riskfit`
    The eq.-27 logit risk curves fitted to the study (and to crash tests).
:mod:`~sidecrash.analysis.delta_v`
    The paper's Table 6: risks for a struck car's change of speed Delta-V.
:mod:`~sidecrash.analysis.energy_balance`
    The paper's Table 5: crash tests against the model at the same side impact energy.
:mod:`~sidecrash.analysis.reconstruct`
    Accident reconstruction with the fitted curves (the paper's sect. 3).
:mod:`~sidecrash.analysis.tables`
    Result tables read back as inputs (coefficients, risk bands, study tables), checked by
    schemas built from their columns.
"""
