#!/usr/bin/env python3
"""seed_solver.py — write the seed corpus of fuzz_solver (tests/fuzz/corpus_solver/).

Each seed is one case in fuzz_solver.c's byte layout: option bytes (model
index, criterion, tolerance, increments, iteration cap), then the fields,
each a tag byte followed by its bytes (tag 2: 4 bytes mapped into the field's
range, tag 1: an index into the edge table, tag 0: a raw double).  The
corpus is committed; rerun this only when the layout in fuzz_solver.c
changes:  python3 tests/fuzz/seed_solver.py
"""
import math
import os
import struct

LO_HI = {  # field: (lo, hi, logscale), as in fuzz_solver.c
    "ratio": (1e-3, 1.0, True),
    "volume": (1e-15, 1.0, True),
    "angle": (0.0, 90.0, False),
    "frac": (0.0, 1.3, False),
    "length": (1e-12, 1e12, True),
    "tol": (1e-15, 1e-2, True),
}


def mapped(kind, x):
    """Tag 2 and the 4 bytes that fuzz_solver maps back to about x."""
    lo, hi, log = LO_HI[kind]
    t = math.log(x / lo) / math.log(hi / lo) if log else (x - lo) / (hi - lo)
    u = min(max(int(round(t * 4294967296.0)), 0), 4294967295)
    return bytes([2]) + struct.pack("<I", u)


def edge(i):
    """Tag 1: the i-th value of the edge table."""
    return bytes([1, i])


def raw(x):
    """Tag 0: a raw double."""
    return bytes([0]) + struct.pack("<d", x)


def case(model, rupture, ratio, volume, ta, tb, frac, R=35e-6, sigma=0.0728, flip=0,
         tol=0, inc=0, maxit=0, sep=None, step=0.7, n=5, spacing=0, dmin=0.0, dmax=None):
    """One seed: model index (0 toroidal, 1 toroidal-newton, ...; the count
    means NULL), rupture (0 NULL, 1 lian, 2 model, 3 bogus), the fields."""
    b = bytes([model, rupture, 1 if tol else 0])
    if tol:
        b += tol
    b += bytes([inc, maxit])
    b += ratio + volume + ta + tb + frac
    b += bytes([0]) + sep if sep is not None else bytes([1])
    b += R if isinstance(R, bytes) else mapped("length", R)
    b += mapped("length", sigma) + bytes([flip, 1, 1])
    b += mapped("frac", step)
    b += bytes([n - 2, spacing])
    b += mapped("frac", dmin)
    b += bytes([0]) if dmax is None else bytes([1]) + mapped("frac", dmax)
    return b


SEEDS = {
    "toroidal_basic": case(0, 1, mapped("ratio", 0.54), mapped("volume", 2.8e-5),
                           mapped("angle", 10), mapped("angle", 20), mapped("frac", 0.1)),
    "newton_model_rupture": case(1, 2, mapped("ratio", 1.0), mapped("volume", 1e-3),
                                 mapped("angle", 40), mapped("angle", 40),
                                 mapped("frac", 0.9), inc=8, maxit=25, n=6, spacing=2),
    "young_laplace_small": case(2, 1, mapped("ratio", 0.5), mapped("volume", 1e-4),
                                mapped("angle", 30), mapped("angle", 30),
                                mapped("frac", 0.3), maxit=30, flip=1),
    "tiny_volume_touching": case(0, 0, mapped("ratio", 0.5), mapped("volume", 1e-12),
                                 mapped("angle", 30), mapped("angle", 30), edge(0)),
    "unequal_near_90": case(1, 1, mapped("ratio", 0.05), mapped("volume", 0.1),
                            edge(8), mapped("angle", 85), mapped("frac", 1.0)),
    "closed_forms": case(3, 1, mapped("ratio", 0.8), mapped("volume", 1e-2),
                         mapped("angle", 0), mapped("angle", 60), mapped("frac", 0.5),
                         n=4, dmin=0.2, dmax=1.1),
    "raw_nan_inf": case(4, 3, raw(float("nan")), raw(float("inf")), raw(-0.0),
                        raw(90.0), raw(1e308), R=raw(5e-324), tol=mapped("tol", 1e-9)),
}

if __name__ == "__main__":
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus_solver")
    os.makedirs(out, exist_ok=True)
    for name, data in SEEDS.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)
