"""Reader of NHTSA UDS-1992 binary files (reference ``CrashTestFormats`` sect. 2; NHTSA-Tools
``uds_str1.fi`` / ``uds_read.for``, key ``NHTSA-Tools`` in ``docs/references.md`` [S1]).

Fixed 512-byte records, each starting with a 12-character tag: the file header
(``UDS-1992``), an optional ``CMP-2 HDR``, a ``CURVE HDR`` and ``Y DATA`` (and, for X-Y
channels, ``X DATA``) records of 125 4-byte reals.  ``NUMFORM`` ``IEEE`` = little-endian,
``SUN`` = big-endian IEEE, ``VAX`` = VAX F-floating with little-endian integers (converted
here with the byte rule of NHTSA-Tools ``src/lib/fp_conv.for``).  Only metric (``MET``)
files with one channel per file are read (the NHTSA reader also reads one channel per file).

Parse and read are split: :func:`parse_headers` checks the header records of one file;
:func:`read_uds` maps the headers of one or more files of a test onto the NHTSA tables
(:mod:`sidecrash.crashtest.model`) and reads the data records on demand.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np
import pandas as pd

from ..errors import InputError
from .model import (OCCUPANT_FIELDS, S_PER_US, TABLE_BY_SECTION, TEST_FIELDS, VEHICLE_FIELDS, CrashTest,
                    canonical_attachment, frame, norm_text, status_code)

__all__ = ["parse_headers", "read_uds", "is_uds_file", "UDS_SUFFIX", "UDS_FILEVER", "UDS_HEADER_LAYOUT",
           "UDS_CMP2_LAYOUT", "UDS_CURVE_LAYOUT"]

#: Suffix of a UDS-1992 file (any case); a file of another name is one if it starts with the tag.
UDS_SUFFIX = ".uds"

#: SENTYP by UDS YTYP: UDS curve headers have no SENTYP, so it is derived from YTYP (inferred).
SENTYP_BY_YTYP = MappingProxyType({
    "ACCELERATION": "AC", "DISPLACEMENT": "DS", "FORCE": "LC", "MOMENT": "LC",
    "ANGULAR VELOCITY": "AV",
})

#: Record length [bytes].
UDS_RECORD_BYTES = 512
#: Record tag length [bytes].
UDS_TAG_BYTES = 12
#: 4-byte values per data record [-]: (512 - 12) / 4.
UDS_VALUES_PER_RECORD = 125
#: Bytes per integer / real [bytes].
UDS_WORD_BYTES = 4
#: File-version tag of the header record.
UDS_FILEVER = "UDS-1992"
UDS_TAG_CMP2 = "CMP-2 HDR"
UDS_TAG_CURVE = "CURVE HDR"
UDS_TAG_Y = "Y DATA"
UDS_TAG_X = "X DATA"
#: Byte order of integers (and IEEE reals) per NUMFORM [S1 uds_read.for].
UDS_BYTE_ORDER = MappingProxyType({"IEEE": "little", "SUN": "big", "VAX": "little"})
#: Channel formats read here.
UDS_CHANNEL_FORMATS = ("Y", "X-Y")
#: Dimensional systems read here (MET: G'S, NEWTONS, MILLIMETERS, KILOMETERS/HOUR, KILOGRAMS).
UDS_DIMSYS = ("MET",)
#: Accepted spellings of the time unit (XUNITS); blank is taken as seconds.
UDS_SECOND_UNITS = frozenset({"", "SECONDS", "SECOND", "SEC", "S"})
#: Header records before the data: file header, optional CMP-2 HDR, CURVE HDR.
_UDS_MAX_HEADER_RECORDS = 3
#: VAX F-floating: the high 7 exponent bits in the second byte (below the sign bit).
_VAX_EXPONENT_HIGH_MASK = 0x7F
#: Plausibility limits used to detect a wrong byte order.
UDS_MAX_PLAUSIBLE_NCHAN = 1000
UDS_MAX_PLAUSIBLE_INDEX = 100_000_000

_C, _I, _F = "c", "i", "f"

_UDS_HEADER = (
    ("FILEVER", _C, 12), ("NCHAN", _I, 4), ("FILEFORM", _C, 10), ("NUMFORM", _C, 5),
    ("DIMSYS", _C, 3), ("TSTSRC", _C, 15), ("TSTNO", _I, 4), ("TSTNAM", _C, 12),
    ("TITLE", _C, 70), ("TSTPRF", _C, 25), ("TSTREF", _C, 10), ("TSTCFN", _C, 3),
    ("IMPANG", _I, 4), ("CLSSPD", _F, 4), ("CMPNO", _I, 4), ("CMPTYP", _C, 2),
    ("CMPDSC", _C, 30), ("MAKE", _C, 15), ("MODEL", _C, 25), ("YEAR", _I, 4), ("BODY", _C, 25),
    ("ENGINE", _C, 4), ("CMPWGT", _F, 4), ("CMPSPD", _F, 4), ("OCCTYP", _C, 6),
    ("OCCAGE", _I, 4), ("OCCSEX", _C, 1), ("OCCWT", _F, 4), ("DUMSIZ", _C, 2),
    ("RESTR1", _C, 20), ("RESTR2", _C, 20), ("HIC", _F, 4), ("T1", _F, 4), ("T2", _F, 4),
    ("HICDTUP", _F, 4), ("CLIP3M", _F, 4), ("CSI", _F, 4), ("AIS", _C, 1),
    ("HDR_RESV", _C, 132),
)
_UDS_CMP2 = (
    ("TAG", _C, 12), ("CMPNO2", _I, 4), ("CMPTYP2", _C, 2), ("CMPDSC2", _C, 30),
    ("MAKE2", _C, 15), ("MODEL2", _C, 25), ("YEAR2", _I, 4), ("BODY2", _C, 25),
    ("ENGINE2", _C, 4), ("CMPWGT2", _F, 4), ("CMPSPD2", _F, 4), ("OCCTYP2", _C, 6),
    ("OCCAGE2", _I, 4), ("OCCSEX2", _C, 1), ("OCCWT2", _F, 4), ("DUMSIZ2", _C, 2),
    ("RESTR12", _C, 20), ("RESTR22", _C, 20), ("CMP2_RESV", _C, 326),
)
_UDS_CURVE = (
    ("TAG", _C, 12), ("ICHAN", _I, 4), ("CHANFORM", _C, 10), ("CURNO", _I, 4),
    ("CURNAM", _C, 12), ("SENATT", _C, 30), ("SENLOC", _C, 2), ("SENNUM", _I, 4),
    ("BANDNO", _I, 4), ("GAGNO", _I, 4), ("AXIS", _C, 2), ("YTYP", _C, 20), ("YUNITS", _C, 20),
    ("XTYP", _C, 20), ("XUNITS", _C, 20), ("STATUS", _C, 20), ("CURTYP", _C, 20),
    ("CURDSC", _C, 70), ("NFP", _I, 4), ("NLP", _I, 4), ("DEL", _F, 4), ("INIVEL", _F, 4),
    ("PREF", _F, 4), ("FCUT", _F, 4), ("FCOR", _F, 4), ("FSTP", _F, 4), ("SCLFAC", _F, 4),
    ("ID1", _I, 4), ("ID2", _I, 4), ("ID3", _I, 4), ("ID4", _I, 4), ("ID5", _I, 4),
    ("RD1", _F, 4), ("RD2", _F, 4), ("RD3", _F, 4), ("RD4", _F, 4), ("RD5", _F, 4),
    ("CD1", _C, 20), ("CD2", _C, 70), ("CURV_RESV", _C, 68),
)


def _layout(fields: tuple[tuple[str, str, int], ...]) -> Mapping[str, tuple[int, str, int]]:
    """Byte offset, kind and size of each field of a packed 512-byte record."""
    offsets = {}
    offset = 0
    for name, kind, size in fields:
        offsets[name] = (offset, kind, size)
        offset += size
    if offset != UDS_RECORD_BYTES:  # pragma: no cover - layout tables are constants
        raise RuntimeError(f"UDS record layout sums to {offset} bytes, not 512")
    return MappingProxyType(offsets)


#: Field offsets of the three header records: name -> (byte offset, kind, size).
UDS_HEADER_LAYOUT = _layout(_UDS_HEADER)
UDS_CMP2_LAYOUT = _layout(_UDS_CMP2)
UDS_CURVE_LAYOUT = _layout(_UDS_CURVE)


def _vax_f_to_float(raw: bytes) -> np.ndarray:
    """Convert VAX F-floating values (4 bytes each) to float64.

    Rule of NHTSA-Tools ``fp_conv.for`` (VAX -> IEEE): with bytes b0..b3 in file order, the
    IEEE little-endian bytes are ``(b2, b3, b0, b1 - 1)`` (swap the 16-bit words and lower
    the exponent by 2: VAX has bias 128 and a 0.1f mantissa); VAX exponents 0 and 1 (the
    high 7 exponent bits, in b1, are zero) map to 0.
    """
    b = np.frombuffer(raw, dtype=np.uint8).reshape(-1, UDS_WORD_BYTES)
    exponent_high = b[:, 1] & _VAX_EXPONENT_HIGH_MASK
    ieee = np.empty_like(b)
    ieee[:, 0] = b[:, 2]
    ieee[:, 1] = b[:, 3]
    ieee[:, 2] = b[:, 0]
    ieee[:, 3] = b[:, 1] - 1
    ieee[exponent_high == 0] = 0
    return ieee.reshape(-1).view("<f4").astype(float)


def _uds_reals(raw: bytes, numform: str) -> np.ndarray:
    """Decode 4-byte reals in the file's number format."""
    if numform == "VAX":
        return _vax_f_to_float(raw)
    dtype = "<f4" if UDS_BYTE_ORDER[numform] == "little" else ">f4"
    return np.frombuffer(raw, dtype=dtype).astype(float)


