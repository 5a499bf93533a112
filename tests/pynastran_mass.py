"""Reads a generated MSC/NX deck with pyNastran (cross-referenced) and prints its mass properties
as JSON: the body's CONM2 (mass id 1) about its own CG, the total mass of every mass card, and
each PBUSH's K, B and GE.

Usage: python pynastran_mass.py DECK

pyNastran returns I = [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] with the products as the inertia-tensor
entries (its CONM2.Inertia() puts -I21, -I31, -I32 off the diagonal, as Nastran does), so the
tensor printed here is the one Nastran builds from the deck.
"""

import json
import sys

from pyNastran.bdf.bdf import read_bdf
from pyNastran.bdf.mesh_utils.mass_properties import mass_properties


def main() -> None:
    model = read_bdf(sys.argv[1], xref=True, debug=None)
    mass, cg, inertia = mass_properties(model, mass_ids=[1])
    total, _, _ = mass_properties(model)
    ixx, iyy, izz, ixy, ixz, iyz = (float(v) for v in inertia)
    print(json.dumps({
        "mass": float(mass),
        "cg": [float(c) for c in cg],
        "tensor": [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]],
        "total_mass": float(total),
        "cards": sorted(model.card_count),
        "pbush": {
            str(pid): {"k": list(p.Ki), "b": list(p.Bi), "ge": list(p.GEi)}
            for pid, p in sorted(model.properties.items())
            if p.type == "PBUSH"
        },
    }))


if __name__ == "__main__":
    main()
