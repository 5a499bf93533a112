"""Synthesise a "measured" shaker run from the harness's own PSD CSV (`isoverify random --psd-csv`)
and write it as UFF 58 with pyuff, the way a vibration controller would export it.

usage: synth_shaker.py PSD_CSV OUT.uff SEED NOISE_DB FLOOR_G2HZ

The model's excitation must be flat 0.01 g^2/Hz along z (the paper's Table 8 input), so the
response to the measured input is the CSV's PSD scaled by control/0.01. Records:
  1  the control PSD: 0.01 g^2/Hz with NOISE_DB (1 sigma, dB) of scatter per line
  2  CG z acceleration PSD: the response to that control, times NOISE_DB of measurement scatter,
     plus a flat FLOOR_G2HZ instrument floor
  3  CG z transmissibility |T| = sqrt(record 2 / record 1), what a controller computes, written
     as an FRF (function type 4: pyuff writes no type 5)
"""
import csv
import sys

import numpy as np
import pyuff

G_MM_S2 = 9806.65

path, out, seed, noise_db, floor = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
with open(path) as f:
    rows = list(csv.reader(f))
header = rows[0]
data = np.array([[float(v) for v in r] for r in rows[1:]])
column = header.index("cg/acceleration/T3 [(mm/s^2)^2/Hz]")
freq = data[:, 0]
response_per_input = data[:, column] / G_MM_S2**2 / 0.01  # |H|^2
rng = np.random.default_rng(seed)
scatter = lambda: 10 ** (rng.normal(0.0, noise_db, freq.size) / 10)
control = 0.01 * scatter()
response = response_per_input * control * scatter() + floor
transmissibility = np.sqrt(response / control)

def record(name, func_type, node, direction, unit, values):
    return {
        "type": 58, "binary": 0, "func_type": func_type, "id1": name, "id2": "synthetic shaker run",
        "id3": "NONE", "id4": "z", "id5": "NONE", "rsp_node": node, "rsp_dir": direction,
        "ref_node": 1, "ref_dir": 3, "rsp_ent_name": "box", "ref_ent_name": "table",
        "abscissa_spacing": 1, "abscissa_spec_data_type": 18, "abscissa_axis_units_lab": "Hz",
        "ordinate_spec_data_type": 12, "ordinate_axis_units_lab": unit, "data": values, "x": freq,
        "orddenom_spec_data_type": 0, "z_axis_spec_data_type": 0,
    }

uff = pyuff.UFF(out)
uff.write_sets([
    record("control", 9, 1, 3, "g^2/Hz", control),
    record("cg z PSD", 9, 2, 3, "g^2/Hz", response),
    record("cg z transmissibility", 4, 2, 3, "g/g", transmissibility),
], mode="overwrite")
