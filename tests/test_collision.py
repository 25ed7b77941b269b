"""sidecrash.collision: the state layout, the equations of motion's kinematic rows, the step
split, and the tyres' share of the work (whole-run invariants: tests/integration/)."""
from __future__ import annotations

import numpy as np
import pytest

import sidecrash
from sidecrash.collision import (BODY_FIELDS, CAR_A, CAR_B, N_BODY, OMEGA, PSI, VX, VY, X, Y, StateLayout,
                                 integrate_collision, step_counts)
from sidecrash.simulation import build_model


def test_state_layout_covers_the_state_vector_once():
    layout = StateLayout(n_zones_b=7, n_pairs=21)
    positions = [*range(layout.n_states)]
    taken = [*positions[layout.body(CAR_A)], *positions[layout.body(CAR_B)], layout.w_da,
             *positions[layout.w_db], layout.w_tab, layout.w_fa, layout.w_fb, *positions[layout.crush]]
    assert sorted(taken) == positions  # every state has one place, none two
    assert layout.n_kinematic == 2 * N_BODY == layout.w_da
    assert len(positions[layout.w_db]) == 7 and len(positions[layout.crush]) == 21
    assert (X, Y, PSI, VX, VY, OMEGA) == tuple(range(N_BODY)) and len(BODY_FIELDS) == N_BODY
    assert layout.index(CAR_B, PSI) == N_BODY + PSI


def test_model_layout_matches_the_model():
    setup = build_model(sidecrash.Scenario.default())
    layout = setup.model.layout
    assert layout.n_zones_b == len(setup.struck.zones)
    assert layout.n_pairs == setup.model.contact.n_pairs
    assert setup.y0.size == layout.n_states
    # The initial state: the cars' kinematics only, work integrals and crushes at zero.
    assert not setup.y0[layout.n_kinematic:].any()
    body_b = setup.model.body(setup.y0, CAR_B)
    assert body_b[PSI] == 0.0 and body_b[OMEGA] == 0.0


def test_kinematic_rows_are_the_velocities():
    setup = build_model(sidecrash.Scenario.default(road__tyres=False))
    model = setup.model
    y = setup.y0.copy()
    y[model.layout.index(CAR_A, OMEGA)] = 0.3
    dy, _ = model.rhs(0.0, y, model.contact.new_history(0.0), diagnostics=True)
    for k in (CAR_A, CAR_B):
        body, rate = model.body(y, k), model.body(dy, k)
        assert (rate[X], rate[Y], rate[PSI]) == (body[VX], body[VY], body[OMEGA])


def test_states_and_rates_read_the_run_by_name():
    setup = build_model(sidecrash.Scenario.default(road__tyres=False, occupant__enabled=False))
    run = integrate_collision(setup.model, setup.y0, 5e-4, 0.01, setup.model.contact.new_history(0.0))
    body, rate = setup.model.states(run, CAR_A), setup.model.rates(run, CAR_A)
    np.testing.assert_array_equal(body.vx_m_s, run.y[:, setup.model.layout.index(CAR_A, VX)])
    np.testing.assert_array_equal(rate.vx_m_s, body.vx_m_s)  # d x / d t is the stored v_x


@pytest.mark.parametrize("step, t_max, t_limit, expected", [
    (5e-4, 0.15, None, (300, 0.15 / 300, 300)),
    (4e-4, 0.1, None, (250, 0.1 / 250, 250)),
    (7e-4, 0.1, 0.2, (143, 0.1 / 143, 286)),
])
def test_step_counts(step, t_max, t_limit, expected):
    n, h, n_limit = step_counts(step, t_max, t_limit)
    assert (n, n_limit) == (expected[0], expected[2])
    assert h == pytest.approx(expected[1], rel=1e-15) and h <= step


def test_tyre_work_dominated_by_struck_car(default_result):
    # The paper: W_FB >> W_FA in a front-to-side collision (the struck car is slid sideways).
    s = default_result.summary
    assert s["W_FB_final_kJ"] > 5 * s["W_FA_final_kJ"]
