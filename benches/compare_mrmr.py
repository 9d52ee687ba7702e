#!/usr/bin/env python3
"""Compare `engage mrmr` with pymrmr (Peng's mRMR program, MID/MIQ) and mrmr_selection
(`mrmr_classif`, F-test relevance / correlation redundancy, i.e. FCQ) on the same data.

Equality: rankings must match feature for feature
  * pymrmr on already-discrete data (values -1/0/1, like Peng's sample sets), engage
    `--discrete --pool 5000` (pymrmr's pool size);
  * pymrmr on data discretised here the way Peng's program does (z-score, +-1 sd),
    engage on the raw continuous data with `--threshold 1`;
  * mrmr_selection `mrmr_classif` on continuous data, engage `--method fcq`.
Speed: a paper-scale table (158,200 rows x 99 features, 5 classes).

Usage: python3 benches/compare_mrmr.py [--engage target/release/engage] [--rows 158200]
       [--pymrmr-k 3] [--skip-speed]
Packages that are not installed are skipped with a note.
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

try:
    import pymrmr
except ImportError:  # pragma: no cover - optional
    pymrmr = None
try:
    import mrmr as mrmr_selection
except ImportError:  # pragma: no cover - optional
    mrmr_selection = None


def engage_rank(exe, csv, method, k, extra=()):
    cmd = [exe, "mrmr", "--input", csv, "--class", "class", "--method", method, "--k", str(k), "--json", *extra]
    t = time.perf_counter()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    wall = time.perf_counter() - t
    v = json.loads(out)
    return [r["name"] for r in v["ranking"]], v["seconds"], wall, v["ranking"]


def quiet_pymrmr(df, method, k):
    """pymrmr prints its tables on the C stdout; send them to /dev/null."""
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    try:
        t = time.perf_counter()
        r = pymrmr.mRMR(df, method, k)
        return r, time.perf_counter() - t
    finally:
        os.dup2(saved, 1)
        os.close(devnull)
        os.close(saved)


def discrete_table(rng, n, nf, n_classes):
    """Three-state features like Peng's sample sets: some follow the class, some copy or
    blur others (redundancy, exact ties), the rest are noise."""
    y = rng.integers(0, n_classes, n)
    cols = {}
    for j in range(nf):
        kind = j % 5
        if kind == 0:
            flip = rng.random(n) < rng.uniform(0.1, 0.6)
            v = np.where(flip, rng.integers(-1, 2, n), (y % 3) - 1)
        elif kind == 1 and j >= 5:
            v = cols[f"g{j - 5}"].copy()  # exact duplicate: a relevance tie
        elif kind == 2 and j >= 5:
            src = cols[f"g{j - 2}"]
            flip = rng.random(n) < 0.3
            v = np.where(flip, rng.integers(-1, 2, n), src)
        else:
            v = rng.integers(-1, 2, n)
        cols[f"g{j}"] = v.astype(int)
    df = pd.DataFrame(cols)
    df.insert(0, "class", y)
    return df


def continuous_table(rng, n, nf, n_classes):
    y = rng.integers(0, n_classes, n)
    shifts = rng.normal(0, 1, size=(n_classes, nf)) * (rng.random(nf) < 0.5)
    base = rng.normal(0, 1, size=(n, nf)) + shifts[y]
    # correlated groups
    for j in range(3, nf, 4):
        base[:, j] = 0.8 * base[:, j - 1] + 0.2 * rng.normal(0, 1, n)
    df = pd.DataFrame(base, columns=[f"x{j}" for j in range(nf)])
    df.insert(0, "class", y)
    return df


def peng_discretise(df, t=1.0):
    out = df.copy()
    for c in df.columns[1:]:
        x = df[c].to_numpy().astype(np.float32).astype(np.float64)
        m = x.sum() / len(x)
        sd = np.sqrt(((x - m) ** 2).sum() / (len(x) - 1))
        z = ((x - m) / sd).astype(np.float32).astype(np.float64)
        out[c] = np.where(z > t, 1, np.where(z < -t, -1, 0))
    return out


def check(name, ours, ref):
    same = ours == ref
    print(f"  {name}: {'EQUAL' if same else 'DIFFERENT'} ({len(ref)} features)")
    if not same:
        first = next(i for i, (a, b) in enumerate(zip(ours + [None] * len(ref), ref)) if a != b)
        print(f"    first difference at position {first + 1}: engage {ours[first:first + 5]} vs reference {ref[first:first + 5]}")
    return same


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--engage", default=os.path.join(os.path.dirname(__file__), "..", "target", "release", "engage"))
    ap.add_argument("--rows", type=int, default=158200)
    ap.add_argument("--features", type=int, default=99)
    ap.add_argument("--pymrmr-k", type=int, default=3, help="k for the pymrmr timing (it recomputes every MI each step)")
    ap.add_argument("--skip-speed", action="store_true")
    a = ap.parse_args()
    rng = np.random.default_rng(20051226)
    ok = True
    tmp = tempfile.mkdtemp(prefix="engage_mrmr_")
    print("== equality ==")
    if pymrmr is None:
        print("  pymrmr not installed: MID/MIQ equality skipped")
    else:
        for (n, nf, nc) in [(62, 200, 2), (500, 60, 4), (2000, 120, 3)]:
            df = discrete_table(rng, n, nf, nc)
            csv = os.path.join(tmp, f"discrete_{n}x{nf}.csv")
            df.to_csv(csv, index=False)
            k = min(50, nf)
            for method in ["MID", "MIQ"]:
                ref, _ = quiet_pymrmr(df, method, k)
                ours, *_ = engage_rank(a.engage, csv, method.lower(), k, ["--discrete", "--pool", "5000"])
                ok &= check(f"pymrmr {method} discrete {n}x{nf}, {nc} classes, k={k}", ours, ref)
        df = continuous_table(rng, 3000, 40, 3)
        csv = os.path.join(tmp, "continuous_3000x40.csv")
        df.to_csv(csv, index=False)
        disc = peng_discretise(df)
        for method in ["MID", "MIQ"]:
            ref, _ = quiet_pymrmr(disc, method, 30)
            ours, *_ = engage_rank(a.engage, csv, method.lower(), 30, ["--threshold", "1"])
            ok &= check(f"pymrmr {method} on Peng-discretised continuous 3000x40, k=30", ours, ref)
    if mrmr_selection is None:
        print("  mrmr_selection not installed: FCQ equality skipped")
    else:
        for (n, nf, nc) in [(3000, 40, 3), (10000, 60, 5)]:
            df = continuous_table(rng, n, nf, nc)
            df["const"] = 1.5  # F = 0: left out by both
            csv = os.path.join(tmp, f"continuous_{n}x{nf}.csv")
            df.to_csv(csv, index=False)
            X, y = df.drop(columns="class"), df["class"]
            ref = mrmr_selection.mrmr_classif(X, y, K=nf, show_progress=False, n_jobs=1)
            ours, *_ = engage_rank(a.engage, csv, "fcq", nf)
            ok &= check(f"mrmr_selection mrmr_classif (FCQ) {n}x{nf}, {nc} classes, K={nf}", ours, ref)
    if not a.skip_speed:
        print(f"== speed: {a.rows} rows x {a.features} features, 5 classes ==")
        df = continuous_table(rng, a.rows, a.features, 5)
        pq = os.path.join(tmp, "paper_scale.parquet")
        df.to_parquet(pq, index=False)
        for method in ["mid", "miq", "fcq"]:
            _, secs, wall, _ = engage_rank(a.engage, pq, method, a.features)
            print(f"  engage {method} k={a.features}: ranking {secs:.3f} s (process incl. reading the table {wall:.3f} s)")
        if pymrmr is not None:
            disc = peng_discretise(df)
            k = a.pymrmr_k
            _, secs_ours, _, _ = engage_rank(a.engage, pq, "mid", k)
            ref, t = quiet_pymrmr(disc, "MID", k)
            print(f"  pymrmr MID k={k} (pre-discretised): {t:.3f} s; engage mid k={k}: {secs_ours:.3f} s; ratio {t / secs_ours:.0f}x")
        if mrmr_selection is not None:
            X, y = df.drop(columns="class"), df["class"]
            t = time.perf_counter()
            mrmr_selection.mrmr_classif(X, y, K=a.features, show_progress=False)
            t = time.perf_counter() - t
            _, secs_ours, _, _ = engage_rank(a.engage, pq, "fcq", a.features)
            print(f"  mrmr_selection FCQ K={a.features}: {t:.3f} s; engage fcq: {secs_ours:.3f} s; ratio {t / secs_ours:.0f}x")
    print("all rankings equal" if ok else "SOME RANKINGS DIFFER")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