def _uds_int(raw: bytes, numform: str, swapped: bool = False) -> int:
    order = UDS_BYTE_ORDER[numform]
    if swapped:
        order = "big" if order == "little" else "little"
    return int.from_bytes(raw, order, signed=True)


def _decode_record(record: bytes, layout: Mapping[str, tuple[int, str, int]],
                   numform: str) -> dict[str, Any]:
    """Decode every field of a header record."""
    out: dict[str, Any] = {}
    for name, (offset, kind, size) in layout.items():
        raw = record[offset:offset + size]
        if kind == _C:
            out[name] = raw.decode("latin-1").rstrip(" \x00")
        elif kind == _I:
            out[name] = _uds_int(raw, numform)
        else:
            out[name] = float(_uds_reals(raw, numform)[0])
    return out


def _tag(record: bytes) -> str:
    return record[:UDS_TAG_BYTES].decode("latin-1").rstrip(" \x00")


def _record_where(path: Path, index: int, field_name: str | None = None,
                  layout: Mapping[str, tuple[int, str, int]] | None = None) -> str:
    """``file: record i (byte offset b): FIELD`` for error messages."""
    offset = index * UDS_RECORD_BYTES
    if field_name is not None and layout is not None:
        offset += layout[field_name][0]
    where = f"{path}: record {index} (byte {offset})"
    return f"{where}: {field_name}" if field_name else where


