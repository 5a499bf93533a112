"""Reads an analyst's deck with pyNastran (cross-referenced, INCLUDEs followed) and prints the mass
properties of all its mass cards as JSON: mass, CG and the inertia tensor about that CG.

Usage: python pynastran_import.py DECK

pyNastran's mass_properties returns I = [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about the reference point
with the products as the tensor entries (-I21 off the diagonal, as Nastran builds it).
"""

import json
import sys

from pyNastran.bdf.bdf import read_bdf
from pyNastran.bdf.mesh_utils.mass_properties import mass_properties


def main() -> None:
    model = read_bdf(sys.argv[1], xref=True, debug=None)
    mass, cg, _ = mass_properties(model)
    _, _, inertia = mass_properties(model, reference_point=cg)
    ixx, iyy, izz, ixy, ixz, iyz = (float(v) for v in inertia)
    print(json.dumps({
        "mass": float(mass),
        "cg": [float(c) for c in cg],
        "tensor": [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]],
    }))


if __name__ == "__main__":
    main()
