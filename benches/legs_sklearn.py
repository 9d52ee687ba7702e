#!/usr/bin/env python3
"""The leg detector against scikit-learn's classifiers on the same labelled clusters and the
same hold-out (`engage train-legs --features-out CSV`): the held-out real clusters (one
positive bag, the last 30 % of each negative topic's scans) scored by engage's shipped-style
forest and by scikit-learn's RandomForestClassifier and HistGradientBoostingClassifier
trained on the same training clusters (real ones only, as engage's default). For each:
precision and recall at probability 0.5, and the best precision at a recall of at least 0.80
and 0.90 (the issue's targets ask 0.90 of both). Usage:
  engage train-legs --data DIR --out /tmp/legs.json --features-out /tmp/legs.csv
  python3 benches/legs_sklearn.py /tmp/legs.csv
"""
import sys

import numpy as np
import pandas as pd


def at_recall(y, p, r):
    """Best precision among thresholds whose recall is at least r."""
    order = np.argsort(-p, kind="stable")
    ys = y[order]
    tp = np.cumsum(ys)
    fp = np.cumsum(1 - ys)
    recall = tp / max(ys.sum(), 1)
    precision = tp / np.maximum(tp + fp, 1)
    ok = recall >= r
    return float(precision[ok].max()) if ok.any() else float("nan")


def scores(name, y, p):
    pred = p >= 0.5
    tp = int((pred & (y == 1)).sum())
    precision = tp / max(int(pred.sum()), 1)
    recall = tp / max(int(y.sum()), 1)
    print(
        f"{name:<34} {precision:9.3f} {recall:7.3f} {at_recall(y, p, 0.80):12.3f} {at_recall(y, p, 0.90):12.3f}"
    )


def main():
    from sklearn.ensemble import HistGradientBoostingClassifier, RandomForestClassifier

    d = pd.read_csv(sys.argv[1])
    features = [c for c in d.columns if c not in ("leg", "held_out", "moved_to_m", "engage_prob")]
    real = d[d.moved_to_m.isna()]
    train, test = real[real.held_out == 0], real[real.held_out == 1]
    y = test.leg.to_numpy()
    print(
        f"training clusters: {int(train.leg.sum())} legs, {int((train.leg == 0).sum())} non-legs; "
        f"held out: {int(y.sum())} legs, {int((y == 0).sum())} non-legs"
    )
    print(f"{'classifier':<34} {'precision':>9} {'recall':>7} {'P at R>=0.80':>12} {'P at R>=0.90':>12}")
    scores("engage forest (this model)", y, test.engage_prob.to_numpy())
    models = [
        (
            "sklearn RandomForest, balanced",
            RandomForestClassifier(
                n_estimators=200, min_samples_leaf=2, class_weight="balanced_subsample", n_jobs=2, random_state=0
            ),
        ),
        ("sklearn RandomForest", RandomForestClassifier(n_estimators=200, min_samples_leaf=2, n_jobs=2, random_state=0)),
        ("sklearn HistGradientBoosting", HistGradientBoostingClassifier(max_iter=300, random_state=0)),
    ]
    for name, m in models:
        m.fit(train[features], train.leg)
        scores(name, y, m.predict_proba(test[features])[:, 1])


if __name__ == "__main__":
    main()
