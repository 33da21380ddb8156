"""Whether the sampler's hold terms tell a grasp that holds from one that slips, among the grasps the scorer leaves
level: from `bench_grasp_oracle.py --dump` files (each trial's top candidates executed under both physics settings).

The scorer's last tie-break reorders the first HOLD_SHORTLIST grasps level with its first on every key (fewest
object points in the closing box first). Here a logistic model of "held" on the hold terms (each less its mean over
the trial's candidates: the pick is made among one trial's grasps) is fitted on all dumps but one and picks within
that shortlist of the one left out; printed beside the scorer's own pick and the most any pick in the shortlist
could hold (some grasp in it holds).

Run: .venv/bin/python bench/fit_hold_quality.py runs/holds-p1.npz runs/holds-p2.npz … [--terms lever width …]
"""
import argparse
from pathlib import Path

import numpy as np

from grasp_proposer.antipodal import HOLD_TERMS
from scorer.core import HOLD_SHORTLIST


def load(path: Path) -> dict:
    d = np.load(path)
    rows = d["rows"]
    col = {str(c): rows[:, i] for i, c in enumerate(d["columns"])}
    trials = []
    for t in np.unique(col["trial"]):
        idx = np.nonzero(col["trial"] == t)[0]
        idx = idx[np.argsort(col["rank"][idx])]
        shortlist = idx[(col["level"][idx] > 0.5) & (col["keyed_place"][idx] >= 0)
                        & (col["keyed_place"][idx] < HOLD_SHORTLIST)]
        trials.append({"rows": idx, "shortlist": shortlist if len(shortlist) else idx[:1]})
    return {"name": path.stem, "col": col, "trials": trials}


def centred_terms(dump: dict, terms: list[str]) -> np.ndarray:
    X = np.column_stack([dump["col"][t] for t in terms])
    for trial in dump["trials"]:
        X[trial["rows"]] -= np.nanmean(X[trial["rows"]], axis=0)
    return np.nan_to_num(X)


def fit_logistic(X: np.ndarray, y: np.ndarray, l2: float = 1.0, steps: int = 50) -> np.ndarray:
    """Newton's method with an L2 penalty on standardised X: (bias, weights…)."""
    A = np.column_stack([np.ones(len(X)), X])
    w = np.zeros(A.shape[1])
    penalty = np.full(A.shape[1], l2)
    penalty[0] = 0.0
    for _ in range(steps):
        p = 1 / (1 + np.exp(-A @ w))
        hess = (A * (p * (1 - p))[:, None]).T @ A + np.diag(penalty) + 1e-9 * np.eye(len(w))
        step = np.linalg.solve(hess, A.T @ (p - y) + penalty * w)
        w -= step
        if np.abs(step).max() < 1e-8:
            break
    return w


def picks_held(dump: dict, label: str, quality: np.ndarray | None) -> int:
    """Trials whose pick holds: the scorer's first, or the shortlist's best by `quality`."""
    held = dump["col"][label] > 0.5
    return sum(int(held[t["rows"][0] if quality is None else t["shortlist"][int(np.argmax(quality[t["shortlist"]]))]])
               for t in dump["trials"])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("dumps", nargs="+", type=Path)
    parser.add_argument("--terms", nargs="+", default=[*HOLD_TERMS, "box_points", "proposer_score"])
    parser.add_argument("--l2", type=float, default=1.0)
    args = parser.parse_args()
    dumps = [load(p) for p in args.dumps]
    print(f"terms: {' '.join(args.terms)}; shortlist: the first {HOLD_SHORTLIST} level with the scorer's first")
    for label in ("held", "held_strict"):
        totals = np.zeros(4, int)
        for k, held_out in enumerate(dumps):
            train = [d for j, d in enumerate(dumps) if j != k] or dumps
            X = np.concatenate([centred_terms(d, args.terms) for d in train])
            y = np.concatenate([d["col"][label] for d in train])
            scale = X.std(axis=0) + 1e-12
            w = fit_logistic(X / scale, y, args.l2)
            quality = centred_terms(held_out, args.terms) / scale @ w[1:]
            held = held_out["col"][label] > 0.5
            ceiling = sum(int(held[t["shortlist"]].any() or held[t["rows"][0]]) for t in held_out["trials"])
            row = [len(held_out["trials"]), picks_held(held_out, label, None), picks_held(held_out, label, quality),
                   ceiling]
            totals += row
            print(f"{label:11s} {held_out['name']}: {row[0]} trials; scorer's pick holds {row[1]}, the model's "
                  f"{row[2]}, some grasp of the shortlist {row[3]}")
        print(f"{label:11s} all, each left out of its fit: {totals[0]} trials; scorer's pick {totals[1]}, "
              f"model's {totals[2]}, shortlist ceiling {totals[3]}")
    X = np.concatenate([centred_terms(d, args.terms) for d in dumps])
    scale = X.std(axis=0) + 1e-12
    w = fit_logistic(X / scale, np.concatenate([d["col"]["held"] for d in dumps]), args.l2)
    print("fitted on all (standardised weights):", ", ".join(f"{t} {v:+.2f}" for t, v in zip(args.terms, w[1:])))


if __name__ == "__main__":
    main()
