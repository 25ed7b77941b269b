"""SYNTHETIC NHTSA test bundles for the fetch, ISO-MME and config tests - NOT real NHTSA data.

One synthetic front-to-side test (configuration ITV, vehicle 1 the impactor, vehicle 2 the
struck car, an ES-2re driver) is described once, channel by channel (:data:`CHANNELS`), and
written in two layouts with the same numbers:

* EV5 ASCII X-Y (reference ``crash-test-data-formats.md`` sect. 1): ``v<test>.EV5`` and
  ``v<test>.NNN``;
* ISO-MME (sect. 3.2): ``<test>/<test>.mme``, ``<test>/Channel/<test>.chn``,
  ``<test>/Channel/<test>.NNN`` (units ``g`` and ``mm``, velocities in m/s).

Test numbers are in the 99xxx range, titles and comments say SYNTHETIC.  Everything is
written below pytest's ``tmp_path``, never into the repository.
"""
from __future__ import annotations

import io
import math
import zipfile
from pathlib import Path

import numpy as np

from sidecrash.crashtest import model

#: Synthetic test numbers (no real test is meant).
TEST_NO = 99146
OTHER_TEST_NO = 99151

#: Sampling: NFP, NLP, DELT [us] -> -10 ms .. 149.9 ms at 10 kHz.
NFP, NLP, DELT_US = -100, 1499, 100
US = 1.0e-6
BULLET, STRUCK, DRIVER = 1, 2, "01"
BULLET_KG, STRUCK_KG, BULLET_KMH = 1368.0, 1400.0, 62.0
TITLE = "SYNTHETIC SIDE IMPACT FIXTURE - NOT NHTSA DATA"
KMH_PER_M_S = 3.6


def time_s() -> np.ndarray:
    """Sample times [s]."""
    return np.arange(NFP, NLP + 1) * DELT_US * US


def _haversine(t, center, width, amplitude):
    phase = np.clip((t - (center - width / 2.0)) / width, 0.0, 1.0)
    return amplitude * np.sin(math.pi * phase) ** 2


def _half_sine(t, start, duration, amplitude):
    inside = (t >= start) & (t <= start + duration)
    return np.where(inside, amplitude * np.sin(math.pi * (t - start) / duration), 0.0)


def channels() -> list[dict]:
    """The synthetic channels: NHTSA fields, the matching ISO code and ISO unit, values."""
    t = time_s()
    head = _haversine(t, 0.040, 0.012, 1.0)
    rib = {k: -_haversine(t, 0.045, 0.030, mm) for k, mm in
           {"UP": 28.0, "MI": 36.0, "LO": 24.0}.items()}
    lateral = _half_sine(t, 0.005, 0.060, 14.0)
    rows = [
        (STRUCK, "AC", DRIVER, "HDCG", "XL", "G'S", "DRIVER HEAD X", "21HEAD0000ERACX0", "g",
         30.0 * head),
        (STRUCK, "AC", DRIVER, "HDCG", "YL", "G'S", "DRIVER HEAD Y", "21HEAD0000ERACY0", "g",
         40.0 * head),
        (STRUCK, "AC", DRIVER, "HDCG", "ZL", "G'S", "DRIVER HEAD Z", "21HEAD0000ERACZ0", "g",
         0.0 * head),
        (STRUCK, "DS", DRIVER, "RBLU", "YL", "MM", "DRIVER RIB UPPER", "21RIBSLEUPERDSY0", "mm",
         rib["UP"]),
        (STRUCK, "DS", DRIVER, "RBLM", "YL", "MM", "DRIVER RIB MIDDLE", "21RIBSLEMIERDSY0", "mm",
         rib["MI"]),
        (STRUCK, "DS", DRIVER, "RBLL", "YL", "MM", "DRIVER RIB LOWER", "21RIBSLELOERDSY0", "mm",
         rib["LO"]),
        (STRUCK, "AC", "NA", "VECG", "YG", "G'S", "STRUCK CG Y", "20VEHCCG0000ACY0", "g",
         lateral),
        (STRUCK, "AC", "NA", "VECG", "XG", "G'S", "STRUCK CG X", "20VEHCCG0000ACX0", "g",
         0.1 * lateral),
        (STRUCK, "AC", "NA", "DSLF", "YG", "G'S", "LEFT FRONT SILL Y", "20SILBLEFR00ACY0", "g",
         1.2 * lateral),
        (BULLET, "AC", "NA", "VECG", "XG", "G'S", "IMPACTOR CG X", "10VEHCCG0000ACX0", "g",
         -lateral),
    ]
    keys = ("VEHNO", "SENTYP", "SENLOC", "SENATT", "AXIS", "YUNITS", "INSCOM", "iso_code",
            "iso_unit", "values")
    return [dict(zip(keys, row), CURNO=k) for k, row in enumerate(rows, start=1)]


