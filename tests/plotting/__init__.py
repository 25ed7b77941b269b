"""Tests of sidecrash.plotting, one module per module of the package."""
