#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Does the relevance calibration carry over from one collection to another? (Retrieval.md,
"Calibrated scores", "Across collections".)

Reads the judged hits of two protocols (`mocap eval ... --judgements FILE`), recovers from each
query's unsaturated hits the background term of the shipped model (ScoreCalibration.cxx:
-b ln(nearest) - c ln(median), the same for every hit of a query), refits the model's three free
parts (intercept, the weight of the relative cost, the weight of the cost) by maximum likelihood
on one protocol, and reports the mean precision and recall over the queries at the cut-off, on
both protocols, for the shipped model, a fit on each and a fit on both; then the shipped model at
other cut-offs, and a per-query best cut (an oracle: what no calibration can beat).

    python3 calibration_across_collections.py hdm05-hits.csv bandai-hits.csv
"""
import collections
import csv
import re
import sys

import numpy as np

# The shipped model: log odds = A + B ln(s / nearest) + C ln(s / median) + D s.
A, B, C, D = 2.317, -1.947, -3.694, -30.342
PATTERNS = {
    "HDM05": r"HDM_(?P<subject>[^_]+)_(?P<label>[^_]+)_",
    "Bandai": r"dataset-1_(?P<label>[^_]+)_(?P<subject>[^_]+)_",
}


def load(path, pattern):
    """Per query: the hits' scores, relevances, judgements, its background term, its relevant
    clips (those of its class by other subjects: every labelled clip is a query)."""
    expression = re.compile(pattern)
    queries = collections.OrderedDict()
    for row in csv.DictReader(open(path)):
        queries.setdefault(row["query"], []).append(row)
    labels = {q: expression.search(q.split("/")[-1]).group("label", "subject") for q in queries}
    data = []
    for query, hits in queries.items():
        label, subject = labels[query]
        relevant = sum(1 for other in labels.values() if other[0] == label and other[1] != subject)
        score = np.array([float(h["score"]) for h in hits])
        relevance = np.array([float(h["relevance"]) for h in hits])
        judged = np.array([int(h["relevant"]) for h in hits])
        usable = (relevance > 2e-4) & (relevance < 1 - 2e-4) & (score > 0)
        if relevant == 0 or not usable.any():
            continue
        logit = np.log(relevance[usable] / (1 - relevance[usable]))
        background = np.median(logit - A - (B + C) * np.log(score[usable]) - D * score[usable])
        data.append(dict(score=score, relevance=relevance, judged=judged, background=background,
                         relevant=relevant))
    return data


def design(query):
    """Intercept, the relative cost (the shipped combination), the cost."""
    relative = query["background"] + (B + C) * np.log(np.maximum(query["score"], 1e-12))
    return np.stack([np.ones_like(query["score"]), relative, query["score"]], 1)


def fit(data):
    X = np.concatenate([design(q) for q in data])
    y = np.concatenate([q["judged"] for q in data])
    beta = np.array([A, 1.0, D])
    for _ in range(100):
        p = 1 / (1 + np.exp(-(X @ beta)))
        step = np.linalg.solve((X * (p * (1 - p))[:, None]).T @ X + 1e-6 * np.eye(3), X.T @ (y - p))
        beta += step
        if np.abs(step).max() < 1e-9:
            break
    return beta


def scores(data, beta=None, cut=0.5):
    """Mean precision and recall over the queries of the hits at least `cut` likely relevant, as
    `mocap eval` computes them."""
    precision, recall = [], []
    for q in data:
        relevance = q["relevance"] if beta is None else 1 / (1 + np.exp(-(design(q) @ beta)))
        kept = relevance >= cut
        found = q["judged"][kept].sum()
        precision.append(found / kept.sum() if kept.any() else 0.0)
        recall.append(found / q["relevant"])
    return np.mean(precision), np.mean(recall)


def oracle(data):
    """Each query cut where its own F1 is best."""
    precision, recall = [], []
    for q in data:
        judged = q["judged"][np.argsort(-q["relevance"])]
        found = np.cumsum(judged)
        p = found / np.arange(1, len(judged) + 1)
        r = found / q["relevant"]
        best = np.argmax(np.where(p + r > 0, 2 * p * r / (p + r + 1e-12), 0))
        precision.append(p[best])
        recall.append(r[best])
    return np.mean(precision), np.mean(recall)


def main(hdm05, bandai):
    collections_ = {"HDM05": load(hdm05, PATTERNS["HDM05"]), "Bandai": load(bandai, PATTERNS["Bandai"])}
    both = collections_["HDM05"] + collections_["Bandai"]
    print("model | HDM05 precision, recall | Bandai precision, recall")
    rows = [("shipped", None)] + [("fitted on " + name, fit(data)) for name, data in collections_.items()]
    rows.append(("fitted on both", fit(both)))
    for name, beta in rows:
        figures = scores(collections_["HDM05"], beta) + scores(collections_["Bandai"], beta)
        print("%s%s | %.3f, %.3f | %.3f, %.3f" % ((name, "" if beta is None else " %s" % np.round(beta, 3)) + figures))
    for cut in (0.1, 0.3, 0.5, 0.7, 0.9):
        figures = scores(collections_["HDM05"], None, cut) + scores(collections_["Bandai"], None, cut)
        print("shipped, cut-off %.1f | %.3f, %.3f | %.3f, %.3f" % ((cut,) + figures))
    print("per-query best cut (oracle) | %.3f, %.3f | %.3f, %.3f"
          % (oracle(collections_["HDM05"]) + oracle(collections_["Bandai"])))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
