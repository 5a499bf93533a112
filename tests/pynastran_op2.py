"""Reads an OP2 with pyNastran and prints the grid-point results isoverify reads from it, as
JSON: the eigenvalue table, and every displacement-family result (mode shapes, static, complex,
random PSD / RMS / N0 / cumulative RMS) as arrays over (time or frequency or mode, node,
component).

Usage: python pynastran_op2.py FILE.op2

Element stress, strain and force tables are not read (pyNastran 1.4.1 stops on some of the
random ones in the sample files, and isoverify does not read them).
"""

import contextlib
import json
import sys

import numpy as np
from pyNastran.op2.op2 import read_op2

# The results isoverify reads, as pyNastran names them.
VECTORS = ["eigenvectors", "displacements", "velocities", "accelerations"]
RANDOM = ["psd", "rms", "no", "crm", "ato"]


def dump(kind: str, key, obj) -> dict:
    data = np.asarray(obj.data)
    out = {
        "kind": kind,
        "table": obj.table_name_str if hasattr(obj, "table_name_str") else str(obj.table_name),
        "subcase": int(key[0]) if isinstance(key, tuple) else int(key),
        # A static table has no time (NaN, which JSON cannot hold).
        "x": [float(t) if np.isfinite(t) else None for t in np.asarray(obj._times).ravel()],
        "nodes": [int(n) for n in obj.node_gridtype[:, 0]],
        "types": [int(t) for t in obj.node_gridtype[:, 1]],
        "re": data.real.astype(float).tolist(),
    }
    if np.iscomplexobj(data):
        out["im"] = data.imag.astype(float).tolist()
    return out


def main() -> None:
    wanted = VECTORS + [f"{s}.{k}" for s in RANDOM for k in VECTORS[1:]]
    # pyNastran logs to stdout; keep stdout for the JSON.
    with contextlib.redirect_stdout(sys.stderr):
        model = read_op2(sys.argv[1], debug=None, build_dataframe=False,
                         include_results=wanted)
    results = []
    for kind in VECTORS:
        for key, obj in sorted(getattr(model, kind).items(), key=lambda kv: str(kv[0])):
            results.append(dump(kind, key, obj))
    for statistic in RANDOM:
        holder = getattr(model.op2_results, statistic, None)
        for kind in VECTORS[1:]:
            for key, obj in sorted(getattr(holder, kind, {}).items(), key=lambda kv: str(kv[0])):
                results.append(dump(f"{statistic}.{kind}", key, obj))
    eigenvalues = []
    for table in model.eigenvalues.values():
        if hasattr(table, "cycles"):
            eigenvalues += [
                {"mode": int(m), "eigenvalue": float(e), "cycles": float(c), "mass": float(g)}
                for m, e, c, g in zip(table.mode, table.eigenvalues, table.cycles,
                                      table.generalized_mass)
            ]
    print(json.dumps({"eigenvalues": eigenvalues, "results": results}))


if __name__ == "__main__":
    main()
