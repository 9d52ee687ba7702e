#!/usr/bin/env python3
"""Side-by-side SVM (and MLP) cross-validation: scikit-learn vs `engage cv`, same data, same
folds (a `fold` column replayed by `engage cv --fold-kind logo --group fold`), same C and
gamma, standard scaling fitted on each training part. Prints both accuracies, both wall
times and the ratio. Usage:
  python3 benches/compare_sklearn.py --n 20000 [--fold 0] [--model svm|mlp] [--engage PATH]
"""
import argparse, json, os, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_data  # noqa: E402


def sk_fold(model, x, y, fold, f, args):
    from sklearn.preprocessing import StandardScaler, MinMaxScaler
    tr, te = fold != f, fold == f
    if model == "svm":
        from sklearn.svm import SVC
        sc = StandardScaler().fit(x[tr])
        clf = SVC(C=args.c, gamma=args.gamma if args.gamma in ("auto", "scale") else float(args.gamma), cache_size=200, tol=1e-3)
    else:
        from sklearn.neural_network import MLPClassifier
        sc = MinMaxScaler((-1, 1)).fit(x[tr])
        h = (x.shape[1] + len(set(y))) // 2
        clf = MLPClassifier(hidden_layer_sizes=(h,), activation="logistic", max_iter=args.epochs, random_state=0)
    clf.fit(sc.transform(x[tr]), y[tr])
    return int((clf.predict(sc.transform(x[te])) == y[te]).sum()), int(te.sum())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=20000)
    ap.add_argument("--d", type=int, default=32)
    ap.add_argument("--folds", type=int, default=10)
    ap.add_argument("--fold", type=int, default=None, help="run only this fold")
    ap.add_argument("--model", default="svm")
    ap.add_argument("--c", type=float, default=1.0)
    ap.add_argument("--gamma", default="auto")
    ap.add_argument("--epochs", type=int, default=500)
    ap.add_argument("--n-jobs", type=int, default=2, help="scikit-learn folds in parallel")
    ap.add_argument("--engage", default=os.path.join(os.path.dirname(__file__), "..", "target", "release", "engage"))
    ap.add_argument("--keep", default=None, help="keep the CSV here")
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    path = args.keep or os.path.join(tmp, "bench.csv")
    x, y, fold, names = bench_data.make(args.n, args.d, folds=args.folds, path=path)
    folds = [args.fold] if args.fold is not None else list(range(args.folds))
    print(f"data: {args.n} x {args.d}, 5 classes, folds {folds} of {args.folds}, model {args.model}, C={args.c}, gamma={args.gamma}")

    cmd = [args.engage, "-q", "cv", "--input", path, "--class", "label", "--model", args.model, "--features", ",".join(names),
           "--fold-kind", "logo", "--group", "fold", "--json"]
    if args.model == "svm":
        cmd += ["--c", str(args.c), "--gamma", args.gamma]
    else:
        cmd += ["--epochs", str(args.epochs)]
    if args.fold is not None:
        cmd += ["--fold", str(args.fold)]
    t0 = time.perf_counter()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    t_engage = time.perf_counter() - t0
    rep = json.loads(out)
    acc_engage = rep["accuracy"]

    try:
        import sklearn  # noqa: F401
        from joblib import Parallel, delayed
    except ImportError:
        print(f"engage: accuracy {acc_engage:.4f}, {t_engage:.2f} s (scikit-learn not installed)")
        return
    t0 = time.perf_counter()
    res = Parallel(n_jobs=min(args.n_jobs, len(folds)))(delayed(sk_fold)(args.model, x, y, fold, f, args) for f in folds)
    t_sk = time.perf_counter() - t0
    acc_sk = sum(r[0] for r in res) / sum(r[1] for r in res)
    print(f"scikit-learn {sklearn.__version__}: accuracy {acc_sk:.4f}, {t_sk:.2f} s ({min(args.n_jobs, len(folds))} jobs)")
    print(f"engage:            accuracy {acc_engage:.4f}, {t_engage:.2f} s (whole process, CSV read included)")
    print(f"accuracy difference {100 * (acc_engage - acc_sk):+.2f} points; speed-up x{t_sk / t_engage:.2f}")


if __name__ == "__main__":
    main()
