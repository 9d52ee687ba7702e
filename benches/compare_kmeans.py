#!/usr/bin/env python3
"""Compare `engage kmeans` with scikit-learn's KMeans (n_init=1, same k, same data):
wall time and inertia, at k = 100 and k = 1500 on 124,282 x 7 points (the size of the
paper's 3-class corpus and its 7-feature set).

The data: 40 Gaussian blobs of different spreads plus 25% of rows on a few exact
"sensor sees nothing" patterns (the corpus has many such repeated rows).

Run it with OpenBLAS unrestricted, as the machine notes say, in this command only:
    env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE python3 benches/compare_kmeans.py \
        [--engage target/release/engage] [--k 100 1500] [--seeds 1]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import pandas as pd


def make_data(n=124282, d=7, seed=0):
    rng = np.random.default_rng(seed)
    centers = rng.normal(0, 5, size=(40, d))
    lab = rng.integers(0, 40, n)
    X = centers[lab] + rng.normal(0, 1, size=(n, d)) * rng.uniform(0.3, 2, size=40)[lab][:, None]
    neutral = rng.normal(0, 3, size=(6, d)).round(1)
    rows = rng.random(n) < 0.25
    X[rows] = neutral[rng.integers(0, 6, rows.sum())]
    cls = np.where(rng.random(n) < 0.5, "leave_interact", "someone_around")
    return X, cls


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--engage", default=os.path.join(os.path.dirname(__file__), "..", "target", "release", "engage"))
    ap.add_argument("--k", type=int, nargs="+", default=[100, 1500])
    ap.add_argument("--seeds", type=int, default=1, help="seeds per k for both (inertia varies with the seeding)")
    a = ap.parse_args()
    X, cls = make_data()
    n, d = X.shape
    tmp = tempfile.mkdtemp(prefix="engage_kmeans_")
    path = os.path.join(tmp, "points.csv")
    df = pd.DataFrame(X, columns=[f"f{j}" for j in range(d)])
    df["class"] = cls
    df.to_csv(path, index=False, float_format="%.17g")
    print(f"data: {n} x {d}")
    try:
        from sklearn.cluster import KMeans
        from threadpoolctl import threadpool_info
    except ImportError:
        KMeans = None
        print("scikit-learn not installed: engage only")
    else:
        blas = [(i.get("internal_api"), i.get("architecture"), i.get("num_threads")) for i in threadpool_info()]
        print(f"scikit-learn thread pools: {blas}")
    ok = True
    for k in a.k:
        for seed in range(a.seeds):
            cmd = [a.engage, "kmeans", "--input", path, "--class", "class", "--k", str(k), "--all-frames",
                   "--seed", str(seed), "--json"]
            t = time.perf_counter()
            out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
            wall = time.perf_counter() - t
            row = json.loads(out)["rows"][0]
            line = f"k={k:5d} seed={seed}: engage {row['seconds']:8.3f} s (process {wall:.3f} s) inertia {row['inertia']:.6e} iter {row['iterations']}"
            if KMeans is not None:
                t = time.perf_counter()
                km = KMeans(n_clusters=k, n_init=1, random_state=seed).fit(X)
                ts = time.perf_counter() - t
                rel = (row["inertia"] - km.inertia_) / km.inertia_
                within = abs(rel) <= 0.01 or rel < 0
                ok &= within
                line += (f" | sklearn {ts:8.3f} s inertia {km.inertia_:.6e} iter {km.n_iter_}"
                         f" | time ratio sklearn/engage {ts / row['seconds']:.2f}x, inertia {100 * rel:+.3f}%"
                         f" {'ok' if within else 'WORSE THAN 1%'}")
            print(line, flush=True)
    print("inertia within 1% (or lower) everywhere" if ok else "SOME INERTIA MORE THAN 1% ABOVE scikit-learn")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
