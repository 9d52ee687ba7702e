"""Shared benchmark data for engage's comparison scripts: a synthetic 5-class Gaussian
mixture (two sub-clusters per class, overlapping, unequal class shares like the corpus)
with a `fold` column from scikit-learn's StratifiedKFold(shuffle=True), written as CSV."""
import numpy as np


def make(n, d=32, classes=5, folds=10, seed=0, path="bench.csv"):
    rng = np.random.default_rng(seed)
    shares = np.array([0.34, 0.26, 0.18, 0.13, 0.09])[:classes]
    shares = shares / shares.sum()
    y = rng.choice(classes, size=n, p=shares)
    centres = rng.normal(0.0, 0.55, size=(classes, 2, d))
    sub = rng.integers(0, 2, size=n)
    mix = rng.normal(0.0, 1.0, size=(d, d)) * 0.15 + np.eye(d)
    x = centres[y, sub] + rng.normal(0.0, 1.0, size=(n, d)) @ mix
    x = x * rng.uniform(0.5, 20.0, size=d) + rng.uniform(-5, 5, size=d)
    fold = np.zeros(n, dtype=int)
    try:
        from sklearn.model_selection import StratifiedKFold
        for f, (_, te) in enumerate(StratifiedKFold(folds, shuffle=True, random_state=seed).split(x, y)):
            fold[te] = f
    except ImportError:
        fold = rng.permutation(n) % folds
    names = [f"f{j}" for j in range(d)]
    with open(path, "w") as fh:
        fh.write(",".join(names + ["label", "fold"]) + "\n")
        for i in range(n):
            fh.write(",".join(f"{v:.6g}" for v in x[i]) + f",c{y[i]},{fold[i]}\n")
    return x, np.array([f"c{v}" for v in y]), fold, names
