"""Confidence calibration of the geometric segmenter: raw evidence → probability that the mask is right.

"Right" means IoU ≥ 0.5 with the visible ground-truth part (or object). Parts: a logistic model with an
intercept per rule kind (protrusion, top, end, texture, …) and a shared slope on log pixel count;
the object: a logistic on how much better the chosen cluster fits the priors than the runner-up.
Both have an offset for object types whose priors were not tuned on the simulated suite (ObjectInfo.suite_tuned:
the knowledge base's extra types, analogies included): their masks are right less often at the same evidence.
Fitted on a simulated suite built with a different seed from the one it is measured on
(`bench/calibrate_segmenter.py`), stored in data/geometric_calibration.json.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from functools import lru_cache
from importlib import resources

import numpy as np

FILE = "data/geometric_calibration.json"


def _sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


@dataclass(frozen=True)
class Calibration:
    fitted_on: str
    part_intercepts: dict[str, float]
    part_default_intercept: float
    part_log_pixels_slope: float
    object_intercept: float
    object_margin_slope: float
    part_untuned_offset: float = 0.0
    object_untuned_offset: float = 0.0

    def part(self, kind: str, pixels: int, tuned: bool = True) -> float:
        a = self.part_intercepts.get(kind, self.part_default_intercept) + (0.0 if tuned else self.part_untuned_offset)
        return float(_sigmoid(a + self.part_log_pixels_slope * (np.log(max(pixels, 1)) - 6.0)))

    def object(self, margin: float, tuned: bool = True) -> float:
        return float(_sigmoid(self.object_intercept + (0.0 if tuned else self.object_untuned_offset)
                              + self.object_margin_slope * min(margin, 3.0)))

    def save(self, path) -> None:
        with open(path, "w") as f:
            json.dump(asdict(self), f, indent=1)


@lru_cache(maxsize=1)
def load_calibration() -> Calibration:
    return Calibration(**json.loads(resources.files("segmenter").joinpath(FILE).read_text()))


def _fit_logistic(X: np.ndarray, y: np.ndarray, l2: np.ndarray) -> np.ndarray:
    from scipy.optimize import minimize

    def loss(w):
        p = np.clip(_sigmoid(X @ w), 1e-6, 1 - 1e-6)
        return -np.mean(y * np.log(p) + (1 - y) * np.log(1 - p)) + np.sum(l2 * w * w) / len(y)
    return minimize(loss, np.zeros(X.shape[1]), method="L-BFGS-B").x


def fit(parts: list[tuple[str, int, bool, bool]], objects: list[tuple[float, bool, bool]], fitted_on: str
        ) -> Calibration:
    """parts: (rule kind, pixels, suite-tuned type, right); objects: (margin, suite-tuned type, right)."""
    kinds = sorted({k for k, *_ in parts})
    X = np.zeros((len(parts), len(kinds) + 3))
    for r, (k, n, tuned, _) in enumerate(parts):
        X[r, kinds.index(k)] = 1.0
        X[r, -3] = 1.0  # shared intercept, so rare kinds shrink toward it
        X[r, -2] = np.log(max(n, 1)) - 6.0
        X[r, -1] = 0.0 if tuned else 1.0
    y = np.array([right for *_, right in parts], float)
    l2 = np.r_[np.full(len(kinds), 2.0), 0.0, 0.0, 0.0]
    w = _fit_logistic(X, y, l2)
    Xo = np.array([[1.0, min(m, 3.0), 0.0 if tuned else 1.0] for m, tuned, _ in objects])
    wo = _fit_logistic(Xo, np.array([r for *_, r in objects], float), np.zeros(3))
    return Calibration(fitted_on, {k: round(float(w[i] + w[-3]), 4) for i, k in enumerate(kinds)},
                       round(float(w[-3]), 4), round(float(w[-2]), 4), round(float(wo[0]), 4), round(float(wo[1]), 4),
                       round(float(w[-1]), 4), round(float(wo[2]), 4))