def _record(fields: dict, names) -> str:
    return "|".join(str(fields.get(name, "")) for name in names)


def _value_lines(values) -> list[str]:
    return [f"{v:.6f}" for v in values]


def write_ev5(folder: Path, test_no: int = TEST_NO) -> Path:
    """Write the SYNTHETIC test as an EV5 ASCII X-Y folder; returns the ``.EV5`` file."""
    folder.mkdir(parents=True, exist_ok=True)
    curves = channels()
    test = {"VERNO": "V5", "TITLE": TITLE, "TSTOBJ": "SYNTHETIC", "TSTDAT": "01/JAN/2000",
            "TSTCFN": "ITV", "TSTTYP": "OTH", "TEMP": 20, "CLSSPD": BULLET_KMH, "IMPANG": 270,
            "TOTCRV": len(curves), "TSTCOM": "SYNTHETIC"}
    vehicles = [{"VEHNO": BULLET, "VEHTWT": BULLET_KG, "VEHSPD": BULLET_KMH,
                 "VEHCOM": "SYNTHETIC IMPACTOR"},
                {"VEHNO": STRUCK, "VEHTWT": STRUCK_KG, "VEHSPD": 0.0,
                 "VEHCOM": "SYNTHETIC STRUCK CAR"}]
    occupant = {"VEHNO": STRUCK, "OCCLOC": DRIVER, "OCCTYP": "ER", "OCCCOM": "SYNTHETIC"}
    lines = [f"# Source: SYNTHETIC fixture, NOT NHTSA data - Test Number: {test_no}",
             "----- EV5 -----", "----- TEST -----", _record(test, model.TEST_FIELDS),
             "----- VEHICLE -----"]
    lines += [_record(v, model.VEHICLE_FIELDS) for v in vehicles]
    lines += ["----- OCCUPANT -----", _record(occupant, model.OCCUPANT_FIELDS),
              "----- INSTRUMENTATION -----"]
    t = time_s()
    for c in curves:
        lines.append(_record({**c, "XUNITS": "SEC", "PREFIL": 2800, "INIVEL": 0.0, "NFP": NFP,
                              "NLP": NLP, "DELT": DELT_US, "DASTAT": "AM", "CHSTAT": "P"},
                             model.INSTRUMENTATION_FIELDS))
        text = "".join(f"{ti:.6f}\t{v}\n" for ti, v in zip(t, _value_lines(c["values"])))
        (folder / f"v{test_no:05d}.{c['CURNO']:03d}").write_text(text)
    lines.append("----- END -----")
    ev5 = folder / f"v{test_no:05d}.EV5"
    ev5.write_text("\n".join(lines) + "\n")
    return ev5


def _header(pairs) -> str:
    return "".join(f"{name:<28}:{'NOVALUE' if value is None else value}\n"
                   for name, value in pairs)