def _expect(path: Path, index: int, layout: Mapping[str, tuple[int, str, int]] | None, name: str, value: Any,
            accepted: Any, allowed: str, normalised: Any = None) -> None:
    """The one check of a coded field: ``value`` (or its ``normalised`` spelling) must be in
    ``accepted``, else one InputError naming the record, its byte offset and the field."""
    if (value if normalised is None else normalised) not in accepted:
        raise InputError(_record_where(path, index, name, layout), value, allowed)


def _plausible_index_pair(nfp: int, nlp: int) -> bool:
    return (abs(nfp) <= UDS_MAX_PLAUSIBLE_INDEX and abs(nlp) <= UDS_MAX_PLAUSIBLE_INDEX
            and nfp <= nlp)


@dataclass(frozen=True)
class _UdsCurve:
    """Everything needed to read the data records of one UDS file later."""

    path: Path
    numform: str
    chanform: str
    first_data_record: int
    n_data_records: int
    nfp: int
    nlp: int
    del_s: float


def parse_headers(path: Path) -> tuple[dict, dict | None, dict, _UdsCurve]:
    """Read and check the header records of one UDS-1992 file."""
    try:
        size = path.stat().st_size
        with path.open("rb") as handle:
            head = handle.read(_UDS_MAX_HEADER_RECORDS * UDS_RECORD_BYTES)
    except OSError as exc:
        raise InputError(str(path), type(exc).__name__, "a readable UDS-1992 file") from None
    if size % UDS_RECORD_BYTES != 0 or size == 0:
        raise InputError(f"{path}: file size", f"{size} bytes",
                         f"a non-zero multiple of {UDS_RECORD_BYTES} bytes (fixed records)")
    n_records = size // UDS_RECORD_BYTES
    header_raw = head[:UDS_RECORD_BYTES]
    _expect(path, 0, UDS_HEADER_LAYOUT, "FILEVER", _tag(header_raw), (UDS_FILEVER,), f"{UDS_FILEVER!r}")
    numform_raw = header_raw[slice(*_span(UDS_HEADER_LAYOUT, "NUMFORM"))]
    numform = numform_raw.decode("latin-1").strip(" \x00").upper()
    _expect(path, 0, UDS_HEADER_LAYOUT, "NUMFORM", numform, UDS_BYTE_ORDER, "one of: " + ", ".join(UDS_BYTE_ORDER))
    nchan_raw = header_raw[slice(*_span(UDS_HEADER_LAYOUT, "NCHAN"))]
    nchan = _uds_int(nchan_raw, numform)
    swapped = _uds_int(nchan_raw, numform, swapped=True)
    if 1 <= nchan <= UDS_MAX_PLAUSIBLE_NCHAN:
        allowed = "1 (one channel per file, as NHTSA's reader supports)"
    elif 1 <= swapped <= UDS_MAX_PLAUSIBLE_NCHAN:
        allowed = (f"1..{UDS_MAX_PLAUSIBLE_NCHAN} in the byte order of NUMFORM {numform!r} "
                   f"({UDS_BYTE_ORDER[numform]}-endian); the other byte order gives {swapped}: "
                   "the byte order does not match NUMFORM")
    else:
        allowed = f"1..{UDS_MAX_PLAUSIBLE_NCHAN} (corrupt header)"
    _expect(path, 0, UDS_HEADER_LAYOUT, "NCHAN", nchan, (1,), allowed)
    header = _decode_record(header_raw, UDS_HEADER_LAYOUT, numform)
    header["NUMFORM"] = numform
    _expect(path, 0, UDS_HEADER_LAYOUT, "DIMSYS", header["DIMSYS"], UDS_DIMSYS,
            "one of: " + ", ".join(UDS_DIMSYS) + " (metric NHTSA files)", header["DIMSYS"].strip().upper())
    index = 1
    cmp2 = None
    if n_records > index and _tag(head[index * UDS_RECORD_BYTES:]) == UDS_TAG_CMP2:
        cmp2 = _decode_record(head[index * UDS_RECORD_BYTES:(index + 1) * UDS_RECORD_BYTES],
                              UDS_CMP2_LAYOUT, numform)
        index += 1
    if n_records <= index:
        raise InputError(_record_where(path, index), "end of file",
                         f"a {UDS_TAG_CURVE!r} record (file has {n_records} records)")
    curve_raw = head[index * UDS_RECORD_BYTES:(index + 1) * UDS_RECORD_BYTES]
    _expect(path, index, UDS_CURVE_LAYOUT, "TAG", _tag(curve_raw), (UDS_TAG_CURVE,),
            f"{UDS_TAG_CURVE!r}" + ("" if cmp2 else f" or {UDS_TAG_CMP2!r}"))
    curve = _decode_record(curve_raw, UDS_CURVE_LAYOUT, numform)
    nfp, nlp = curve["NFP"], curve["NLP"]
    chanform = curve["CHANFORM"].strip().upper()
    _expect(path, index, UDS_CURVE_LAYOUT, "CHANFORM", chanform, UDS_CHANNEL_FORMATS,
            "one of: " + ", ".join(UDS_CHANNEL_FORMATS))
    _expect(path, index, UDS_CURVE_LAYOUT, "XUNITS", curve["XUNITS"], UDS_SECOND_UNITS, "SECONDS (time in seconds)",
            norm_text(curve["XUNITS"]))
    swap_nfp = _uds_int(curve_raw[slice(*_span(UDS_CURVE_LAYOUT, "NFP"))], numform, True)
    swap_nlp = _uds_int(curve_raw[slice(*_span(UDS_CURVE_LAYOUT, "NLP"))], numform, True)
    hint = (f"; the other byte order gives NFP={swap_nfp}, NLP={swap_nlp}: the byte order does not match NUMFORM"
            if _plausible_index_pair(swap_nfp, swap_nlp) else "")
    rules = ((_plausible_index_pair(nfp, nlp), "NFP", f"NFP={nfp}, NLP={nlp}",
              f"NFP <= NLP with |NFP|, |NLP| <= {UDS_MAX_PLAUSIBLE_INDEX} in the byte order of "
              f"NUMFORM {numform!r}{hint}"),
             (chanform != "Y" or (math.isfinite(curve["DEL"]) and curve["DEL"] > 0.0), "DEL", curve["DEL"],
              "a sample interval > 0 [s]"))
    for ok, name, value, allowed in rules:  # the numeric rules of the curve record
        if not ok:
            raise InputError(_record_where(path, index, name, UDS_CURVE_LAYOUT), value, allowed)
    per_block = (nlp - nfp) // UDS_VALUES_PER_RECORD + 1
    n_blocks = 1 if chanform == "Y" else 2
    needed = index + 1 + n_blocks * per_block
    if n_records < needed:
        raise InputError(_record_where(path, n_records), "end of file",
                         f"{needed} records of {UDS_RECORD_BYTES} bytes for NLP - NFP + 1 = "
                         f"{nlp - nfp + 1} points ({per_block} data record(s) per "
                         f"{'Y' if n_blocks == 1 else 'Y and X'} block); file has "
                         f"{n_records} (truncated)")
    info = _UdsCurve(path=path, numform=numform, chanform=chanform,
                     first_data_record=index + 1, n_data_records=per_block, nfp=nfp, nlp=nlp,
                     del_s=curve["DEL"])
    return header, cmp2, curve, info


