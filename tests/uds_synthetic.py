"""SYNTHETIC UDS-1992 files written with the byte offsets of the reference ``CrashTestFormats`` (sect. 2),
in little-endian (IEEE), big-endian (SUN) and VAX number formats (test number 99002, NOT NHTSA data).
"""
from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

from ev5_synthetic import BULLET, DRIVER, STRUCK, haversine


UDS_RECORD = 512
UDS_VALUES = 125
UDS_TEST_NO = 99002
UDS_NFP, UDS_NLP, UDS_DEL_S = -10, 289, 1.0e-4  # 300 points: 125 + 125 + 50
UDS_N = UDS_NLP - UDS_NFP + 1
UDS_CLSSPD_KMH, UDS_STRUCK_KG, UDS_BULLET_KG = 50.0, 1400.0, 1368.0
#: Textbook VAX F-floating encodings (bytes in file order): 1.0 = word 0x4080, 0.5 = 0x4000,
#: -2.0 = 0xC100 (sign, excess-128 exponent, 0.1f mantissa).
VAX_KNOWN = {1.0: bytes([0x80, 0x40, 0, 0]), 0.5: bytes([0x00, 0x40, 0, 0]),
             -2.0: bytes([0x00, 0xC1, 0, 0])}


def vax_bytes(values) -> bytes:
    """Encode float32 values as VAX F-floating: IEEE bits + 2 in the exponent, words swapped."""
    ieee = np.asarray(values, dtype="<f4").view("<u4").astype(np.uint64)
    exponent_step = 1 << 23
    vax = np.where(ieee & 0x7FFFFFFF, ieee + 2 * exponent_step, 0).astype("<u4")
    b = vax.view(np.uint8).reshape(-1, 4)
    return b[:, [2, 3, 0, 1]].tobytes()


def _put(record: bytearray, offset: int, kind: str, value, order: str, numform: str):
    if kind == "c":
        text = str(value).encode("latin-1")
        record[offset:offset + len(text)] = text
    elif kind == "i":
        record[offset:offset + 4] = struct.pack(order + "i", int(value))
    elif numform == "VAX":
        record[offset:offset + 4] = vax_bytes([value])
    else:
        record[offset:offset + 4] = struct.pack(order + "f", float(value))


def write_synthetic_uds(path: Path, values, *, numform: str = "IEEE", int_order: str | None = None,
                        curno: int = 1, senatt: str = "RIB - LEFT MIDDLE", axis: str = "YL",
                        ytyp: str = "DISPLACEMENT", yunits: str = "MILLIMETERS",
                        status: str = "AS MEASURED", x_values=None, cmp2: bool = True) -> Path:
    """Write a SYNTHETIC single-channel UDS-1992 file with the reference's byte offsets."""
    order = {"IEEE": "<", "SUN": ">", "VAX": "<"}[numform] if int_order is None else int_order
    float_order = {"IEEE": "<", "SUN": ">", "VAX": "<"}[numform]

    def rec(tag: str) -> bytearray:
        r = bytearray(b" " * UDS_RECORD)
        r[:len(tag)] = tag.encode()
        return r

    def put_i(r, offset, v):
        r[offset:offset + 4] = struct.pack(order + "i", int(v))

    def put_f(r, offset, v):
        _put(r, offset, "f", v, float_order, numform)

    def put_c(r, offset, v):
        _put(r, offset, "c", v, order, numform)

    header = rec("UDS-1992")
    put_i(header, 12, 1)
    put_c(header, 16, "X-Y" if x_values is not None else "Y")
    put_c(header, 26, numform)
    put_c(header, 31, "MET")
    put_c(header, 34, "SYNTHETIC")
    put_i(header, 49, UDS_TEST_NO)
    put_c(header, 65, "SYNTHETIC UDS FIXTURE - NOT REAL NHTSA DATA")
    put_c(header, 170, "ITV")
    put_i(header, 173, 270)
    put_f(header, 177, UDS_CLSSPD_KMH)
    put_i(header, 181, STRUCK)
    put_c(header, 217, "SYNTHETIC")
    put_i(header, 257, 2000)
    put_f(header, 290, UDS_STRUCK_KG)
    put_f(header, 294, 0.0)
    put_c(header, 298, "ES2RE")
    records = [header]
    if cmp2:
        second = rec("CMP-2 HDR")
        put_i(second, 12, BULLET)
        put_c(second, 48, "SYNTHETIC MDB")
        put_f(second, 121, UDS_BULLET_KG)
        put_f(second, 125, UDS_CLSSPD_KMH)
        records.append(second)
    curve = rec("CURVE HDR")
    put_i(curve, 12, 1)
    put_c(curve, 16, "X-Y" if x_values is not None else "Y")
    put_i(curve, 26, curno)
    put_c(curve, 30, f"SYN{curno:03d}")
    put_c(curve, 42, senatt)
    put_c(curve, 72, DRIVER)
    put_c(curve, 86, axis)
    put_c(curve, 88, ytyp)
    put_c(curve, 108, yunits)
    put_c(curve, 128, "TIME")
    put_c(curve, 148, "SECONDS")
    put_c(curve, 168, status)
    put_c(curve, 208, f"SYNTHETIC CURVE {curno}")
    put_i(curve, 278, UDS_NFP)
    put_i(curve, 282, UDS_NLP)
    put_f(curve, 286, UDS_DEL_S)
    put_f(curve, 294, 2800.0)
    records.append(curve)
    blocks = [("Y DATA", values)] + ([("X DATA", x_values)] if x_values is not None else [])
    for tag, data in blocks:
        data = np.asarray(data, dtype=np.float32)
        for start in range(0, data.size, UDS_VALUES):
            chunk = np.zeros(UDS_VALUES, dtype=np.float32)
            part = data[start:start + UDS_VALUES]
            chunk[:part.size] = part
            r = rec(tag)
            if numform == "VAX":
                r[12:] = vax_bytes(chunk)
            else:
                r[12:] = chunk.astype(float_order + "f4").tobytes()
            records.append(r)
    path.write_bytes(b"".join(bytes(r) for r in records))
    return path


def uds_time() -> np.ndarray:
    return np.arange(UDS_NFP, UDS_NLP + 1) * UDS_DEL_S


def uds_rib(mm: float) -> np.ndarray:
    return (-haversine(uds_time(), 0.012, 0.020, mm)).astype(np.float32)