def write_mme(folder: Path, test_no: int = TEST_NO, *, unit_overrides: dict | None = None,
              scale: dict | None = None) -> Path:
    """Write the SYNTHETIC test as an ISO-MME folder; returns the ``.mme`` file.

    ``unit_overrides`` / ``scale`` (curve -> unit, factor) write a channel in another unit.
    """
    folder.mkdir(parents=True, exist_ok=True)
    stem = f"{test_no:05d}"
    curves = channels()
    mme = folder / f"{stem}.mme"
    mme.write_text(_header([
        ("Data format edition number", "1.6"), ("Laboratory name", "SYNTHETIC LAB"),
        ("Laboratory test ref. number", "SYNTHETIC-01"), ("Customer name", "SYNTHETIC"),
        ("Customer test ref. number", test_no), ("Title", TITLE),
        ("Type of the test", "IMPACTOR INTO VEHICLE"), ("Reference temperature", 20),
        ("Date of the test", "2000-01-01"), ("Comments", "SYNTHETIC fixture, NOT NHTSA data"),
        ("Number of test objects", 2),
        ("Name of test object 1", "SYNTHETIC IMPACTOR"),
        ("Velocity test object 1", f"{BULLET_KMH / KMH_PER_M_S:.10g}"),
        ("Mass test object 1", BULLET_KG),
        ("Name of test object 2", "SYNTHETIC STRUCK CAR"),
        ("Velocity test object 2", 0), ("Mass test object 2", STRUCK_KG),
        ("Driver position object 2", 1), ("Impact side test object 2", "LE"),
    ]))
    channel = folder / "Channel"
    channel.mkdir(exist_ok=True)
    (channel / f"{stem}.chn").write_text(_header(
        [("Data format edition number", "1.6"), ("Number of channels", len(curves))]
        + [(f"Name of channel {c['CURNO']:03d}", f"{c['iso_code']} / {c['INSCOM']}")
           for c in curves]))
    t0 = NFP * DELT_US * US
    for c in curves:
        unit = (unit_overrides or {}).get(c["CURNO"], c["iso_unit"])
        factor = (scale or {}).get(c["CURNO"], 1.0)
        values = _value_lines(c["values"]) if factor == 1.0 else \
            [f"{v:.9g}" for v in np.asarray(c["values"]) * factor]
        header = _header([
            ("Data format edition number", "1.6"), ("Laboratory channel code", None),
            ("Customer channel code", None), ("Channel code", c["iso_code"]),
            ("Name of the channel", c["INSCOM"]), ("Unit", unit),
            ("Reference channel", "implicit"), ("Time of first sample", f"{t0:.6f}"),
            ("Sampling interval", f"{DELT_US * US:.6g}"), ("Number of samples", len(values)),
        ])
        (channel / f"{stem}.{c['CURNO']:03d}").write_text(header + "\n".join(values) + "\n")
    return mme


def zip_folder(folder: Path, prefix: str = "") -> bytes:
    """The files below ``folder`` as zip bytes (names under ``prefix``), sorted, fixed dates."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for path in sorted(p for p in folder.rglob("*") if p.is_file()):
            name = prefix + path.relative_to(folder).as_posix()
            info = zipfile.ZipInfo(name, date_time=(2000, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            archive.writestr(info, path.read_bytes())
    return buffer.getvalue()


def bundle(tmp: Path, fmt: str = "ev5", test_no: int = TEST_NO,
           inner_test_no: int | None = None) -> bytes:
    """Zip bytes of a SYNTHETIC bundle as NHTSA lays it out (EV5 flat, ISO in ``<test>/``).

    ``inner_test_no`` writes another test's files into the bundle (a wrong bundle).
    """
    inner = test_no if inner_test_no is None else inner_test_no
    work = tmp / f"SYNTHETIC_bundle_{fmt}_{test_no}_{inner}"
    if fmt == "ev5":
        write_ev5(work, inner)
        return zip_folder(work)
    if fmt == "iso":
        write_mme(work, inner)
        return zip_folder(work, prefix=f"{inner:05d}/")
    raise ValueError(fmt)


def corrupt(data: bytes) -> bytes:
    """Flip bytes inside the first member's compressed data (the CRC check must catch it)."""
    with zipfile.ZipFile(io.BytesIO(data)) as archive:
        first = archive.infolist()[0]
    start = first.header_offset + 30 + len(first.filename.encode()) + len(first.extra)
    spoiled = bytearray(data)
    for k in range(start + 4, start + 4 + 16):
        spoiled[k] ^= 0x5A
    return bytes(spoiled)