def _span(layout: Mapping[str, tuple[int, str, int]], name: str) -> tuple[int, int]:
    offset, _, size = layout[name]
    return offset, offset + size


def _read_uds_data(info: _UdsCurve) -> tuple[np.ndarray, np.ndarray]:
    """Read the data records of one UDS file (Y, or Y and X in either order)."""
    with info.path.open("rb") as handle:
        handle.seek(info.first_data_record * UDS_RECORD_BYTES)
        n_blocks = 1 if info.chanform == "Y" else 2
        raw = handle.read(n_blocks * info.n_data_records * UDS_RECORD_BYTES)
    n_points = info.nlp - info.nfp + 1
    blocks: dict[str, np.ndarray] = {}
    for block in range(n_blocks):
        values = []
        block_tag = None
        for k in range(info.n_data_records):
            index_in_file = info.first_data_record + block * info.n_data_records + k
            start = (block * info.n_data_records + k) * UDS_RECORD_BYTES
            record = raw[start:start + UDS_RECORD_BYTES]
            tag = _tag(record)
            allowed_tags = (UDS_TAG_Y,) if info.chanform == "Y" else (UDS_TAG_Y, UDS_TAG_X)
            if block_tag is None:
                _expect(info.path, index_in_file, None, "TAG", tag, [t for t in allowed_tags if t not in blocks],
                        " or ".join(repr(t) for t in allowed_tags if t not in blocks))
                block_tag = tag
            _expect(info.path, index_in_file, None, "TAG", tag, (block_tag,),
                    f"{block_tag!r} (record {k + 1} of {info.n_data_records})")
            values.append(_uds_reals(record[UDS_TAG_BYTES:], info.numform))
        data = np.concatenate(values)[:n_points]
        bad = np.flatnonzero(~np.isfinite(data))
        if bad.size:
            k = int(bad[0])
            record_index = (info.first_data_record + block * info.n_data_records
                            + k // UDS_VALUES_PER_RECORD)
            byte = (record_index * UDS_RECORD_BYTES + UDS_TAG_BYTES
                    + (k % UDS_VALUES_PER_RECORD) * UDS_WORD_BYTES)
            raise InputError(f"{info.path}: record {record_index} (byte {byte}): "
                             f"{block_tag} value {k}", float(data[k]), "a finite number")
        blocks[block_tag] = data
    if info.chanform == "Y":
        t_s = np.arange(info.nfp, info.nlp + 1) * info.del_s
    else:
        t_s = blocks[UDS_TAG_X]
    return t_s, blocks[UDS_TAG_Y]


def _uds_tables(path: Path, header: dict, cmp2: dict | None, curve: dict) -> tuple[dict, dict,
                                                                                   list[dict],
                                                                                   dict]:
    """Map one UDS file's headers onto the EV5 table columns."""
    test_row: dict[str, Any] = {name: "" for name in TEST_FIELDS}
    test_row.update({name: math.nan for name in ("TEMP", "OFFSET", "IMPPNT")})
    test_row.update(TITLE=header["TITLE"], TSTPRF=header["TSTPRF"], TSTREF=header["TSTREF"],
                    TSTCFN=header["TSTCFN"].strip().upper(), CLSSPD=header["CLSSPD"],
                    IMPANG=float(header["IMPANG"]), TOTCRV=pd.NA)
    vehicles = [_uds_vehicle(header["CMPNO"], header["MAKE"], header["MODEL"], header["YEAR"],
                             header["BODY"], header["ENGINE"], header["CMPWGT"],
                             header["CMPSPD"], header["CMPDSC"])]
    if cmp2 is not None and cmp2["CMPNO2"]:
        vehicles.append(_uds_vehicle(cmp2["CMPNO2"], cmp2["MAKE2"], cmp2["MODEL2"],
                                     cmp2["YEAR2"], cmp2["BODY2"], cmp2["ENGINE2"],
                                     cmp2["CMPWGT2"], cmp2["CMPSPD2"], cmp2["CMPDSC2"]))
    location = curve["SENLOC"].strip().upper()
    occupants = []
    if header["OCCTYP"].strip():
        occupants.append(_uds_occupant(header, location))
    ytyp = norm_text(curve["YTYP"])
    instrument = {
        "VEHNO": header["CMPNO"], "CURNO": curve["CURNO"],
        "SENTYP": SENTYP_BY_YTYP.get(ytyp, ""), "SENLOC": location,
        "SENATT": canonical_attachment(curve["SENATT"]), "AXIS": curve["AXIS"].strip().upper(),
        "XUNITS": curve["XUNITS"], "YUNITS": curve["YUNITS"], "PREFIL": curve["PREF"],
        "INSMAN": "", "CALDAT": "", "INSRAT": math.nan, "CHLMAX": math.nan,
        "INIVEL": curve["INIVEL"], "NFP": curve["NFP"], "NLP": curve["NLP"],
        "DELT": curve["DEL"] / S_PER_US, "DASTAT": status_code(curve["STATUS"]),
        "CHSTAT": "", "INSCOM": curve["CURDSC"] or curve["CURNAM"],
    }
    return test_row, {v["VEHNO"]: v for v in vehicles}, occupants, instrument


def _uds_vehicle(number, make, model, year, body, engine, weight, speed, desc) -> dict:
    row: dict[str, Any] = {name: "" for name in VEHICLE_FIELDS}
    table = TABLE_BY_SECTION["VEHICLE"]
    row.update({name: math.nan for name in table.real})
    row.update(VEHNO=int(number), MAKE=make, MODEL=model, YEAR=int(year) if year else pd.NA,
               BODY=body, ENGINE=engine, VEHTWT=weight, VEHSPD=speed, VEHCOM=desc)
    return row


def _uds_occupant(header: dict, location: str) -> dict:
    row: dict[str, Any] = {name: "" for name in OCCUPANT_FIELDS}
    table = TABLE_BY_SECTION["OCCUPANT"]
    row.update({name: math.nan for name in table.real})
    row.update(VEHNO=int(header["CMPNO"]), OCCLOC=location if location != "NA" else "",
               OCCTYP=header["OCCTYP"].strip(), OCCAGE=float(header["OCCAGE"]),
               OCCSEX=header["OCCSEX"], OCCWT=header["OCCWT"], DUMSIZ=header["DUMSIZ"],
               HIC=header["HIC"], T1=header["T1"], T2=header["T2"], CLIP3M=header["CLIP3M"],
               CSI=header["CSI"])
    return row


def read_uds(paths: list[Path], source: Path) -> CrashTest:
    """Read one or more single-channel UDS-1992 files of one test as one test (``source``: the
    file or folder named by the caller)."""
    test_row = None
    test_no = None
    vehicles: dict[int, dict] = {}
    occupants: dict[tuple, dict] = {}
    instrumentation: list[dict] = []
    infos: dict[int, _UdsCurve] = {}
    files: dict[int, Path] = {}
    for path in paths:
        header, cmp2, curve, info = parse_headers(path)
        row_test, row_vehicles, row_occupants, row_instr = _uds_tables(path, header, cmp2, curve)
        if test_no is None:
            test_no, test_row = header["TSTNO"], row_test
        number = row_instr["CURNO"]
        rules = ((header["TSTNO"] == test_no, 0, "TSTNO", UDS_HEADER_LAYOUT, header["TSTNO"],
                  f"the test number of the other files ({test_no})"),
                 (number not in infos, info.first_data_record - 1, "CURNO", UDS_CURVE_LAYOUT, number,
                  f"a curve number not used by {files.get(number)}"))
        for ok, index, name, layout, value, allowed in rules:  # one file against the others
            if not ok:
                raise InputError(_record_where(path, index, name, layout), value, allowed)
        for vehno, vehicle in row_vehicles.items():
            vehicles.setdefault(vehno, vehicle)
        for occ in row_occupants:
            occupants.setdefault((occ["VEHNO"], occ["OCCLOC"], occ["OCCTYP"]), occ)
        infos[number] = info
        files[number] = path
        instrumentation.append(row_instr)
    test_row["TOTCRV"] = len(instrumentation)
    tables = {
        "test": frame(TABLE_BY_SECTION["TEST"], [test_row]),
        "vehicles": frame(TABLE_BY_SECTION["VEHICLE"], sorted(vehicles.values(),
                                                                 key=lambda v: v["VEHNO"])),
        "barrier": frame(TABLE_BY_SECTION["BARRIER"], []),
        "occupants": frame(TABLE_BY_SECTION["OCCUPANT"], list(occupants.values())),
        "restraints": frame(TABLE_BY_SECTION["RESTRAINT"], []),
        "instrumentation": frame(TABLE_BY_SECTION["INSTRUMENTATION"],
                                  sorted(instrumentation, key=lambda r: r["CURNO"])),
    }

    def reader(row: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
        return _read_uds_data(infos[int(row["CURNO"])])

    return CrashTest(test_no=test_no, source=str(source), fmt=UDS_FILEVER, tables=tables,
                     signal_files=files, expected_files={n: str(p) for n, p in files.items()},
                     reader=reader)


def is_uds_file(path: Path) -> bool:
    """Whether ``path`` is a UDS-1992 file: its suffix, else its first record's tag."""
    if path.suffix.lower() == UDS_SUFFIX:
        return True
    try:
        with path.open("rb") as handle:
            return _tag(handle.read(UDS_TAG_BYTES)) == UDS_FILEVER
    except OSError:
        return False
