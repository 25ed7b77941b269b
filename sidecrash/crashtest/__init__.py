"""Crash tests, all in one place: read NHTSA and ISO-MME downloads, derive side impact metrics.

Modules (pvlib ``iotools`` style: each reader parses, then reads into one model):

* :mod:`~sidecrash.crashtest.model`: :class:`CrashTest`, :class:`Channel`, the NHTSA tables and
  code tables;
* readers: :mod:`~sidecrash.crashtest.ev5` (EV5 ASCII X-Y), :mod:`~sidecrash.crashtest.uds`
  (UDS-1992), :mod:`~sidecrash.crashtest.isomme` (ISO-MME), one entry point :func:`read_test`
  (:mod:`~sidecrash.crashtest.read`), and :mod:`~sidecrash.crashtest.fetch` (NHTSA downloads
  by test number into a cache);
* measures: :mod:`~sidecrash.crashtest.channels` (head resultant, rib deflection),
  :mod:`~sidecrash.crashtest.kinematics` (struck-car Delta-V and E_KB*),
  :mod:`~sidecrash.crashtest.crush` (W_DB from a crush profile or by CRASH3);
* :mod:`~sidecrash.crashtest.metrics`: :func:`metrics_from_test` with its
  :class:`MetricOptions`, the simulation summary's column names;
* :mod:`~sidecrash.crashtest.table`: :func:`metrics_table`, tables of published metrics;
* :mod:`~sidecrash.crashtest.experiments`: the study's ``experiments`` section and table.

References by key in ``docs/references.md`` (``CrashTestFormats`` for the file formats).
"""
from __future__ import annotations

from .channels import head_resultant_g, rib_deflection_mm
from .crush import Crash3Coefficients, CrushProfile, crash3_energy, deformation_work_from_profile
from .experiments import (DEFAULT_EXPERIMENTS, EXPERIMENT_COLUMNS, ExperimentEntry, check_experiments,
                          experiment_input_files, experiments_table, write_experiments)
from .fetch import FetchError, fetch_test, find_or_fetch
from .kinematics import StruckKinematics, require_side_test, struck_car_kinematics
from .metrics import EXPERIMENT_METRICS, METRIC_COLUMNS, TEXT_COLUMNS, MetricOptions, metrics_from_test
from .model import Channel, CrashTest, dummy_family, is_es2re
from .read import read_test
from .table import metrics_table

__all__ = [
    "read_test",
    "CrashTest",
    "Channel",
    "is_es2re",
    "dummy_family",
    "head_resultant_g",
    "rib_deflection_mm",
    "StruckKinematics",
    "struck_car_kinematics",
    "require_side_test",
    "CrushProfile",
    "Crash3Coefficients",
    "crash3_energy",
    "deformation_work_from_profile",
    "MetricOptions",
    "metrics_from_test",
    "METRIC_COLUMNS",
    "TEXT_COLUMNS",
    "EXPERIMENT_METRICS",
    "metrics_table",
    "FetchError",
    "fetch_test",
    "find_or_fetch",
    "DEFAULT_EXPERIMENTS",
    "EXPERIMENT_COLUMNS",
    "ExperimentEntry",
    "check_experiments",
    "experiment_input_files",
    "experiments_table",
    "write_experiments",
]
