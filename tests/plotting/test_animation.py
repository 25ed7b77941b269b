"""sidecrash.plotting.animation: the animation's frames, the GIF and its page, the quick look
(``quick_look(result)``)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from sidecrash.plotting import animation


def test_animation_frames_gif_and_page(default_result, tmp_path):
    ts, summary = default_result.timeseries, default_result.summary
    index = animation.frame_indices(ts, summary, frames=20)
    assert 2 <= index.size <= 20 and (np.diff(index) > 0).all() and index[0] == 0
    anim = animation.animate(default_result.polygons, ts, summary, frames=3)  # each frame is drawn 2-3 times
    path = animation.write_gif(anim, tmp_path / "a.gif", fps=5, dpi=40)
    from PIL import Image

    with Image.open(path) as image:
        assert image.n_frames == 3 and image.size == tuple(round(40 * x) for x in animation.SIZE_ANIMATION)
    page = animation.write_gif_page(path, tmp_path / "a.html", "title", "caption")
    assert "data:image/gif;base64," in page.read_text()


def test_quick_look_is_a_figure_without_a_path_and_the_png_with_one(tmp_path, default_result):
    """quick_look(result) (what SimulationResult.plot() was): a Figure without a path, the PNG with one."""
    import matplotlib.figure

    fig = animation.quick_look(default_result)
    assert isinstance(fig, matplotlib.figure.Figure)
    out = animation.quick_look(default_result, tmp_path / "quick.png", dpi=50)
    assert Path(out).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_quick_look_is_titled_with_the_masses_the_run_used():
    from sidecrash import Scenario
    from sidecrash.params import load_parameter_set

    cars = load_parameter_set("sedan-2001")["vehicles"]
    title = animation.quick_look_title(Scenario.default())
    assert f"m_A = {cars['striking']['mass_kg']:.0f} kg" in title and f"m_B = {cars['struck']['mass_kg']:.0f} kg" in title
    assert "set" not in title.split(";")[1]
    given = animation.quick_look_title(Scenario.default(**{"striking.mass_kg": 2000.0, "striking.speed_kmh": 55.0}))
    assert "m_A = 2000 kg at v_A = 55 km/h" in given


def test_frames_written_once_are_the_pillow_writers_frames(default_result, tmp_path):
    """The GIF of Frames (each frame drawn once) has the frames, pixel for pixel, and the timing
    of matplotlib's Pillow writer saving the same animation (which draws each 2-3 times)."""
    from PIL import Image, ImageChops

    ts, summary = default_result.timeseries, default_result.summary
    slow = animation.write_gif(animation.animate(default_result.polygons, ts, summary, frames=4),
                               tmp_path / "writer.gif", fps=5, dpi=40)
    fast = animation.write_gif(animation.animation_frames(default_result.polygons, ts, summary, frames=4),
                               tmp_path / "frames.gif", fps=5, dpi=40)
    with Image.open(slow) as a, Image.open(fast) as b:
        assert a.n_frames == b.n_frames == 4 and a.size == b.size
        for k in range(4):
            a.seek(k)
            b.seek(k)
            assert a.info.get("duration") == b.info.get("duration") == 200
            assert ImageChops.difference(a.convert("RGB"), b.convert("RGB")).getbbox() is None, k


def test_config_default_frames_are_the_librarys():
    """The workflow's default frame count (the config schema's plots.animation_frames) is the
    library's DEFAULT_FRAMES: one number, stated twice, kept equal."""
    from sidecrash.studyconfig import section_defaults

    assert section_defaults("plots")["animation_frames"] == animation.DEFAULT_FRAMES
