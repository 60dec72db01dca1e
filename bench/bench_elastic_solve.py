#!/usr/bin/python3
"""Time the steps of the linear unit-pull solve (tools/beamref/linear_pull.py)
on a specimen: read, assemble, order, factorise + solve both right-hand sides, and the
same solve with SuperLU's default column order (COLAMD, partial pivoting) side by side.

    nice /usr/bin/python3 bench/bench_elastic_solve.py examples/rt_tension/rt_large.data
"""
import argparse
import json
import os
import sys
import time

import numpy as np
import scipy.sparse.linalg as spla

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from beamref import linear_pull as es  # noqa: E402
from beamref.nested_dissection import dof_order, node_order  # noqa: E402
from woodspec.lammps_io import read_data  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("data", nargs="+")
    ap.add_argument("--colamd", action="store_true", help="also time SuperLU's default order")
    a = ap.parse_args(argv)
    for path in a.data:
        t = [time.perf_counter()]
        data = read_data(path)
        with open(os.path.splitext(path)[0] + ".json") as fh:
            meta = json.load(fh)
        t.append(time.perf_counter())
        bm = es.beams(data, meta)
        K = es.stiffness(data, meta, bm)
        t.append(time.perf_counter())
        at = data["atoms"]
        rid = {int(v): r for r, v in enumerate(at[:, 0])}
        lp = meta["loading_points"]
        left, right = rid[lp["left_id"]], rid[lp["right_id"]]
        fixed = [3 * left, 3 * left + 1, 3 * right, 3 * right + 1]
        free = np.setdiff1d(np.arange(K.shape[0]), fixed)
        u = np.zeros(K.shape[0])
        u[3 * right] = 1.0
        b = -(K[free] @ u)
        order = dof_order(node_order(at[:, 5:7], bm[0], bm[1]))
        t.append(time.perf_counter())
        solve = es.spd_solver(K, free, order)
        x = solve(b)
        solve(b[::-1].copy())
        t.append(time.perf_counter())
        row = dict(data=path, dof=len(free), read_s=t[1] - t[0], assemble_s=t[2] - t[1], order_s=t[3] - t[2],
                   factor_solve2_s=t[4] - t[3])
        if a.colamd:
            A = K[free][:, free].tocsc()
            t0 = time.perf_counter()
            lu = spla.splu(A)
            y = lu.solve(b)
            lu.solve(b[::-1].copy())
            row["colamd_slice_factor_solve2_s"] = time.perf_counter() - t0
            row["colamd_fill"] = lu.L.nnz + lu.U.nnz
            row["max_rel_diff"] = float(np.abs(x - y).max() / np.abs(y).max())
        print(json.dumps({k: (round(v, 3) if isinstance(v, float) and k != "max_rel_diff" else v)
                          for k, v in row.items()}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
