"""Minimal readers of OpenFOAM files for swimFoam's case tests; the
postProcessing files through swimFoam's Python package."""
import re

import numpy as np

import swimfoam


def read_vector_list(path):
    """The vectors of a pointField/vectorField file (ASCII or binary)."""
    raw = open(path, "rb").read()
    header_end = raw.index(b"}", raw.index(b"FoamFile")) + 1
    binary = b"binary" in raw[:header_end]
    start = re.compile(rb"\n(\d+)\s*\n?\(").search(raw, header_end)
    n = int(start.group(1))
    if binary:
        data = np.frombuffer(raw, dtype="<f8", count=3*n, offset=start.end())
        return data.reshape(n, 3).copy()
    body = raw[start.end() - 1:].decode()
    values = re.findall(r"\(([^()]*)\)", body)
    data = np.array([[float(v) for v in s.split()] for s in values[:n]])
    assert data.shape == (n, 3), f"{path}: expected {n} vectors"
    return data


def read_force_dat(path):
    """Rows of a v1912 forces function-object force.dat (or moment.dat):
    time, total, pressure, viscous, by the columns of its header."""
    return np.column_stack(list(swimfoam.read_table(path).values()))
