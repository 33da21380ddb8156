"""Geometric part segmenter (embedded default): table plane + clustering for the object, the knowledge
base's part priors for its parts, image texture for visual parts (barcodes, labels)."""
from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import cv2
import numpy as np

from ovalgrasp.geometry import (CLUSTER_MIN_HEIGHT, cluster_objects, flat_floor, grid_cells, pixel_mask,
                                shared_tabletop, voxel_groups)
from ovalgrasp.knowledge import KnowledgeBase, ObjectInfo, load_knowledge_base
from ovalgrasp.types import MIN_PART_PIXELS, Candidate, Frame, PartMask, Segmentation, TargetHint

from .calibration import load_calibration

PROTRUSION_MARGIN = 0.006  # beyond the body's surface: part of a handle or spout
# A protruding component wrapping farther round the body's axis is a rim (a colander flaring above the heights its
# cylinder was fitted on), not a handle: unseen seeds 1-3 +2 part selections (colander), none lost; public identical.
RIM_SPAN = np.radians(150)
# … and so is one most of which (RIM_ON_SHARE) lies on a circle round about the body's axis (within RIM_AXIS_OFFSET
# of its radius), over RIM_MIN_SPAN of it at least: a front rim seen over 80°, joined to a handle.
RIM_ON_SHARE = 0.5
RIM_AXIS_OFFSET = 0.3
RIM_MIN_SPAN = np.radians(45)
RIM_MIN_POINTS = 30
# A looped handle is among the larger protrusions: one with under this share of the largest's points (a knob's top,
# a strip beside an occluder) is no candidate
LOOP_MIN_SHARE = 0.2
CIRCLE_INLIER = 0.003  # m: a point this close to a fitted circle lies on it (depth noise, facets)
WALL_CIRCLE_INLIER = 0.004  # m: the same for a body's wall over its middle heights (a taper of a few mm)
CIRCLE_MAX_RADIUS = 0.5  # m: circles through three nearly collinear points are no rim
ATTACHMENT_MARGIN = 0.002  # … and this far out it still belongs to one it touches, …
# … within this many 8 mm hops of it: a body's silhouette sides, where a fitted cylinder runs a little inside them,
# lie that far out too, and a spout's join walked 8 cm up a watering can's side. Seeds 1-5: coverage up on 11
# trials (bodies 0.85 -> 0.98), none down, no pass changes; public identical (session 19).
JOIN_HOPS = 3
RADIAL_FIT_TOLERANCE = 0.25  # fitted body radius vs half the body's width across the view
MIDDLE_HEIGHTS = (0.15, 0.85)  # shares of the height a body's circle is fitted over: no foot, no top
WALL_BAND = 0.1  # of the fitted radius: points this close to the circle lie on the body's wall
WALL_ROUND_TOP = 0.6  # of the height: the wall below it, seen all round the axis (from above) …
WALL_ROUND_SPAN = np.radians(270)  # … over at least this arc; a side view sees about half of it …
WALL_ROUND_SHARE = 0.6  # … and holding this share of the points at those heights (a pan's: 0.97-0.99; a bear's 0.22)
SURFACE_BANDS = 10  # bands of height in which the body's width across the view is measured on its own
ARCH_CLEARANCE = 0.03  # of the height: an arching handle's points this far above the bulk's top (90th percentile)
ARCH_CROWN = 0.1  # of the height: round the body's axis an arch is its highest points, this far down
FITTING_KINDS = ("cap", "nozzle")  # small fittings on a neck: their top rule shrinks to the narrow top …
NECK_RATIO = 0.6  # … the heights, from the top down, narrower across the view than this share of the body
SMALL_FITTING_KINDS = (*FITTING_KINDS, "knob")  # on the object, not of it: no label wraps them
KNOB_STEP = 1.6  # a lid this much wider across the view than the knob on it ends the knob
NARROW_END_RATIO = 0.7  # a bottom this much narrower than the top holds the cap (the top otherwise) …
OCCLUDER_GAP_M = 0.02  # … unless beside it, in the image, lies something this much nearer the camera
OCCLUDED_SHARE = 0.15  # … on this share of the pixels just beside it
THICK_SHARE = 0.45  # opening disc, share of the largest inscribed radius: keeps a body, drops handles and spouts
TABLE_HEIGHT = CLUSTER_MIN_HEIGHT  # points this close to the support plane count as table for its colour
COMPLETION_STEPS = 2  # pixels grown around the clustered silhouette (tuned on a seed-1 suite)
COMPLETION_TABLE_DISTANCE = 30.0  # Lab distance from the table's colour that marks a pixel as not-table
# Parts lying flat on the support (a tong's lower arm, a blade seen from above) sit inside the plane's depth
# noise: only their colour tells them from the table. Shadows scale the table's RGB, keeping its chromaticity
# (r, g, b over their sum): seed-1 suites of both families, table within 40 px of objects: chromaticity within
# 0.011 (p99), brightness 0.53–1.16 of the table's; flat parts of objects mostly ≥ 0.02 away. 0.03 missed a fork's
# grey tines on a pale blue table (0.028): 0.02 gained 2 part selections on unseen seeds 1-3, lost none (session 14).
FLAT_CHROMATICITY = 0.02  # chromaticity distance from the table's that marks a pixel on the support as an object's …
FLAT_BRIGHTNESS = (0.3, 1.3)  # … or brightness outside this share of the table's (darker than any shadow, or brighter)
FLAT_MIN_BRIGHTNESS = 60  # r + g + b below which chromaticity is noise
HINT_REACH_M = 0.05  # a click on the table this close to a cluster (a part lying flat beside it) is that object's
FLAT_REACH_M = 0.12  # on the table this close to the clustered object (not a wall's foot in the image beside it)
FLAT_RAISED_M = 0.0015  # 5×5-point median height that marks a pixel on the support as a flat part's
FLAT_MAX_GROWTH = 4.0  # a region larger than this many times the clustered object is the table's own pattern
BUMP_VOXEL = 0.004  # m: the surface round each point is fitted on this grid …
BUMP_RING = (0.02, 0.04)  # m: … over the neighbours this far from it (beyond a cap's own radius)
BUMP_HEIGHT = 0.008  # m: a bump stands this far out of that surface (a box's edges stand out too: see BUMP_ROUND)
BUMP_MAX_SPREAD = 0.012  # m: a bump's spread (standard deviation) along its longest axis, at most (a cap 2-4 cm wide)
BUMP_ROUND = 1.8  # its spread along its longest axis over the next: at most this (edges and ridges are long)
BUMP_MIN_VOXELS = 8  # a smaller piece is noise
END_SHARE_LIMIT = 3.0  # an end part takes at most this many times the knowledge base's share of the length
STEP_PRIOR_WEIGHT = 1.0  # how strongly an end's cut stays near the knowledge base's fraction
REJOIN_GAP_M = 0.06  # clusters this close on the table may be one object cut by an occluder …
REJOIN_GAIN = 0.05  # … and are joined when that lowers the prior cost by at least this
TOUCH_GAP_M = 0.012  # clusters whose points come this close are joined unless that raises the cost by REJOIN_GAIN
# (a saucepan's wall and inside: the rim seen edge-on loses its flying pixels, 1 cm apart; 5 mm took a cup's rim only)
OCCLUDED_GAP_M = 0.15  # clusters this far apart are neighbours too where a nearer object hides what lies between …
HIDDEN_SHARE = 0.7  # … on this share of the image between them; of one colour (SHADED_CONTRAST), they join like
# touching pieces: a teapot's handle beyond the bottle in front of it adds little to its footprint's cost
SHADED_CONTRAST = 25.0  # Lab distance, lightness at half weight (one surface lit and in shade), that parts two colours
SHADE_WEIGHT = 0.5
TYPICAL_WEIGHT = 0.3  # pull towards the middle of the size ranges (tuned on seed 0 and seed 1 suites)
COLOUR_WEIGHT = 2.0  # a colour the task names outweighs any size prior
MIN_COLOUR_SHARE = 0.1  # below this share of pixels no cluster is "the red one"
COLOUR_PART_CONTRAST = 25.0  # Lab distance between a protrusion's and the body's colours that tells them apart
# An end's colour change this far (share of the length) from the rule's fraction cuts it instead of the width step: a
# tong's grey pincers on red arms, a racket's blue grip. Unseen seeds 1-3: +7 part selections, -4 (a scoop's and a
# fork's grey neck belong to their handles), public +1 (spatula); 0.15: +1 -1 (session 14).
COLOUR_CUT_REACH = 0.25
# Share of a thick section's points off its colour for the colour still to be followed: a folded canopy's strap and
# its ridges' shading are 13% of it (0.1 left its taper to the shaft), another's ridge shading 22% (0.2 did).
# Seeds 1-7 +1 at 0.2, +1 more at 0.25, none lost; public identical (sessions 20, 21).
SECTION_COLOUR_SPREAD = 0.25
# … unless what lies between the two cuts is narrower than this share of either side (a neck): seeds 1-3 +2 (the
# scoop's neck back with its grip), none lost; public identical (session 14).
NECK_SHARE = 0.8
NECK_REACH = 0.1  # share of the length either side of the stretch that it is compared with
OPEN_TOP_INNER = 0.6  # of the body's radius: points this far inside the rim are its inside or its lid …
OPEN_TOP_HEIGHT = 0.7  # … and below this share of the height, its inside: the top is open
OPEN_FAR_SHARE = 0.25  # of the points beyond the axis from the camera, low: the far wall's inside shows
COLOUR_GROW_STEPS = 6  # pixels a protrusion may grow into the body along its own colour
BAR_EDGE = 90.0  # horizontal Sobel response of a bar's edge (black on white steps reach ~1000)
BAR_EDGE_WEAK = 40.0  # … and of a blurred one (a 640×480 view: bars a pixel wide)
BAR_ALTERNATIONS = 3.5  # edges per 15 pixels of row: bars side by side (a stripe has two)
# Where a length rule cuts an elongated object (a handle's end at 0.3 of it), the edge may lie this share of the
# object's length off: the masks say so (PartMask.edge_px), and the scorer keeps grasps that far from parts to
# avoid where it can. Unseen seeds 1-3: +3 part selections, none lost; 0.25 gave the same (session 13).
EDGE_SHARE = 0.15
AMBIGUITY_MARGIN = 0.2  # runner-ups within this cost of the choice fit the request as well …
# … and look like it: the cost gap plus the largest log-ratio of their extents within this. One budget, not two
# caps: a twin seen in part (a wire whisk, a saw cut by the frame) fits the priors as well but measures up to 40%
# off. Seeds 1-3 (session 15, every rival pair logged): +3 look-alikes answered ambiguous, no new false alarm in
# clutter there or on the public suite; gap ≤ 0.2 and extents ≤ 0.3 as two caps missed those three.
LOOK_ALIKE_BUDGET = 0.5
# Twins that both fit the priors badly are look-alikes too (a cap on the choice's cost missed a pair of standing
# plungers, seed 1).
LABEL_BAND_CONTRAST = 20.0  # Lab distance (lightness halved) between a label's rows and the rest of the side
LABEL_MIN_SHARE = 0.2  # of the side's rows: a shorter band is a stripe, not a label (labels: 0.3-0.7)
LABEL_MIN_UNLIKE = 0.8  # share of a label's rows unlike the container's colour
LABEL_WIDE_SHARE = 0.6  # of the side's widest row: the rows a label may wrap
LABEL_SIDE_MARGIN = 0.05  # of the side's rows left above and below a label (the container shows round it)
LABEL_HEIGHT_SLACK = 0.03  # of the object's height: depth noise on a label's edge rows
LABEL_EDGE_SHARE = 0.15  # of a label's rows: its middle, without them at either end, gives its own colour
LABEL_SHADING = 10.0  # Lab distance (lightness halved): the least shading a container's colour is allowed
LABEL_PRINT_SLACK = 0.1  # share of a colour band's rows outside the printed rows that still counts as held by them
LABEL_COLUMN_REACH = 0.5  # of a label's rows: how far up or down a column it may grow past its band
LABEL_PRINT_REACH = 1.5  # printed rows up to this many times a colour band's hold it (its edge stripes, curving rows)
LIGHTNESS_HALF = np.array([0.5, 1.0, 1.0], np.float32)  # Lab weights: a label differs in hue more than in shading
BAR_DENSITY = 0.18  # share of an 11×5 window that is rising edge, and falling edge: many bars side by side


def _rule_kind(rule) -> str:
    return rule if isinstance(rule, str) else next(iter(rule))


def _step_along(tf: np.ndarray, value: np.ndarray, prior: float, bins: int = 20) -> float:
    """Where along the long axis the cross-section steps (a handle's end, a blade's start): the cut that
    best separates the profile's two sides, pulled towards the knowledge base's fraction `prior`."""
    edges = np.linspace(0, 1, bins + 1)
    profile = np.array([np.percentile(value[(tf >= lo) & (tf < hi)], 90) if ((tf >= lo) & (tf < hi)).sum() >= 3
                        else np.nan for lo, hi in zip(edges[:-1], edges[1:])])
    ok = ~np.isnan(profile)
    if ok.sum() < 6:
        return prior
    scale = max(float(np.nanmax(profile) - np.nanmin(profile)), 1e-6)
    best, best_score = prior, -np.inf
    for k in range(3, bins - 2):  # cuts between 15% and 85% of the length
        left, right = profile[:k][ok[:k]], profile[k:][ok[k:]]
        if len(left) < 2 or len(right) < 2:
            continue
        score = abs(left.mean() - right.mean()) / scale - STEP_PRIOR_WEIGHT * abs(edges[k] - prior)
        if score > best_score:
            best, best_score = float(edges[k]), score
    return best


def _bins_along(tf: np.ndarray, bins: int) -> tuple[np.ndarray, np.ndarray]:
    """Equal bins over 0..1 (a share of the length or height): their edges (bins + 1,) and each point's bin (N,),
    values outside taken by the end bins."""
    edges = np.linspace(0, 1, bins + 1)
    return edges, np.clip(np.digitize(tf, edges) - 1, 0, bins - 1)


def _colour_step(tf: np.ndarray, colour: np.ndarray, bins: int = 20) -> float | None:
    """Where along the long axis the colour changes from one to another (parts of two materials: a handle and a
    blade), as the cut that best splits the bins' median Lab colours in two (Otsu's criterion); None when the two
    sides differ by less than COLOUR_PART_CONTRAST or more than one bin looks like the other side's."""
    edges, which = _bins_along(tf, bins)
    filled = [b for b in range(bins) if (which == b).sum() >= 3]
    if len(filled) < 6:
        return None
    medians = np.array([np.median(colour[which == b], axis=0) for b in filled]) * LIGHTNESS_HALF
    best, best_score = None, 0.0
    for k in range(2, len(filled) - 1):  # two bins a side at least
        left, right = medians[:k], medians[k:]
        score = k * (len(filled) - k) * float(np.sum((left.mean(axis=0) - right.mean(axis=0)) ** 2))
        if score > best_score:
            best, best_score = k, score
    if best is None:
        return None
    left, right = np.median(medians[:best], axis=0), np.median(medians[best:], axis=0)
    if np.linalg.norm(left - right) < COLOUR_PART_CONTRAST:
        return None
    nearer_left = np.linalg.norm(medians - left, axis=1) < np.linalg.norm(medians - right, axis=1)
    strays = int((~nearer_left[:best]).sum() + nearer_left[best:].sum())
    return float(edges[filled[best]]) if strays <= 1 else None  # stripes are not two parts


def _bin_spreads(tf: np.ndarray, across: np.ndarray, bins: int) -> tuple[np.ndarray, np.ndarray]:
    """Bins along the length: their edges (bins + 1,) and each bin's own width across (90th - 10th percentile of
    the signed offset), NaN where it holds fewer than 3 points."""
    edges, which = _bins_along(tf, bins)
    spread = np.array([np.subtract(*np.percentile(across[which == k], [90, 10])) if (which == k).sum() >= 3
                       else np.nan for k in range(bins)])
    return edges, spread


def _neck_between(tf: np.ndarray, across: np.ndarray, a: float, b: float, bins: int = 20) -> bool:
    """Whether the stretch between cuts a and b along the length is narrower than what lies either side of it (a
    scoop's metal neck between its grip and bowl: it belongs with the grip, whatever its colour).
    across: (N,) signed offset across the long axis. Widths are each bin's own spread, not the distance from the
    axis: a bowl wider to one side tilts the axis off the neck, and the neck then reads as wide as the grip.
    Either side only within NECK_REACH of the stretch: an umbrella's straight grip between its crook and its
    shaft is no neck."""
    lo, hi = min(a, b), max(a, b)
    edges, spread = _bin_spreads(tf, across, bins)
    middle = (edges[:-1] + edges[1:]) / 2
    beside = ((middle >= lo) & (middle < hi), (middle < lo) & (middle >= lo - NECK_REACH),
              (middle >= hi) & (middle < hi + NECK_REACH))
    sides = [spread[m & ~np.isnan(spread)] for m in beside]
    if min(len(s) for s in sides) < 1:
        return False
    strip, before, after = (float(np.median(s)) for s in sides)
    return strip < NECK_SHARE * min(before, after)


def _open_top(radial: np.ndarray, radius: float, zf: np.ndarray, beyond: np.ndarray | None = None) -> bool:
    """Whether an upright body's top is open, seen from above: the points well inside its rim (OPEN_TOP_INNER of the
    radius) lie low in its height (its inside, a pan's bottom), where a lid would put them at its top; or, seen
    lower, the far wall's inside shows: points beyond the axis from the camera (`beyond`, (N,) bool), where a closed
    body shows only its top, lie low on OPEN_FAR_SHARE of them."""
    inner = radial < OPEN_TOP_INNER * radius
    if inner.sum() >= 20 and np.median(zf[inner]) < OPEN_TOP_HEIGHT:
        return True
    return bool(beyond is not None and beyond.sum() >= 20 and (zf[beyond] < OPEN_TOP_HEIGHT).mean() >= OPEN_FAR_SHARE)


def _beyond_axis(frame: Frame, world: np.ndarray, axis_xy: np.ndarray, radius: float) -> np.ndarray:
    """(N,) the points on the far side of an upright body's axis from the camera, by a third of its radius."""
    camera = frame.T_world_cam[:3, 3] if frame.T_world_cam is not None else np.zeros(3)
    toward = camera[:2] - axis_xy
    toward = toward / max(float(np.linalg.norm(toward)), 1e-9)
    return (world[:, :2] - axis_xy) @ toward < -radius / 3


def _fitting_colour_cut(zf: np.ndarray, colour: np.ndarray, frac: float) -> float | None:
    """The share of the height, from the top down, that a fitting of its own colour takes (a thermos's teal cap on a
    red flask): the colour step in the top 2 × `frac` + 0.05 of the height, where it lies above the knowledge base's
    share `frac`; None when the top shows no such step (one colour, or stripes). Never more than `frac`: below it
    the step is a label's top edge (a spray can's), not the fitting's."""
    lo = max(0.0, 1.0 - 2 * frac - 0.05)
    near = zf >= lo
    if near.sum() < 30:
        return None
    step = _colour_step((zf[near] - lo) / (1.0 - lo), colour[near], bins=40)
    if step is None:
        return None
    share = 1.0 - (lo + step * (1.0 - lo))
    return share if 0.0 < share < frac else None


def _fit_circle(xy: np.ndarray) -> tuple[np.ndarray, float]:
    """Centre (2,) and radius of the circle x² + y² + D x + E y + F = 0 fitted to the points (least squares)."""
    sol, *_ = np.linalg.lstsq(np.c_[xy, np.ones(len(xy))], -(xy ** 2).sum(axis=1), rcond=None)
    centre = -sol[:2] / 2
    return centre, float(np.sqrt(max(float(centre @ centre - sol[2]), 0.0)))


def _consensus_circle(xy: np.ndarray, tolerance: float = CIRCLE_INLIER, tries: int = 256,
                      scored: int = 2000) -> tuple[np.ndarray, float]:
    """Centre (2,) and radius of the circle the most points lie within `tolerance` of, among circles through
    random triples (seeded: the same points give the same circle), refitted on those points: a least-squares fit to
    all of them is pulled off by what is not on the circle (a handle joined to a rim)."""
    if len(xy) < 3:
        return (xy.mean(axis=0) if len(xy) else np.zeros(2)), 0.0
    rng = np.random.default_rng(0)
    sample = xy[rng.choice(len(xy), min(len(xy), scored), replace=False)]
    a, b, c = (xy[rng.integers(0, len(xy), tries)] for _ in range(3))
    d = 2 * (a[:, 0] * (b[:, 1] - c[:, 1]) + b[:, 0] * (c[:, 1] - a[:, 1]) + c[:, 0] * (a[:, 1] - b[:, 1]))
    sa, sb, sc = ((p * p).sum(axis=1) for p in (a, b, c))
    with np.errstate(divide="ignore", invalid="ignore"):  # collinear triples: no circle, dropped below
        centres = np.c_[sa * (b[:, 1] - c[:, 1]) + sb * (c[:, 1] - a[:, 1]) + sc * (a[:, 1] - b[:, 1]),
                        sa * (c[:, 0] - b[:, 0]) + sb * (a[:, 0] - c[:, 0]) + sc * (b[:, 0] - a[:, 0])] / d[:, None]
    radii = np.linalg.norm(a - centres, axis=1)
    ok = np.isfinite(radii) & (radii > 0) & (radii < CIRCLE_MAX_RADIUS)
    if not ok.any():
        return _fit_circle(xy)
    centres, radii = centres[ok], radii[ok]
    off = np.abs(np.linalg.norm(sample[None] - centres[:, None], axis=2) - radii[:, None])
    best = int((off < tolerance).sum(axis=1).argmax())
    on = np.abs(np.linalg.norm(xy - centres[best], axis=1) - radii[best]) < tolerance
    return _fit_circle(xy[on]) if on.sum() >= 3 else (centres[best], float(radii[best]))


def _inside_outline(world: np.ndarray, within: np.ndarray, frac: float, cell: float = 0.004) -> np.ndarray:
    """(N,) bool: the points of `within` farther inside its outline on the table than `frac` of its deepest point's
    depth: a racket's string bed inside its frame. The outline is that of the part's footprint (cells of `cell`
    metres in x, y, closed, holes filled: the gaps between strings), its piece holding the deepest point only, so a
    stray piece beside it changes nothing."""
    out = np.zeros(len(world), bool)
    if within.sum() < 30:
        return out
    cells, _, shape = grid_cells(world[within, :2], cell)
    footprint = np.zeros(shape, np.uint8)
    footprint[cells[:, 1], cells[:, 0]] = 1
    footprint = cv2.morphologyEx(footprint, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
    outside = footprint.copy()
    cv2.floodFill(outside, None, (0, 0), 2)  # the border is clear of the part by construction
    filled = (outside != 2).astype(np.uint8)
    depth_map = cv2.distanceTransform(filled, cv2.DIST_L2, 5)
    _, piece = cv2.connectedComponents(filled)
    main = piece == piece.flat[int(depth_map.argmax())]  # the footprint's piece holding its deepest point
    depth = np.where(main, depth_map, 0.0)[cells[:, 1], cells[:, 0]]
    out[np.nonzero(within)[0][depth > max(frac * depth.max(), 2.0)]] = True  # a line has no inside
    return out


def _angular_span(angles: np.ndarray) -> float:
    """Radians of the smallest arc that holds every angle (2π less the widest gap between neighbours)."""
    a = np.sort(np.mod(angles, 2 * np.pi))
    if len(a) < 2:
        return 0.0
    gaps = np.diff(np.r_[a, a[0] + 2 * np.pi])
    return float(2 * np.pi - gaps.max())


def _walls_round(radial: np.ndarray, radius: float, zf: np.ndarray, angle: np.ndarray) -> bool:
    """Whether the body's wall, below its top (a shoulder's ring seen from above goes round any body), lies on the
    fitted circle all round the axis: a pan seen from above, whose fit then holds whatever its width across the view
    says (that width, from the thick part of a ring, is off). radial, zf, angle (N,): each point's distance from the
    axis, share of the height and angle round it. Most of the points at those heights lie on the circle: a teddy
    bear's arms and legs crossing a circle fitted to its body go round it too."""
    band = (zf >= MIDDLE_HEIGHTS[0]) & (zf <= WALL_ROUND_TOP)
    on_wall = (np.abs(radial - radius) < WALL_BAND * radius) & band
    return (on_wall.sum() >= max(RIM_MIN_POINTS, WALL_ROUND_SHARE * band.sum())
            and _angular_span(angle[on_wall]) >= WALL_ROUND_SPAN)


def _pieces(points: np.ndarray, link: float) -> np.ndarray:
    """(N,) the piece of each point: points joined through chains of neighbours within `link` metres."""
    import scipy.sparse as sparse
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree
    pairs = cKDTree(points).query_pairs(link, output_type="ndarray")
    graph = sparse.coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(points),) * 2)
    return connected_components(graph, directed=False)[1]


def _attached(world: np.ndarray, part: np.ndarray, candidates: np.ndarray, reach: float = 0.008,
              hops: int = 10) -> np.ndarray:
    """Candidate points joined to `part` through chains of up to `hops` neighbours within `reach` (hysteresis: a
    handle keeps the stretch where it meets the body, just inside the stricter protrusion margin)."""
    from scipy.spatial import cKDTree
    idx = np.nonzero(candidates)[0]
    out = np.zeros(len(world), bool)
    if len(idx) == 0:
        return out
    tree = cKDTree(world[idx])
    frontier = world[part]
    taken = np.zeros(len(idx), bool)
    for _ in range(hops):
        hits = {j for js in tree.query_ball_point(frontier, reach) for j in js}
        new = np.array(sorted(j for j in hits if not taken[j]), int)
        if len(new) == 0:
            break
        taken[new] = True
        frontier = world[idx[new]]
    out[idx[taken]] = True
    return out


def _grown(mask: np.ndarray, steps: int) -> np.ndarray:
    """`mask` grown by `steps` pixels (8-connected)."""
    return cv2.dilate(mask.astype(np.uint8), np.ones((3, 3), np.uint8), iterations=steps) > 0


def complete_silhouette(mask: np.ndarray, lab: np.ndarray, table: np.ndarray,
                        others: np.ndarray) -> np.ndarray:
    """Grow the clustered object mask over the pixels clustering misses (edges without a depth reading, the
    low rim of flat objects near the table) where their colour is not the table's. Other objects stay out;
    so do shadows without depth that look like the table (a grasp there would be behind the object).
    lab: the frame in CIE Lab, float32 (`_lab`)."""
    around = _grown(mask, 12) & ~_grown(mask, 4) & table
    if around.sum() > 20:  # read only where the silhouette can grow: its box and COMPLETION_STEPS around it
        box = _box(mask, COMPLETION_STEPS)
        not_table = np.zeros(mask.shape, bool)
        not_table[box] = _colour_distance(lab[box], np.median(lab[around], axis=0)) > COMPLETION_TABLE_DISTANCE
    else:
        not_table = ~table
    out = mask.copy()
    for _ in range(COMPLETION_STEPS):
        ring = _grown(out, 1) & ~out & ~others
        add = ring & not_table
        if not add.any():
            break
        out |= add
    return out


def flat_extension(mask: np.ndarray, rgb: np.ndarray, table: np.ndarray, others: np.ndarray) -> np.ndarray:
    """Pixels on the support, joined to the object's mask, whose colour is not the table's even in shadow
    (parts lying flat). A region that would grow the object more than FLAT_MAX_GROWTH times is left out (the
    table's own pattern)."""
    around = _grown(mask, 40) & ~_grown(mask, 4) & table
    if around.sum() < 50:
        return np.zeros_like(mask)
    colour = rgb.astype(np.float32) + 1.0
    brightness = colour[..., 0] + colour[..., 1] + colour[..., 2]  # colour.sum(axis=2), the same floats, faster
    chromaticity = colour / brightness[..., None]
    # The median chromaticity (the ring may cross a flat part, a tong's lower arm beside the upper one) and the
    # lit table's brightness (the ring may lie mostly in the object's shadow).
    ref_chromaticity, ref_brightness = np.median(chromaticity[around], axis=0), np.percentile(brightness[around], 75)
    ratio = brightness / ref_brightness
    odd = ((_colour_distance(chromaticity, ref_chromaticity) > FLAT_CHROMATICITY)
           & (brightness >= FLAT_MIN_BRIGHTNESS)) | (ratio < FLAT_BRIGHTNESS[0]) | (ratio > FLAT_BRIGHTNESS[1])
    candidates = (table & odd & ~others & ~mask).astype(np.uint8)
    return _touching_components(candidates, _grown(mask, 2), MIN_PART_PIXELS, FLAT_MAX_GROWTH * mask.sum())


def _touching_components(candidates: np.ndarray, near: np.ndarray, min_area: float, max_area: float) -> np.ndarray:
    """The 8-connected components of `candidates` that reach into `near`, of min_area to max_area pixels."""
    _, comp, stats, _ = cv2.connectedComponentsWithStats(candidates.astype(np.uint8), connectivity=8)
    touching = np.unique(comp[near & (comp > 0)])
    keep = [c for c in touching if min_area <= stats[c, cv2.CC_STAT_AREA] <= max_area]
    return np.isin(comp, keep) if keep else np.zeros(candidates.shape, bool)


def raised_flat(mask: np.ndarray, top, table: np.ndarray, others: np.ndarray) -> np.ndarray:
    """Pixels joined to the object's mask whose height above the support, median-filtered over 5×5 lifted points,
    is FLAT_RAISED_M or more (parts lying flat, 2-5 mm thick: a pizza wheel, a tong's lower arm, a fork's tines):
    too low for clustering and for one point's height, with the plane's noise ~1.5 mm, but not for an area's; steel
    on a grey table has no colour of its own either. top: the frame's Tabletop."""
    H, W = mask.shape
    step = top.stride
    grid = np.zeros(((H + step - 1) // step, (W + step - 1) // step), np.float32)  # one cell per lifted pixel
    seen = ~np.isnan(top.height)
    grid[top.pixels[seen, 1] // step, top.pixels[seen, 0] // step] = np.clip(top.height[seen], -0.05, 0.05)
    median = cv2.medianBlur(grid, 5)
    cells = lambda m: m[::step, ::step][:grid.shape[0], :grid.shape[1]]
    raised = (median >= FLAT_RAISED_M) & cells(table & ~others & ~mask)
    joined = _touching_components(raised, cells(_grown(mask, 2 * step)), MIN_PART_PIXELS / step ** 2,
                                  FLAT_MAX_GROWTH * mask.sum() / step ** 2)
    full = np.repeat(np.repeat(joined, step, axis=0), step, axis=1)[:H, :W]
    return full & table & ~others & ~mask


def _from_typical(value: float, bounds: tuple[float, float]) -> float:
    """Log-distance from the range's geometric middle: among clusters inside the range, the typical one wins."""
    return abs(float(np.log(max(value, 1e-3) / np.sqrt(bounds[0] * bounds[1]))))


def _range_cost(value: float, lo: float, hi: float, under_weight: float = 1.0) -> float:
    """0 inside [lo, hi], else the log-distance to the range (scaled by under_weight below it)."""
    value = max(value, 1e-3)
    if value < lo:
        return under_weight * float(np.log(lo / value))
    return float(np.log(value / hi)) if value > hi else 0.0


def _size_cost(info: ObjectInfo, lo: np.ndarray, hi: np.ndarray, n: int) -> float:
    """How badly points spanning the box [lo, hi] (z: height above the support) miss the object's footprint and
    height priors. The height is the top's: seen from above, the sides are hidden."""
    extent = hi - lo
    footprint, height = float(np.hypot(extent[0], extent[1])), float(hi[2])
    # Occlusion hides footprint, so a small one costs half; height is seen whole more often.
    return (_range_cost(footprint, *info.footprint_m, under_weight=0.5) + _range_cost(height, *info.height_m)
            + TYPICAL_WEIGHT * (_from_typical(footprint, info.footprint_m) + _from_typical(height, info.height_m))
            - 0.02 * np.log(n))  # prefer well-observed clusters among equals


def _colour_cost(share: float) -> float:
    return COLOUR_WEIGHT * (1.0 - min(1.0, share / 0.5))  # half the pixels that colour is a full match


@dataclass
class TargetChoice:
    members: list[int]  # cluster ids of the chosen object
    margin: float  # cost gap to the best disjoint runner-up (3.0 when there is none): a confidence cue
    rivals: list[tuple[float, list[int]]]  # (cost, members) of disjoint candidates, best first, the choice first


def choose_target(info: ObjectInfo | None, labels: np.ndarray, world: np.ndarray, rgb: np.ndarray,
                  pixels: np.ndarray, colours: tuple[str, ...] = (), hint: np.ndarray | None = None,
                  range_m: np.ndarray | None = None) -> TargetChoice | None:
    """The clusters that make up the requested object, the cost gap to the runner-up and the disjoint
    candidates; None when the task names a colour no cluster has (that object is not here), or when a hint
    covers no cluster.

    world: (N,3) metres, x and y on the table, z the height above the support.
    hint: (H,W) float, the hint's region (0 outside): with a hint the object is the cluster the hint covers most
    (none covered: the cluster whose outline in the image encloses it, a click inside a pan) grown by its
    fragments like any other candidate.

    Cost: how badly a cluster misses the object's footprint and height priors, plus the colour the task
    names. An object cut in pieces by an occluder comes out as nearby clusters (within REJOIN_GAP_M): each
    cluster is tried as the seed of a candidate that takes in neighbours while that lowers the cost by
    REJOIN_GAIN, so that fragments compete as the object they belong to, not piece by piece. With `range_m` (N,)
    (each point's distance along the camera's axis) clusters farther apart, up to OCCLUDED_GAP_M, are neighbours
    too where what lies between them in the image is another cluster nearer the camera (the occluder); such pieces
    of one colour join as touching ones do (a handle beyond the bottle in front of its teapot).
    (Whether parts stick out, e.g. a handle, was tried as a further cue: occlusion made it noisier than useful.)"""
    from scipy.spatial import cKDTree

    from ovalgrasp.colours import colour_share
    ids = [int(i) for i in np.unique(labels[labels >= 0])]  # the objects' points only: a sort of every point cost 5 ms
    members_of = {i: labels == i for i in ids}
    points = {i: world[members_of[i]] for i in ids}
    shares = {i: np.zeros(len(colours)) for i in ids}
    if colours:
        for i in ids:
            mask = np.zeros(rgb.shape[:2], bool)
            pix = pixels[members_of[i]]
            mask[pix[:, 1], pix[:, 0]] = True
            shares[i] = np.array([colour_share(rgb, mask, c) for c in colours])
        if max(float(shares[i].min()) for i in ids) <= MIN_COLOUR_SHARE:
            return None
    lo = {i: points[i].min(axis=0) for i in ids}
    hi = {i: points[i].max(axis=0) for i in ids}

    def cost(members: list[int]) -> float:
        n = sum(len(points[i]) for i in members)
        if info is None:  # unknown object: the best-observed cluster (of the colour named)
            c = -0.01 * np.log(n)
        else:
            c = _size_cost(info, np.min([lo[i] for i in members], axis=0), np.max([hi[i] for i in members], axis=0), n)
        if colours:
            share = sum(len(points[i]) * shares[i] for i in members) / n
            c += _colour_cost(float(share.min()))
        return c

    hinted = None if hint is None else _hinted_cluster(hint, ids, members_of, pixels, world)
    if hint is not None and hinted is None:
        return None
    alone = {i: cost([i]) for i in ids}
    if info is None:  # no priors to join fragments by
        seeds = [hinted] if hinted is not None else ids
        ranked = sorted(seeds, key=alone.get) + sorted(set(ids) - set(seeds), key=alone.get)
        rivals = [(alone[i], [i]) for i in ranked]
        return TargetChoice([ranked[0]], (alone[ranked[1]] - alone[ranked[0]]) if len(ranked) > 1 else 3.0, rivals)
    trees = {i: cKDTree(points[i][::4, :2]) for i in ids}
    near = {i: set() for i in ids}
    touching = set()  # pairs of clusters whose points touch in 3D: one object split where it is thin (a rim)
    solid = {}  # each cluster's 3D KD-tree, built when a first neighbour needs it
    every = None  # all points' pixels, indexed once the first pair needs them
    colour = None  # each cluster's median Lab colour, once a hidden pair needs it
    for k, i in enumerate(ids):
        for j in ids[k + 1:]:  # the gap is symmetric: each pair once
            gap = trees[i].query(points[j][::4, :2], distance_upper_bound=OCCLUDED_GAP_M)[0].min()
            touch = False
            if gap <= REJOIN_GAP_M:
                if i not in solid:
                    solid[i] = cKDTree(points[i])
                touch = solid[i].query(points[j], distance_upper_bound=TOUCH_GAP_M)[0].min() <= TOUCH_GAP_M
            hidden = False
            if not touch and gap <= OCCLUDED_GAP_M and range_m is not None:
                every = every if every is not None else cKDTree(pixels.astype(np.float32))
                hidden = _hidden_between(i, j, labels, pixels, range_m, every)
            if gap <= REJOIN_GAP_M or hidden:
                near[i].add(j)
                near[j].add(i)
            if hidden:
                colour = colour if colour is not None else _cluster_colours(rgb, pixels, members_of)
                touch = _shaded_distance(colour[i], colour[j]) < SHADED_CONTRAST
            if touch:
                touching |= {(i, j), (j, i)}
    candidates = []
    for seed in ids:
        members, best = [seed], alone[seed]
        grown = True
        while grown:
            grown = False
            for j in sorted(set().union(*(near[m] for m in members)) - set(members), key=alone.get):
                joined = cost(members + [j])
                touches = any((m, j) in touching for m in members)
                if joined < best + (REJOIN_GAIN if touches else -REJOIN_GAIN):
                    members, best, grown = members + [j], joined, True
                    break
        candidates.append((best, members))
    candidates.sort(key=lambda c: c[0])
    if hinted is not None:  # the hint decides; nothing competes
        # Growth is greedy, so the hinted cluster's own candidate can stop short of the object a fragment's
        # candidate reaches through it (an umbrella's crook tip takes in the canopy; the canopy alone stops). A
        # candidate grown from elsewhere counts where the hinted cluster is its largest member: a larger one is
        # another object that took the hinted one in (a plunger joined to the box beside it).
        size = {i: len(points[i]) for i in ids}
        best_cost, chosen = next(c for c in candidates if c[1][0] == hinted or (
            hinted in c[1] and all(size[hinted] >= size[m] for m in c[1])))
        return TargetChoice(chosen, 3.0, [(best_cost, chosen)])
    best_cost, chosen = candidates[0]
    disjoint = [(best_cost, chosen)]
    for c, m in candidates[1:]:
        if not any(set(m) & set(k) for _, k in disjoint):
            disjoint.append((c, m))
    return TargetChoice(chosen, (disjoint[1][0] - best_cost) if len(disjoint) > 1 else 3.0, disjoint)


def _hinted_cluster(hint: np.ndarray, ids: list[int], members_of: dict, pixels: np.ndarray,
                    world: np.ndarray) -> int | None:
    """The cluster the hint covers most; where it covers none (a click on a pan's floor, too low to cluster), the
    one whose convex outline in the image holds most of it (the innermost of those holding about as much); where no
    outline holds any (a click on a fork's tines, lying flat beyond its handle's end), the cluster nearest the
    clicked points on the table, within HINT_REACH_M; else None. pixels, world: (N,2), (N,≥2) every lifted point."""
    cover = {i: float(hint[pixels[members_of[i], 1], pixels[members_of[i], 0]].sum()) for i in ids}
    if max(cover.values()) > 0:
        return max(ids, key=cover.get)
    area = {}
    for i in ids:
        outline = np.zeros(hint.shape, np.uint8)
        cv2.fillConvexPoly(outline, cv2.convexHull(pixels[members_of[i]].astype(np.int32)), 1)
        cover[i], area[i] = float(hint[outline > 0].sum()), int(outline.sum())
    most = max(cover.values())
    if most > 0:
        return min((i for i in ids if cover[i] >= 0.5 * most), key=area.get)
    clicked = world[hint[pixels[:, 1], pixels[:, 0]] > 0, :2]
    if not len(clicked):
        return None
    from scipy.spatial import cKDTree
    gap = {i: float(cKDTree(world[members_of[i], :2]).query(clicked)[0].min()) for i in ids}
    nearest = min(ids, key=gap.get)
    return nearest if gap[nearest] <= HINT_REACH_M else None


def _cluster_colours(rgb: np.ndarray, pixels: np.ndarray, members_of: dict) -> dict[int, np.ndarray]:
    """Each cluster's median CIE Lab colour, converting its pixels only (the frame's Lab image is made later, for
    the chosen object's parts)."""
    return {i: np.median(_lab(rgb[pixels[m, 1], pixels[m, 0]][None])[0], axis=0) for i, m in members_of.items()}


def _shaded_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Lab distance with lightness at SHADE_WEIGHT: one surface in light and in shade stays one colour."""
    return float(np.linalg.norm((a - b) * (SHADE_WEIGHT, 1.0, 1.0)))


def _hidden_between(i: int, j: int, labels: np.ndarray, pixels: np.ndarray, range_m: np.ndarray, every) -> bool:
    """Whether, in the image, the stretch between clusters i and j (from their closest pixels) lies mostly on
    points of other clusters nearer the camera than both: one object seen on either side of an occluder.
    every: a cKDTree over all of `pixels` (one per frame, shared by the pairs)."""
    from scipy.spatial import cKDTree
    pi, pj = pixels[labels == i].astype(np.float32), pixels[labels == j].astype(np.float32)
    d, k = cKDTree(pi[::2]).query(pj[::2])
    a, b = pi[::2][k[np.argmin(d)]], pj[::2][np.argmin(d)]
    steps = int(np.linalg.norm(b - a))
    if steps < 4:
        return False
    between = a + (b - a) * np.linspace(0.15, 0.85, max(steps // 2, 3))[:, None]
    dist, idx = every.query(between)
    ends = min(float(np.median(range_m[labels == i])), float(np.median(range_m[labels == j])))
    occluding = (dist <= 3) & (labels[idx] >= 0) & (labels[idx] != i) & (labels[idx] != j) & (range_m[idx] < ends)
    return bool(occluding.mean() >= HIDDEN_SHARE)


def _principal_spans(xy: np.ndarray) -> np.ndarray:
    """(2,) spans of 2-D points along their principal axes, longest first (2nd to 98th percentile)."""
    xy = xy - xy.mean(axis=0)
    _, _, vt = np.linalg.svd(xy, full_matrices=False)
    lo, hi = np.percentile(xy @ vt.T, [2, 98], axis=0)
    return hi - lo


def _extent(points: np.ndarray) -> np.ndarray:
    """(3,) metres: an object's length and width on the table (principal axes) and its height (z: height above
    the support, so the top's height)."""
    if len(points) < 3:
        return np.full(3, 1e-3)
    return np.maximum(np.r_[_principal_spans(points[:, :2]), np.percentile(points[:, 2], 98)], 1e-3)


def _shape_difference(a: np.ndarray, b: np.ndarray) -> float:
    """Largest log-ratio between two extents: 0 for twins, 0.2 ≈ 20% apart in some dimension."""
    return float(np.abs(np.log(a / b)).max())


def look_alike(cost_gap: float, chosen_extent: np.ndarray, rival_extent: np.ndarray) -> bool:
    """Whether a runner-up `cost_gap` behind the choice, of that extent (_extent), is one more of what was asked
    for: it fits the priors nearly as well and, gap and shape difference together, looks like it."""
    return (cost_gap <= AMBIGUITY_MARGIN
            and cost_gap + _shape_difference(chosen_extent, rival_extent) <= LOOK_ALIKE_BUDGET)


def _local_contrast(gray: np.ndarray) -> np.ndarray:
    """Standard deviation of grey levels in a 7×7 window (print), (H,W) float32."""
    g = gray.astype(np.float32)
    mean = cv2.blur(g, (7, 7))
    return np.sqrt(np.maximum(cv2.blur(g * g, (7, 7)) - mean * mean, 0))


def _opencv_codes(rgb: np.ndarray) -> list[np.ndarray]:
    """Quadrilaterals (4,2) of the barcodes and QR codes OpenCV's detectors localise (large, sharp codes)."""
    bgr = cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)
    quads = []
    for detector in (cv2.barcode.BarcodeDetector(), cv2.QRCodeDetector()):
        try:
            ok, points = detector.detectMulti(bgr)
        except cv2.error:
            continue
        if ok and points is not None:
            quads += [q.reshape(4, 2) for q in np.asarray(points, np.float32).reshape(-1, 4, 2)]
    return quads


def _edge_alternations(gray: np.ndarray, gx: np.ndarray) -> np.ndarray:
    """(H,W) float32: the vertical edges (peaks of the horizontal gradient above BAR_EDGE_WEAK, where it outweighs
    the vertical one) per 15 pixels of row, averaged over 7 rows. Bars side by side give one per edge; a stripe
    gives two; print's strokes run both ways."""
    gy = cv2.Sobel(gray.astype(np.float32), cv2.CV_32F, 0, 1, ksize=3)
    a = np.abs(gx)
    peaks = (a > BAR_EDGE_WEAK) & (a >= np.roll(a, 1, axis=1)) & (a > np.roll(a, -1, axis=1))
    along = cv2.blur(a, (15, 7)) > 2 * cv2.blur(np.abs(gy), (15, 7))
    return cv2.blur(peaks.astype(np.float32), (15, 7)) * 15 * along


def _code_mask(rgb: np.ndarray, gray: np.ndarray, obj_mask: np.ndarray) -> np.ndarray:
    """The object's barcode or QR code: where OpenCV's detectors localise one on the object; else (codes too
    small for them, as at 640×480 from a robot's head) the densest run of bars: rising and falling
    black-white edges close together, filled to their enclosing rectangle; where that run is no row of many bars
    (a stripe between two edges) or none is sharp, the largest patch of many weak edges side by side
    (`_edge_alternations`)."""
    on_object = []
    for quad in _opencv_codes(rgb):
        area = np.zeros(obj_mask.shape, np.uint8)
        cv2.fillConvexPoly(area, np.round(quad).astype(np.int32), 1)
        area = area > 0
        if area.any() and (area & obj_mask).sum() >= 0.5 * area.sum():
            on_object.append(area)
    if on_object:
        return np.any(on_object, axis=0) & obj_mask
    gx = cv2.Sobel(gray.astype(np.float32), cv2.CV_32F, 1, 0, ksize=3)
    rising = cv2.blur((gx > BAR_EDGE).astype(np.float32), (11, 5))
    falling = cv2.blur((gx < -BAR_EDGE).astype(np.float32), (11, 5))
    inner = cv2.erode(obj_mask.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
    alternations = _edge_alternations(gray, gx)
    patch = lambda m: _largest_component(cv2.morphologyEx(m.astype(np.uint8), cv2.MORPH_CLOSE,
                                                          np.ones((5, 5), np.uint8)) > 0)
    bars = patch((np.minimum(rising, falling) >= BAR_DENSITY) & inner)
    if bars.sum() < MIN_PART_PIXELS or np.median(alternations[bars]) < BAR_ALTERNATIONS:
        # No run of sharp bars, or one that is a single stripe (a carton's side face between two edges): where the
        # most bar edges lie side by side, blurred as a code is at 640×480 from a robot's head.
        bars = patch((alternations >= BAR_ALTERNATIONS) & inner)
        if bars.sum() < MIN_PART_PIXELS:
            return np.zeros_like(obj_mask)
    ys, xs = np.nonzero(bars)
    box = cv2.boxPoints(cv2.minAreaRect(np.c_[xs, ys].astype(np.float32)))
    out = np.zeros(obj_mask.shape, np.uint8)
    cv2.fillConvexPoly(out, np.round(box).astype(np.int32), 1)
    return (out > 0) & obj_mask


def _colour_band(lab: np.ndarray, side: np.ndarray) -> np.ndarray | None:
    """The image rows of a label wrapped round an upright side: the run of its wide rows whose colour best sets it
    apart (Otsu's criterion over contiguous runs, on each row's median colour), with the container showing above and
    below it, alike, and both unlike the run by LABEL_BAND_CONTRAST; None when no run is. Lightness counts half:
    light falling from above brightens a plain side's upper rows."""
    width = side.sum(axis=1)
    rows = np.nonzero(width >= max(3, LABEL_WIDE_SHARE * width.max()))[0]  # not a neck's, a cap's or a rim's rows
    flags = np.zeros(side.shape[0], bool)
    n = len(rows)
    if n < 20:
        return None
    colour = np.array([np.median(lab[r][side[r]], axis=0) for r in rows]) * LIGHTNESS_HALF
    total, cumulative = colour.sum(axis=0), np.r_[np.zeros((1, 3)), np.cumsum(colour, axis=0)]
    margin, shortest = max(1, int(LABEL_SIDE_MARGIN * n)), max(2, int(LABEL_MIN_SHARE * n))
    best, best_score = None, 0.0
    for i in range(margin, n - margin - shortest + 1):
        j = np.arange(i + shortest, n - margin + 1)
        k = (j - i)[:, None]
        inside = (cumulative[j] - cumulative[i]) / k
        outside = (total - (cumulative[j] - cumulative[i])) / (n - k)
        above, below = cumulative[i] / i, (total - cumulative[j]) / (n - j)[:, None]
        unlike = np.minimum(np.linalg.norm(inside - above, axis=1), np.linalg.norm(inside - below, axis=1))
        score = (k[:, 0] * (n - k[:, 0]) / n ** 2) * np.linalg.norm(inside - outside, axis=1) ** 2
        # The container shows above and below it, alike, and both unlike the label.
        score[(unlike < LABEL_BAND_CONTRAST) | (np.linalg.norm(above - below, axis=1) >= LABEL_BAND_CONTRAST)] = 0.0
        a = int(np.argmax(score))
        if score[a] > best_score:
            best, best_score = (i, int(j[a])), float(score[a])
    if best is None:
        return None
    i, j = best
    container = np.r_[colour[:i], colour[j:]].mean(axis=0)
    if (np.linalg.norm(colour[i:j] - container, axis=1) >= LABEL_BAND_CONTRAST).mean() < LABEL_MIN_UNLIKE:
        return None  # a stripe padded out with the container's rows to the shortest label
    # A label of several colours (a red band between teal stripes): the best-set-apart run may be one of them; the
    # label goes on through the rows next to it that are unlike the container (the median of the rest: most of it).
    container = np.median(np.r_[colour[:i], colour[j:]], axis=0)
    unlike = np.linalg.norm(colour - container, axis=1) >= LABEL_BAND_CONTRAST
    while i > 0 and unlike[i - 1]:
        i -= 1
    while j < n and unlike[j]:
        j += 1
    flags[rows[i]:rows[j - 1] + 1] = True
    return flags


def _shows_label(contrast: np.ndarray, lab: np.ndarray, mask: np.ndarray) -> bool:
    """Whether an object's mask shows a label round its side: a band of print (`contrast`: _local_contrast of the
    frame) or of its own colour over at least LABEL_MIN_SHARE of its rows (a lighter test than
    GeometricSegmenter._visual_parts', which knows the object's end faces)."""
    inner = cv2.erode(mask.astype(np.uint8), np.ones((9, 9), np.uint8)) > 0
    rows = np.nonzero(inner.any(axis=1))[0]
    if len(rows) < 20:
        return False
    printed = _printed_rows(contrast, inner, mask)
    return bool(printed.sum() >= LABEL_MIN_SHARE * len(rows) or _colour_band(lab, inner) is not None)


def _printed_rows(contrast: np.ndarray, away: np.ndarray, obj_mask: np.ndarray) -> np.ndarray:
    """(H,) the longest run of rows where print (local contrast) covers a quarter of the object's widest row, inside
    `away` (the side away from the silhouette's edges, which are contrast, not print)."""
    rows = (away & (contrast > 12)).sum(axis=1) >= max(3, 0.25 * obj_mask.sum(axis=1).max())
    return _longest_run(rows, max_gap=10)


def _label_heights(band: np.ndarray, height_image: np.ndarray, edge_rows: int = 3) -> np.ndarray:
    """A label's rows less what lies above or below it: seen from above, its edges are ellipses, so the container's
    shoulder shows in its first rows and its foot in its last. Where the first rows reach the silhouette's sides the
    label is at its top edge; pixels higher than that (their share of the object's height, LABEL_HEIGHT_SLACK
    allowed) are the shoulder; likewise below its bottom edge, the foot. Pixels with no height stay."""
    rows = np.nonzero(band.any(axis=1))[0]
    if len(rows) < 4 * edge_rows:
        return band
    first = height_image[rows[:edge_rows]][band[rows[:edge_rows]]]
    last = height_image[rows[-edge_rows:]][band[rows[-edge_rows:]]]
    first, last = first[np.isfinite(first)], last[np.isfinite(last)]
    if len(first) < 5 or len(last) < 5:
        return band
    top, bottom = np.percentile(first, 10), np.percentile(last, 90)
    if top <= bottom:
        return band
    with np.errstate(invalid="ignore"):
        off = (height_image > top + LABEL_HEIGHT_SLACK) | (height_image < bottom - LABEL_HEIGHT_SLACK)
    return band & ~off


def _bump(world: np.ndarray, zf: np.ndarray, frac: float) -> np.ndarray:
    """(N,) the points of the highest compact bump within the top `frac` of the height: what stands BUMP_HEIGHT out
    of a plane fitted to its surroundings (BUMP_RING away) and is round (a cap on a carton's sloping top; a box's
    edges and a gable's ridge stand out too, but are long and thin). None found: all False."""
    import scipy.sparse as sparse
    from scipy.spatial import cKDTree
    out = np.zeros(len(world), bool)
    upper = np.nonzero(zf >= 1 - frac)[0]
    if len(upper) < 50:
        return out
    first, voxel = voxel_groups(world[upper], BUMP_VOXEL)
    q = world[upper][first]
    if len(q) < 4 * BUMP_MIN_VOXELS:
        return out
    tree = cKDTree(q)
    pairs = tree.sparse_distance_matrix(tree, BUMP_RING[1], output_type="coo_matrix")
    ring = pairs.data > BUMP_RING[0]
    adjacency = sparse.csr_matrix((np.ones(int(ring.sum())), (pairs.row[ring], pairs.col[ring])), shape=(len(q),) * 2)
    count = np.asarray(adjacency.sum(axis=1)).ravel()
    moments = adjacency @ np.c_[q, q[:, [0, 0, 0, 1, 1, 2]] * q[:, [0, 1, 2, 1, 2, 2]]]
    mean = moments[:, :3] / np.maximum(count, 1)[:, None]
    second = moments[:, 3:] / np.maximum(count, 1)[:, None]
    cov = np.empty((len(q), 3, 3))
    for k, (i, j) in enumerate(((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))):
        cov[:, i, j] = cov[:, j, i] = second[:, k] - mean[:, i] * mean[:, j]
    normal = np.linalg.eigh(cov)[1][:, :, 0]  # the ring's plane: its least-spread direction
    outward = np.einsum("ij,ij->i", normal, mean - q.mean(axis=0)) < 0
    normal[outward] *= -1  # away from the object's middle
    standing = (np.einsum("ij,ij->i", q - mean, normal) > BUMP_HEIGHT) & (count >= 10)
    idx = np.nonzero(standing)[0]
    if len(idx) < BUMP_MIN_VOXELS:
        return out
    piece = _pieces(q[idx], 2.1 * BUMP_VOXEL)
    best, best_top = None, -np.inf
    for p in np.unique(piece):
        members = idx[piece == p]
        if len(members) < BUMP_MIN_VOXELS:
            continue
        spread = np.sqrt(np.maximum(np.linalg.eigvalsh(np.cov(q[members].T)), 0))[::-1]
        if spread[0] > BUMP_MAX_SPREAD or spread[0] > BUMP_ROUND * max(spread[1], 1e-6):
            continue
        top = float(q[members, 2].max())
        if top > best_top:
            best, best_top = members, top
    if best is None:
        return out
    out[upper[np.isin(voxel, best)]] = True
    return out


def _container_at_edges(label: np.ndarray, lab: np.ndarray, obj_mask: np.ndarray) -> np.ndarray:
    """A label less the container showing through its edges, by colour: its edges are ellipses, so its first rows
    also hold the shoulder and its last ones the foot. Pixels of the colour of the container just beyond an edge
    (within the spread of its own shading, and closer to it than to the label's middle rows) go back when they reach
    that edge through each other, where the two colours differ by LABEL_BAND_CONTRAST. A label's own edge stripes,
    of a third colour, stay (a soup can's)."""
    rows = np.nonzero(label.any(axis=1))[0]
    if len(rows) < 20:
        return label
    top, bottom = int(rows[0]), int(rows[-1]) + 1
    edge = max(2, int(LABEL_EDGE_SHARE * (bottom - top)))
    # Only the label's rows, those just beyond either edge and the object's columns in them are read.
    r0, r1 = max(0, top - edge), bottom + edge
    cols = np.nonzero((obj_mask[r0:r1] | label[r0:r1]).any(axis=0))[0]
    window = (slice(r0, r1), slice(int(cols[0]), int(cols[-1]) + 1))
    result = label.copy()
    label, lab, obj_mask = label[window], lab[window], obj_mask[window]
    top, bottom = top - r0, bottom - r0
    middle = label.copy()
    middle[:top + edge] = False
    middle[bottom - edge:] = False
    if middle.sum() < 20:
        return result
    own = np.median(lab[middle], axis=0) * LIGHTNESS_HALF
    colour = lab * LIGHTNESS_HALF
    out = label.copy()
    for beyond, rim in ((slice(max(0, top - edge), top), slice(top, top + 3)),
                        (slice(bottom, bottom + edge), slice(bottom - 3, bottom))):
        outside = obj_mask[beyond] & ~label[beyond]
        if outside.sum() < 10:
            continue
        container = np.median(lab[beyond][outside], axis=0) * LIGHTNESS_HALF
        if np.linalg.norm(container - own) < LABEL_BAND_CONTRAST:
            continue
        to_container = _colour_distance(colour, container)
        # as far from that colour as the container's own shading reaches
        spread = max(float(np.percentile(to_container[beyond][outside], 90)), LABEL_SHADING)
        like = label & (to_container <= spread) & (to_container < _colour_distance(colour, own))
        _, pieces = cv2.connectedComponents(like.astype(np.uint8), connectivity=8)
        reaching = np.unique(pieces[rim][like[rim]])
        out &= ~np.isin(pieces, reaching[reaching > 0])
    result[window] = out
    return result


def _label_columns(label: np.ndarray, lab: np.ndarray, allowed: np.ndarray) -> np.ndarray:
    """A label grown up and down each column through pixels unlike the container: its edges curve (ellipses in an
    oblique view), so at the silhouette's sides it reaches rows above and below the band of its middle, and its own
    edge stripes of a third colour (teal on red, tan on blue) are label too. Container: the median colour of
    `allowed` (the side, without the object's other parts) outside the label's rows; growth stops at its colour,
    within the spread of its shading, and at LABEL_COLUMN_REACH of the label's rows."""
    rows = np.nonzero(label.any(axis=1))[0]
    if len(rows) < 20:
        return label
    outside = allowed.copy()
    outside[rows[0]:rows[-1] + 1] = False
    if outside.sum() < 20:
        return label
    # Only the box of `allowed` is read and grown (it holds the label): not the whole frame.
    window = _box(allowed, 0)
    colour = lab[window] * LIGHTNESS_HALF
    container = np.median(colour[outside[window]], axis=0)
    to_container = _colour_distance(colour, container)
    # twice its median distance: the label's own curving edges are a good share of the rows outside its band
    spread = max(2 * float(np.median(to_container[outside[window]])), LABEL_BAND_CONTRAST)
    unlike = allowed[window] & (to_container > spread)
    grown = label[window].copy()
    for _ in range(max(2, int(LABEL_COLUMN_REACH * len(rows)))):
        add = (cv2.dilate(grown.astype(np.uint8), np.ones((3, 1), np.uint8)) > 0) & unlike & ~grown
        if not add.any():
            break
        grown |= add
    result = label.copy()
    result[window] = grown
    return result


def _longest_run(flags: np.ndarray, max_gap: int = 0) -> np.ndarray:
    """Only the longest run of True (gaps up to max_gap bridged): a label is one band, not scattered rows."""
    idx = np.nonzero(flags)[0]
    out = np.zeros_like(flags)
    if len(idx) == 0:
        return out
    breaks = np.nonzero(np.diff(idx) > max_gap + 1)[0]
    starts, ends = np.r_[0, breaks + 1], np.r_[breaks, len(idx) - 1]
    k = int(np.argmax(idx[ends] - idx[starts]))
    out[idx[starts[k]]:idx[ends[k]] + 1] = True
    return out


def _lab(rgb: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(rgb, cv2.COLOR_RGB2LAB).astype(np.float32)


def _box(mask: np.ndarray, margin: int) -> tuple[slice, slice]:
    """The rows and columns of a non-empty mask's bounding box, `margin` pixels wider on every side (within the
    image)."""
    rows, cols = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    return (slice(max(0, int(rows[0]) - margin), int(rows[-1]) + 1 + margin),
            slice(max(0, int(cols[0]) - margin), int(cols[-1]) + 1 + margin))


def _colour_distance(image: np.ndarray, colour: np.ndarray) -> np.ndarray:
    """Per pixel, the Euclidean distance of an (H,W,3) image's colours from `colour`: np.linalg.norm(image - colour,
    axis=2) to the bit (the same products, summed in the same order), without its strided reduction over the last
    axis: 3-6x faster on a frame, and the segmenter reads several per request."""
    d = image - colour
    return np.sqrt(d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1] + d[..., 2] * d[..., 2])


def _grow_by_colour(lab: np.ndarray, part: np.ndarray, core: np.ndarray, reference: np.ndarray | None = None) -> None:
    """A protrusion of its own colour (a dark handle on a bright kettle) takes back, from the core, the
    pixels of its colour that it touches: where it meets the body it lies within the geometric margin.
    Both masks change in place; nothing moves when the two colours are alike (a spout of the body's).
    reference: the pixels whose colour stands for the core's (default: the core)."""
    reference = core if reference is None else reference
    if part.sum() < MIN_PART_PIXELS or core.sum() < MIN_PART_PIXELS or reference.sum() < MIN_PART_PIXELS:
        return
    part_colour, core_colour = np.median(lab[part], axis=0), np.median(lab[reference], axis=0)
    if np.linalg.norm(part_colour - core_colour) < COLOUR_PART_CONTRAST:
        return
    box = _box(core, 0)  # only the core's pixels can change hands
    closer = np.zeros(core.shape, bool)
    closer[box] = _colour_distance(lab[box], part_colour) < _colour_distance(lab[box], core_colour)
    for _ in range(COLOUR_GROW_STEPS):
        add = _grown(part, 1) & core & closer
        if not add.any():
            break
        part |= add
        core &= ~add


def _thick(mask: np.ndarray) -> np.ndarray:
    """The mask's thick part: what an opening with a disc of THICK_SHARE of its largest inscribed radius keeps
    (handles, spouts and knobs are thin beside a body). Computed in the mask's box with a margin of empty pixels
    wide enough that the result is the whole frame's: the disc grows with the object (a 1280×720 frame took
    160 ms whole)."""
    if not mask.any():
        return mask.copy()
    near = _box(mask, 1)  # a ring of empty pixels holds every pixel's nearest one
    if mask[near].all():  # the whole frame: no empty pixel to measure from, and nothing is thin beside it
        return mask.copy()
    inscribed = float(cv2.distanceTransform(mask[near].astype(np.uint8), cv2.DIST_L2, 5).max())
    r = int(round(THICK_SHARE * inscribed))
    if r < 1:
        return mask.copy()
    disc = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))
    box = _box(mask, r + 1)  # the disc sees no farther
    out = np.zeros_like(mask, dtype=bool)
    out[box] = cv2.morphologyEx(mask[box].astype(np.uint8), cv2.MORPH_OPEN, disc) > 0
    return out


def _thick_section(tf: np.ndarray, height: np.ndarray, colour: np.ndarray | None = None,
                   free: np.ndarray | None = None, bins: int = 20) -> np.ndarray:
    """Points of the longest run along the long axis whose thickness (height above the support, 90th percentile
    per bin, of the points no other part took) is above the middle of the profile's range: a rolling pin's roller,
    a folded umbrella's canopy. colour: (N,3) Lab, free: (N,) the points no other part took: the run goes on along
    the axis through the bins whose free points keep its colour (a canopy tapers thinner than the middle towards its
    tip), when the run is of one colour (at most SECTION_COLOUR_SPREAD of its points COLOUR_PART_CONTRAST from its
    median) and either a stretch of the object is of another (most points of a bin: an umbrella's steel shaft or
    tip) or parts taken before bound it (its crook and tip); a wooden rolling pin's shading gives nothing to follow,
    and its handles stay out."""
    _, which = _bins_along(tf, bins)
    # On the points no part took: an umbrella's crook, taller than its canopy, sets no canopy's thickness.
    measured = np.ones(len(tf), bool) if free is None or free.sum() < 3 else free
    profile = np.full(bins, np.nan)
    for b in range(bins):
        if (measured & (which == b)).sum() >= 3:
            profile[b] = np.percentile(height[measured & (which == b)], 90)
    if np.isnan(profile).all():
        return np.zeros(len(tf), bool)
    lo, hi = np.nanmin(profile), np.nanmax(profile)
    run = _longest_run(np.nan_to_num(profile, nan=lo) > lo + 0.5 * (hi - lo), max_gap=1)
    sel = run[which]
    if colour is None:
        return sel
    free = np.ones(len(tf), bool) if free is None else free
    if (sel & free).sum() < 3:
        return sel
    weighted = colour * LIGHTNESS_HALF
    own = np.median(weighted[sel & free], axis=0)
    unlike = np.linalg.norm(weighted - own, axis=1) >= COLOUR_PART_CONTRAST  # of another material, or shaded
    unlike_share = [unlike[which == b].mean() if (which == b).sum() >= 3 else 0.0 for b in range(bins)]
    # A run of no one colour gives nothing to follow; nor does one with no stretch of another colour (a wooden pin's
    # shading) unless parts taken before bound it (an umbrella's crook and tip: the following stops at them).
    if unlike[sel & free].mean() > SECTION_COLOUR_SPREAD or (max(unlike_share) < 0.5 and free.all()):
        return sel
    reached = run.copy()
    first, last = np.nonzero(run)[0][[0, -1]]
    for step, b in ((-1, first - 1), (1, last + 1)):
        while 0 <= b < bins:
            in_bin = (which == b) & free
            if (in_bin.sum() < 3
                    or np.linalg.norm(np.median(weighted[in_bin], axis=0) - own) >= COLOUR_PART_CONTRAST / 2):
                break
            reached[b] = True
            b += step
    if reached.sum() == run.sum():
        return sel
    to_own = np.linalg.norm(weighted - own, axis=1)
    nearer = (to_own < np.linalg.norm(weighted - np.median(weighted[unlike], axis=0), axis=1) if unlike.any()
              else to_own < COLOUR_PART_CONTRAST)
    return sel | (reached[which] & ~run[which] & nearer)


def _end_hidden(depth: np.ndarray, end: np.ndarray, obj_mask: np.ndarray, ring: int = 7) -> bool:
    """Whether something nearer the camera borders an object's end (`end`: its pixels) in the image: the object goes
    on behind it (a hairbrush's handle behind a bottle). Nearer than the end's nearest pixel within the ring, by
    OCCLUDER_GAP_M, on OCCLUDED_SHARE of the pixels round it: the table just in front of an end lying along the
    view is nearer than the end's far side, not than its near edge."""
    if not end.any():
        return False
    kernel = np.ones((ring, ring), np.uint8)
    beside = (cv2.dilate(end.astype(np.uint8), kernel) > 0) & ~obj_mask & (depth > 0)
    if not beside.any():
        return False
    nearest_end = cv2.erode(np.where(end & (depth > 0), depth, np.float32(1e4)).astype(np.float32), kernel)
    return bool((depth[beside] < nearest_end[beside] - OCCLUDER_GAP_M).mean() >= OCCLUDED_SHARE)


def _occluded(depth: np.ndarray, region: np.ndarray, obj_mask: np.ndarray) -> bool:
    """Whether something nearer the camera borders `region` (part of the object's mask) in the image: the
    object goes on behind it."""
    if not region.any():
        return False
    beside = cv2.dilate(region.astype(np.uint8), np.ones((3, 11), np.uint8)) > 0
    beside &= ~obj_mask
    near = depth[beside]
    if near.size == 0:
        return False
    own = float(np.median(depth[region & (depth > 0)])) if (region & (depth > 0)).any() else 0.0
    nearer = (near > 0) & (near < own - OCCLUDER_GAP_M)
    return bool(nearer.mean() >= OCCLUDED_SHARE)


def _largest_component(mask: np.ndarray) -> np.ndarray:
    n, lab, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    if n <= 1:
        return mask
    k = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    return lab == k


class GeometricSegmenter:
    name = "geometric"

    def __init__(self, kb: KnowledgeBase | None = None):
        self.kb = kb or load_knowledge_base()

    def warm(self) -> None:
        """One pass over a synthetic tabletop: open3d, OpenCV's kernels and the calibration loaded."""
        from ovalgrasp.contracts import warm_up_frame
        self.segment(warm_up_frame(), "mug", ["handle"], ["rim"])

    def segment(self, frame: Frame, object_name: str, desirable: list[str], undesirable: list[str],
                attributes: tuple[str, ...] = (), *, known_type: str = "", target: TargetHint | None = None
                ) -> Segmentation:
        return self.segment_with_evidence(frame, object_name, desirable, undesirable, attributes,
                                          known_type=known_type, target=target)[0]

    def segment_with_evidence(self, frame: Frame, object_name: str, desirable: list[str], undesirable: list[str],
                              attributes: tuple[str, ...] = (), *, known_type: str = "",
                              target: TargetHint | None = None) -> tuple[Segmentation, dict]:
        """The segmentation and the raw evidence its confidences come from (for fitting the calibration):
        {"object_margin": cost gap to the runner-up cluster, "parts": {name: (rule kind, pixels)}, "tuned": whether
        the type's priors were tuned on the suite (ObjectInfo.suite_tuned, not an analogy)}.
        known_type: the knowledge-base type whose priors apply when `object_name` is not one (an analogy);
        target: which object is meant (its parts are still inferred)."""
        H, W = frame.depth.shape
        info = self.kb.objects.get(known_type or object_name)
        # priors tuned on the simulated suite, and the object is that type (not an analogy): confidences differ
        tuned = info is not None and info.suite_tuned and known_type in ("", object_name)
        calibration = load_calibration()
        evidence: dict = {"object_margin": None, "parts": {}, "tuned": tuned}
        top = shared_tabletop(frame.depth, frame.intrinsics, frame.T_world_cam)
        # Down to the plane's noise floor: flat objects and flat parts (a spatula's blade) are clusters too.
        labels = cluster_objects(top.points_world, top.height, min_height=flat_floor(top.height))
        requested = [(p, "desirable") for p in desirable] + [(p, "undesirable") for p in undesirable]
        hint = None
        if target is not None:
            hint = target.region((H, W)).astype(np.float32)
            if target.point is not None:  # a click lands near the object, not always on a depth reading
                hint = cv2.GaussianBlur(hint, (0, 0), 6.0)
        # x, y on the table and z = height above the support: an object's height is where its top is, also
        # seen from above, where only the top is visible.
        standing = np.c_[top.points_world[:, :2], top.height]
        range_m = frame.depth[top.pixels[:, 1], top.pixels[:, 0]]
        choice = None if (labels < 0).all() else choose_target(info, labels, standing, frame.rgb,
                                                                  top.pixels, tuple(attributes), hint, range_m)
        if choice is None:  # nothing on the table, nothing of the colour the task names, nothing at the hint
            missing = PartMask(object_name, "object", False, 0.0, None)
            return Segmentation(missing, [PartMask(p, r, False, 0.0, None) for p, r in requested]), evidence
        members, margin = choice.members, choice.margin
        evidence["object_margin"] = margin
        sel = np.isin(labels, members)
        pix = top.pixels[sel]
        obj_mask = pixel_mask((H, W), pix, top.stride)  # a point of a strided frame stands for its block of pixels
        obj_mask = cv2.morphologyEx(obj_mask.astype(np.uint8), cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8)) > 0
        low = top.height < TABLE_HEIGHT
        table = pixel_mask((H, W), top.pixels[low], top.stride)
        rest = (labels >= 0) & ~sel
        others = pixel_mask((H, W), top.pixels[rest], top.stride)
        clustered = obj_mask
        lab = _lab(frame.rgb)  # once per frame: the silhouette completion and the parts' colours use it
        obj_mask = complete_silhouette(obj_mask, lab, table, others & ~clustered)
        flat = flat_extension(obj_mask, frame.rgb, table, others & ~clustered)
        flat |= raised_flat(obj_mask | flat, top, table, others & ~clustered)
        on_flat = (np.abs(top.height) < TABLE_HEIGHT) & flat[top.pixels[:, 1], top.pixels[:, 0]]
        if on_flat.any():  # its points join the object's, so that the part rules see the whole length
            from scipy.spatial import cKDTree
            reach, _ = cKDTree(top.points_world[sel][::2, :2]).query(top.points_world[on_flat, :2],
                                                                       distance_upper_bound=FLAT_REACH_M)
            on_flat[np.nonzero(on_flat)[0][~np.isfinite(reach)]] = False
            flat &= pixel_mask((H, W), top.pixels[on_flat], top.stride)
            sel |= on_flat
            pix = top.pixels[sel]
            clustered = clustered | flat
            obj_mask = obj_mask | flat
        # an unknown object's mask is the best-seen cluster: no margin to calibrate
        obj_conf = calibration.object(margin, tuned) if info is not None else 0.3
        segmentation = Segmentation(PartMask(object_name, "object", True, round(obj_conf, 4), obj_mask))
        chosen_shape = _extent(standing[np.isin(labels, members)])  # clusters only, as the rivals'
        alike = [(c, m) for c, m in choice.rivals[1:]
                 if look_alike(c - choice.rivals[0][0], chosen_shape, _extent(standing[np.isin(labels, m)]))]
        if info is not None and alike and any(p.rule == {"texture": "label"} for p in info.parts.values()):
            # A type known by its label: a rival that shows none is another object (a plain drink can beside a
            # soup can), when the choice shows one.
            contrast = _local_contrast(cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2GRAY))

            def shows_label(m):
                return _shows_label(contrast, lab, pixel_mask((H, W), top.pixels[np.isin(labels, m)], top.stride))
            if shows_label(members):
                alike = [(c, m) for c, m in alike if shows_label(m)]
        if info is not None and target is None and alike:
            segmentation.ambiguous = True  # look-alikes and no word or hint to tell them apart
            for c, m in [choice.rivals[0][:2], *alike]:
                p = top.pixels[np.isin(labels, m)]
                box = (int(p[:, 0].min()), int(p[:, 1].min()), int(p[:, 0].max()), int(p[:, 1].max()))
                segmentation.candidates.append(Candidate(box, round(float(c), 4)))
        if info is None:
            segmentation.parts = [PartMask(p, r, False, 0.0, None) for p, r in requested]
            return segmentation, evidence
        part_pixels = self._split_parts(info, frame, lab, top.points_world[sel], top.height[sel], pix, clustered,
                                        obj_mask)
        edge_px = 0.0
        if any(_rule_kind(p.rule) == "end" for p in info.parts.values()):
            edge_px = EDGE_SHARE * float(_principal_spans(np.argwhere(obj_mask).astype(np.float64))[0])
        for name, role in requested:
            canonical = self.kb.canonical_part(info.name, name)
            mask = part_pixels.get(canonical) if canonical else None
            if mask is None or mask.sum() < MIN_PART_PIXELS:
                segmentation.parts.append(PartMask(name, role, False, 0.0, None))
                continue
            kind = _rule_kind(info.parts[canonical].rule)
            evidence["parts"][name] = (kind, int(mask.sum()))
            conf = calibration.part(kind, int(mask.sum()), tuned)
            segmentation.parts.append(PartMask(name, role, True, round(conf, 4), mask, edge_px=round(edge_px, 1)))
        return segmentation, evidence

    def _split_parts(self, info: ObjectInfo, frame: Frame, lab: np.ndarray, world: np.ndarray, height: np.ndarray,
                     pix: np.ndarray, clustered: np.ndarray, obj_mask: np.ndarray) -> dict[str, np.ndarray]:
        """Canonical part → (H,W) mask. Rules claim points in order; `core` takes what is left. Pixels the
        silhouette completion added (obj_mask beyond `clustered`) join the part they touch."""
        H, W = obj_mask.shape
        n = len(world)
        claimed = np.zeros(n, bool)
        point_masks: dict[str, np.ndarray] = {}
        z = height
        z0, z1 = float(np.percentile(z, 1)), float(np.percentile(z, 99.5))
        zf = (z - z0) / max(z1 - z0, 1e-3)
        lateral, core_c, core_r = self._lateral_profile(frame, world, zf)
        radial, body_r, axis_xy = self._radial_profile(world, zf)
        around = None  # each point's angle round the body's axis, where the fitted cylinder holds
        colour = lab[pix[:, 1], pix[:, 0]]  # each point's CIE Lab

        def end_hidden(end: np.ndarray) -> bool:  # the object goes on behind something nearer beyond this end
            return _end_hidden(frame.depth, pixel_mask((H, W), pix[end]), obj_mask)
        axis_t, end_sel = self._long_axis(world, z, colour, end_hidden, float(info.footprint_m[0]))
        geometric = {p: r for p, r in ((p.name, p.rule) for p in info.parts.values()) if _rule_kind(r) != "texture"}
        # Rules claim points in the knowledge base's order; the core takes what is left.
        order = sorted(geometric, key=lambda p: _rule_kind(geometric[p]) == "core")
        arches = any(_rule_kind(r) == "arch" for r in geometric.values())
        thin = ~_thick(clustered)[pix[:, 1], pix[:, 0]] if info.shape == "upright" or arches else None
        if info.shape == "upright":
            # Sticking out of the body's cylinder, whichever way it points relative to the camera, when the
            # fitted cylinder agrees with the body's width across the view; else across the view only.
            # The body's width across the view measured on its thick part only: a handle and a spout beside it,
            # in most heights of a side view, would otherwise widen every slice.
            centre, half = self._thick_lateral(lateral, zf, ~thin)
            body_half = float(np.median(half)) if half is not None else core_r
            angle = np.arctan2(world[:, 1] - axis_xy[1], world[:, 0] - axis_xy[0])
            if _walls_round(radial, body_r, zf, angle) or abs(body_r - body_half) <= RADIAL_FIT_TOLERANCE * body_half:
                surface = body_r
                around = angle
            elif half is not None:
                radial, surface = np.abs(lateral - centre), half
            else:
                radial, surface = np.abs(lateral - core_c), core_r
            protruding = radial > surface + PROTRUSION_MARGIN
            touching = radial > surface + ATTACHMENT_MARGIN  # where a protrusion meets the body
        else:
            protruding = touching = np.zeros(n, bool)
        for part in order:
            rule = geometric[part]
            kind = _rule_kind(rule)
            if kind == "core":
                sel = ~claimed
            elif kind == "top":
                frac = rule["top"]
                if info.parts[part].kind in FITTING_KINDS:
                    frac = self._fitting_share(lateral, zf, core_r, colour, frac)
                elif info.parts[part].kind == "knob" and info.shape == "upright":
                    frac = self._knob_depth(lateral, zf, frac)
                sel = zf >= 1 - frac
                if info.parts[part].kind == "lid" and around is not None and _open_top(
                        radial, body_r, zf, _beyond_axis(frame, world, axis_xy, body_r)):
                    sel = np.zeros(n, bool)  # no lid on it: its rim and inside are the body's
                if "inner" in rule:
                    sel &= np.abs(lateral - core_c) <= rule["inner"] * core_r
            elif kind == "arch":  # a handle arching over the top and down a side: thin beside the body's bulk, and
                # above the bulk's top where, seen from above, it crosses it
                bulk_top = np.percentile(zf[~thin], 90) if (~thin).sum() >= 10 else 1.0
                sel = (thin | (zf > bulk_top + ARCH_CLEARANCE)) & (zf >= 1 - rule["arch"]) & ~claimed
                if sel.any() and info.shape == "upright":
                    # Round the body's axis only its crown: a filler neck or a lid rising above the bulk's top there,
                    # lower and not thin, is the body's.
                    sel &= (radial >= NECK_RATIO * surface) | thin | (zf >= zf[sel].max() - ARCH_CROWN)
                if sel.any():  # the grip the arch comes down to, down the back: thin or sticking out, joined to it
                    out_of_body = protruding
                    if info.shape == "upright":
                        out_of_body = protruding | self._outside_wall(world, zf, body_r)
                    sel |= _attached(world, sel, (thin | out_of_body) & ~claimed & ~sel)
            elif kind == "bump":
                sel = _bump(world, zf, rule["bump"])
                if not sel.any() and "top" in rule:
                    sel = zf >= 1 - rule["top"]
            elif kind == "bottom":
                sel = zf <= rule["bottom"]
            elif kind == "narrow_end":  # a cap sits on a neck, and a squeeze bottle may stand on it
                frac = rule["narrow_end"]
                low = zf <= frac
                bottom = (self._bottom_narrower(lateral, zf, frac)  # and not narrow only because something hides it
                          and not _occluded(frame.depth, pixel_mask((H, W), pix[low]), obj_mask))
                if not bottom and info.parts[part].kind in FITTING_KINDS:
                    frac = self._fitting_share(lateral, zf, core_r, colour, frac)
                sel = low if bottom else zf >= 1 - frac
            elif kind == "band":
                lo, hi = rule["band"]
                sel = (zf >= lo) & (zf <= hi) & ~protruding
            elif kind == "end":
                by, frac = rule["end"]
                sel = end_sel(by, frac, by_colour=rule.get("cut", "colour") == "colour")
            elif kind == "section":
                thick = _thick_section(axis_t, z, colour, ~claimed)
                sel = thick if rule["section"] == "thick" else ~thick
            elif kind == "inside":  # taken out of a part listed before it, which gives them up
                host, frac = rule["inside"]
                sel = _inside_outline(world, point_masks.get(host, np.zeros(n, bool)), frac)
                if sel.any():
                    point_masks[host] = point_masks[host] & ~sel
                    claimed &= ~sel
            else:  # protrusion
                sel, rim = self._protrusion(rule["protrusion"], world, zf, radial,
                                            protruding & ~claimed, rule.get("tip"), rule.get("split"), around, axis_xy)
                if sel.any() and "tip" not in rule and "split" not in rule:
                    sel |= _attached(world, sel, touching & ~claimed & ~rim, hops=JOIN_HOPS)
                    sel |= _attached(world, sel, touching & ~claimed & rim, hops=2)  # where it meets the rim
            sel &= ~claimed
            claimed |= sel
            point_masks[part] = sel
        out = {}
        for part, sel in point_masks.items():
            m = np.zeros((H, W), bool)
            m[pix[sel, 1], pix[sel, 0]] = True
            out[part] = m & clustered
        unassigned = obj_mask & ~np.any(list(out.values()), axis=0) if out else obj_mask.copy()
        for _ in range(COMPLETION_STEPS + 1):
            for part in order:  # each part grows into the added pixels it touches, in rule order
                add = _grown(out[part], 1) & unassigned
                out[part] |= add
                unassigned &= ~add
        core = next((p for p in order if _rule_kind(geometric[p]) == "core"), None)
        if core is not None:
            for part in order:
                if _rule_kind(geometric[part]) == "protrusion":
                    _grow_by_colour(lab, out[part], out[core])
        # A fitting of its own colour against what it sits on (a dark knob on a green lid) takes its sides back too;
        # not one of the colour round it (a red cap on a carton's red print).
        for part in order:
            if info.parts[part].kind in SMALL_FITTING_KINDS:
                rest = np.any([out[p] for p in order if p != part], axis=0)
                _grow_by_colour(lab, out[part], rest, reference=_grown(out[part], 2) & rest)
                for p in order:
                    if p != part:
                        out[p] &= ~out[part]
        # A label wraps the side: the flat top and bottom faces (seen from above) are not label.
        faces = (zf >= 0.96) | (zf <= 0.04)
        side = obj_mask.copy()
        side[pix[faces, 1], pix[faces, 0]] = False
        self._visual_parts(info, frame.rgb, lab, obj_mask, out, side, pix, zf)
        return out

    @staticmethod
    def _lateral_profile(frame: Frame, world: np.ndarray, zf: np.ndarray):
        """Coordinate across the view (horizontal, ⟂ to the camera's line of sight) and the core's centre, half-width."""
        view = world.mean(axis=0) - (frame.T_world_cam[:3, 3] if frame.T_world_cam is not None else 0)
        side = np.array([-view[1], view[0], 0.0])
        side /= max(np.linalg.norm(side), 1e-9)
        lateral = world @ side
        widths, centres = [], []
        for lo in np.arange(0.15, 0.85, 0.05):
            band = (zf >= lo) & (zf < lo + 0.05)
            if band.sum() >= 5:
                a, b = np.percentile(lateral[band], [3, 97])
                widths.append(b - a)
                centres.append((a + b) / 2)
        if not widths:
            a, b = np.percentile(lateral, [3, 97])
            return lateral, (a + b) / 2, (b - a) / 2
        # The body is the narrowest consistent width: protrusions only widen slices.
        k = np.argsort(widths)[len(widths) // 3]
        return lateral, float(centres[k]), float(widths[k]) / 2

    @staticmethod
    def _top_bands(lateral: np.ndarray, zf: np.ndarray, depth: float, bins: int = 50):
        """Bands of height from the top down over `depth` of it, 1/bins each: (top, bottom, width across the view),
        the width None where the band holds fewer than 5 points. The top band takes the points above the 99.5th
        percentile."""
        edges = np.linspace(1.0, 1.0 - depth, int(round(bins * depth)) + 1)
        for k, (hi, lo) in enumerate(zip(edges[:-1], edges[1:])):
            band = (zf > lo) & ((zf <= hi) | (k == 0))
            if band.sum() < 5:
                yield hi, lo, None
                continue
            a, b = np.percentile(lateral[band], [3, 97])
            yield hi, lo, b - a

    @staticmethod
    def _knob_depth(lateral: np.ndarray, zf: np.ndarray, frac: float) -> float:
        """Share of the height a knob takes from the top: down to where the lid under it widens (a band across the
        view KNOB_STEP times the knob's narrowest), within twice `frac` (the knowledge base's share); `frac` when no
        such step is seen."""
        narrowest = np.inf
        for hi, _, width in GeometricSegmenter._top_bands(lateral, zf, 2 * frac):
            if width is None:
                return frac
            if width > KNOB_STEP * narrowest:
                return max(frac, 1.0 - hi)
            narrowest = min(narrowest, width)
        return frac

    @staticmethod
    def _fitting_share(lateral: np.ndarray, zf: np.ndarray, body_half: float, colour: np.ndarray, frac: float) -> float:
        """Share of the height, from the top down, of a cap or nozzle on top: the narrow top (`_narrow_top`), ended
        higher where its own colour does (`_fitting_colour_cut`); `frac`, the knowledge base's, when neither shows."""
        frac = min(frac, GeometricSegmenter._narrow_top(lateral, zf, body_half, frac))
        return _fitting_colour_cut(zf, colour, frac) or frac

    @staticmethod
    def _narrow_top(lateral: np.ndarray, zf: np.ndarray, body_half: float, frac: float, bins: int = 50) -> float:
        """Share of the height, from the top down, narrower across the view than NECK_RATIO of the body: a cap or
        nozzle on its neck, below which a shoulder widens into the body. `frac` (the knowledge base's share) when
        no such top is seen: a top as wide as the body, or too few points to tell."""
        narrow = 0.0
        for _, lo, width in GeometricSegmenter._top_bands(lateral, zf, frac, bins):
            if width is None:
                if narrow == 0.0:
                    return frac  # too few points at the very top to tell
                break
            if width / 2 >= NECK_RATIO * body_half:
                break
            narrow = 1.0 - lo
        return narrow if narrow > 0.0 else frac

    @staticmethod
    def _bottom_narrower(lateral: np.ndarray, zf: np.ndarray, frac: float) -> bool:
        """Whether the bottom `frac` of the height is clearly narrower across the view than the top `frac`."""
        top, bottom = zf >= 1 - frac, zf <= frac
        if top.sum() < 5 or bottom.sum() < 5:
            return False
        width = lambda sel: float(np.subtract(*np.percentile(lateral[sel], [97, 3])))
        return width(bottom) < NARROW_END_RATIO * width(top)

    @staticmethod
    def _thick_lateral(lateral: np.ndarray, zf: np.ndarray, thick: np.ndarray):
        """Per point, the centre and half-width across the view of the body's thick part at the point's height
        (bands of height; a band without thick points takes its nearest band's); (None, None) without any."""
        _, band = _bins_along(zf, SURFACE_BANDS)
        lo, hi = np.full(SURFACE_BANDS, np.nan), np.full(SURFACE_BANDS, np.nan)
        for b in range(SURFACE_BANDS):
            inside = thick & (band == b)
            if inside.sum() >= 8:
                lo[b], hi[b] = np.percentile(lateral[inside], [2, 98])
        valid = np.nonzero(~np.isnan(lo))[0]
        if len(valid) == 0:
            return None, None
        nearest = valid[np.abs(np.arange(SURFACE_BANDS)[:, None] - valid[None]).argmin(axis=1)]
        lo, hi = lo[nearest], hi[nearest]
        return ((lo + hi) / 2)[band], ((hi - lo) / 2)[band]

    @staticmethod
    def _outside_wall(world: np.ndarray, zf: np.ndarray, fitted_radius: float) -> np.ndarray:
        """(N,) bool: points beyond the circle most of the middle heights' points lie on (`_consensus_circle`), by
        PROTRUSION_MARGIN: a grip coming down the back of a tank, joined to it in the image, where `protruding`
        (measured against `_radial_profile`'s fit, which the points of a top inside it shrink: 0.044 m for a 0.068 m
        watering can, or across the view) misses it. None when that circle is smaller than the fit (`fitted_radius`),
        which only shrinks: it is then some part's own curve, not the wall."""
        none = np.zeros(len(world), bool)
        mid = (zf >= MIDDLE_HEIGHTS[0]) & (zf <= MIDDLE_HEIGHTS[1])
        if mid.sum() < RIM_MIN_POINTS:
            return none
        centre, radius = _consensus_circle(world[mid, :2], tolerance=WALL_CIRCLE_INLIER)
        if radius < fitted_radius:
            return none
        return np.linalg.norm(world[:, :2] - centre, axis=1) > radius + PROTRUSION_MARGIN

    @staticmethod
    def _radial_profile(world: np.ndarray, zf: np.ndarray, rounds: int = 4):
        """Distance of each point from the body's vertical axis, the body's radius and the axis (x, y): a circle
        fitted to the visible arc of the middle heights, refitted without the points that stick out (handles, spouts)."""
        xy = world[:, :2]
        use = (zf >= MIDDLE_HEIGHTS[0]) & (zf <= MIDDLE_HEIGHTS[1])
        if use.sum() < 10:
            use = np.ones(len(xy), bool)
        centre, radius = np.median(xy[use], axis=0), float(np.percentile(np.ptp(xy[use], axis=0), 50) / 2)
        for _ in range(rounds):
            c, r = _fit_circle(xy[use])
            if not (np.isfinite(r) and r > 0):
                break
            centre, radius = c, r
            d = np.linalg.norm(xy - centre, axis=1)
            keep = use & (d <= radius * 1.15 + 0.004)
            if keep.sum() < 10 or (keep == use).all():
                break
            use = keep
        return np.linalg.norm(xy - centre, axis=1), radius, centre

    @staticmethod
    def _long_axis(world: np.ndarray, height: np.ndarray, colour: np.ndarray, end_hidden=None,
                   shortest: float | None = None):
        """Each point's place along the object's long axis (0..1) and `end_sel(by, frac, by_colour)`: the points of
        the end that `by` picks (wider, narrower, taller, shorter, bigger in both; far from or near the bulk: an
        umbrella's handle and tip either side of its folded canopy), cut where the cross-section steps near `frac`
        of the length, or where the colour changes (a blue handle, grey tines) within COLOUR_CUT_REACH of it unless
        `by_colour` is False (the knowledge base's `cut: width`: a fork's steel neck is its handle's).
        colour: (N,3) each point's CIE Lab. end_hidden(end points (N,) bool) → whether the object goes on behind
        something beyond that end; shortest: its type's shortest length (m): an end part of an object seen shorter,
        its other end hidden, takes its share of that length."""
        xy = world[:, :2] - world[:, :2].mean(axis=0)
        _, _, vt = np.linalg.svd(xy, full_matrices=False)
        t = xy @ vt[0]
        across = xy @ vt[1]
        t0, t1 = np.percentile(t, [1, 99])
        length = max(t1 - t0, 1e-3)
        tf = (t - t0) / length

        @cache  # only objects with end rules need these, once each
        def colour_cut() -> float | None:
            return _colour_step(tf, colour)

        def neck_cut(prior: float, cut: float, bins: int = 40) -> float:
            """The middle of the narrowest stretch within COLOUR_CUT_REACH of `prior`, where it is narrower than
            either side (`_neck_between`: an umbrella's bare shaft between its canopy and its grip); else `cut` (the
            width step, which on an umbrella is its crook's, leaving the straight grip to the canopy)."""
            edges, spread = _bin_spreads(tf, across, bins)
            middle = (edges[:-1] + edges[1:]) / 2
            spread[np.isnan(spread) | (np.abs(middle - prior) > COLOUR_CUT_REACH)] = np.inf
            k = int(np.argmin(spread))
            if np.isfinite(spread[k]) and _neck_between(tf, across, edges[k], edges[k + 1], bins):
                return float(middle[k])
            return cut

        @cache
        def bulk() -> float:  # per 5 mm cell of the table, not per pixel: a part nearer the camera has more pixels
            _, cell = np.unique(np.floor(world[:, :2] / 0.005).astype(np.int64), axis=0, return_index=True)
            return float(np.median(tf[cell]))

        def tall(end: np.ndarray) -> float:
            return float(np.percentile(height[end], 90)) if end.any() else 0.0

        def wide(end: np.ndarray) -> float:
            return float(np.ptp(across[end])) if end.any() else 0.0

        # bigger: the cross-section's box, for arms that spread apart side by side or one above the other
        measures = {"taller": tall, "shorter": tall, "wider": wide, "narrower": wide,
                    "bigger": lambda end: wide(end) * tall(end)}

        def end_sel(by: str, frac: float, by_colour: bool = True) -> np.ndarray:
            a, b = tf <= 0.2, tf >= 0.8
            if by in ("far", "near"):  # from the bulk: half the object's area on the table lies either side
                va, vb = bulk(), 1.0 - bulk()
            else:
                va, vb = measures[by](a), measures[by](b)
            pick_a = (va >= vb) if by in ("taller", "wider", "far", "bigger") else (va < vb)
            seen_frac = frac
            if end_hidden is not None and shortest and length < shortest and end_hidden(b if pick_a else a):
                # shorter than any of its type, its other end going on behind an occluder: the part's share is of
                # the shortest length, not of what is seen (a colour change still cuts only near the seen share:
                # a pizza cutter's grip and shank differ in colour)
                frac = min(frac * shortest / length, 1.0)
            prior = frac if pick_a else 1 - frac
            size = {"taller": height, "shorter": height, "bigger": height + np.abs(across)}.get(by, np.abs(across))
            # bins fine enough that a small end's share lies inside the searched cuts (3 bins from either end)
            cut = _step_along(tf, size, prior, bins=max(20, int(np.ceil(3 / max(frac, 0.02)))))
            if by == "far":  # the end beyond the narrow stretch that joins it to the bulk (an umbrella's shaft)
                cut = neck_cut(prior, cut)
            colour_at = colour_cut() if by_colour else None
            if (colour_at is not None
                    and abs(colour_at - (seen_frac if pick_a else 1 - seen_frac)) <= COLOUR_CUT_REACH
                    and not _neck_between(tf, across, cut, colour_at)):
                cut = colour_at
            # a small end (an umbrella's tip) stays small where the object's big step or colour change lies far away
            cut = min(cut, END_SHARE_LIMIT * frac) if pick_a else max(cut, 1 - END_SHARE_LIMIT * frac)
            return tf <= cut if pick_a else tf >= cut
        return tf, end_sel

    @staticmethod
    def _protrusion(selector: str, world: np.ndarray, zf: np.ndarray, reach: np.ndarray, candidates: np.ndarray,
                    tip: float | None = None, split: str | None = None, around: np.ndarray | None = None,
                    axis_xy: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Points of the protruding component(s) chosen by `selector`; `tip` keeps only their outer fraction,
        `split` (upper | lower) the half above or below their median height.

        reach: (N,) distance from the core's axis across the view.
        around: (N,) each point's angle round the body's axis, or None: a component that wraps round the body (a
        bowl's flared rim) is the body's; only what sticks out of it (the colander's handles on the rim) protrudes.
        axis_xy: (2,) the body's axis, where `around` is given: a component lying on a circle round it is a rim too.
        Returns the chosen points and the rim's (N,) bool (no handle grows into it).
        """
        sel, rim = np.zeros(len(world), bool), np.zeros(len(world), bool)

        def rim_lip(pts):
            """(centre, radius of its outer lip) where the component is a rim, else None: it wraps round the body's
            axis (its own centre: the body's was fitted lower down), or most of it lies on one circle centred near
            that axis, however little of it is in view (a colander's front rim joined to a handle)."""
            if around is None:
                return None
            xy = world[pts, :2]
            if _angular_span(around[pts]) > RIM_SPAN:  # its outer lip: the farthest tenth are a handle's or beyond
                centre = _fit_circle(xy)[0]
                return centre, float(np.percentile(np.linalg.norm(xy - centre, axis=1), 90))
            if axis_xy is None or len(pts) < RIM_MIN_POINTS:
                return None
            centre, radius = _consensus_circle(xy)
            on = np.abs(np.linalg.norm(xy - centre, axis=1) - radius) < CIRCLE_INLIER
            if (on.mean() >= RIM_ON_SHARE and np.linalg.norm(centre - axis_xy) <= RIM_AXIS_OFFSET * radius
                    and _angular_span(around[pts[on]]) >= RIM_MIN_SPAN):
                return centre, radius
            return None

        def components(idx):
            comp = _pieces(world[idx], 0.012)
            sizes = np.bincount(comp)
            return comp, sizes, [c for c in range(len(sizes)) if sizes[c] >= 5]

        idx = np.nonzero(candidates)[0]
        if len(idx) < 5:
            return sel, rim
        comp, sizes, big = components(idx)
        lips = {c: rim_lip(idx[comp == c]) for c in big}
        if any(lip is not None for lip in lips.values()):
            keep = []
            for c in big:
                pts = idx[comp == c]
                if lips[c] is not None:
                    centre, lip = lips[c]
                    beyond = np.linalg.norm(world[pts, :2] - centre, axis=1) > lip + PROTRUSION_MARGIN
                    rim[pts[~beyond]] = True
                    pts = pts[beyond]
                keep.append(pts)
            idx = np.concatenate(keep)
            if len(idx) < 5:
                return sel, rim
            comp, sizes, big = components(idx)
        if not big:
            return sel, rim
        if selector == "all":
            chosen = big
        elif selector in ("largest", "smallest"):
            chosen = [max(big, key=lambda c: sizes[c]) if selector == "largest" else min(big, key=lambda c: sizes[c])]
        elif selector == "looped":  # a handle returns to the body at its top; a spout's top is its free tip
            largest = max(sizes[c] for c in big)
            big = [c for c in big if sizes[c] >= LOOP_MIN_SHARE * largest]

            def top_reach(c):
                pts = idx[comp == c]
                top = pts[zf[pts] >= np.percentile(zf[pts], 80)]
                return reach[top].mean() / max(reach[pts].max(), 1e-6)
            chosen = [min(big, key=top_reach)]
        elif selector == "farthest":
            chosen = [max(big, key=lambda c: reach[idx[comp == c]].max())]
        else:
            mean_z = {c: zf[idx[comp == c]].mean() for c in big}
            chosen = [max(big, key=mean_z.get) if selector == "highest" else min(big, key=mean_z.get)]
        members = idx[np.isin(comp, chosen)]
        if tip is not None:
            r = reach[members]
            members = members[r >= r.max() - tip * (r.max() - r.min())]
        if split is not None:
            mid = np.median(zf[members])
            members = members[zf[members] >= mid] if split == "upper" else members[zf[members] < mid]
        sel[members] = True
        return sel, rim

    @staticmethod
    def _visual_parts(info: ObjectInfo, rgb: np.ndarray, lab: np.ndarray, obj_mask: np.ndarray,
                      out: dict[str, np.ndarray], side: np.ndarray, pix: np.ndarray, zf: np.ndarray) -> None:
        """Barcodes and QR codes (`_code_mask`), labels as a band of their own colour round the side (else by printed
        texture); both carved out of the geometric parts. pix (N,2), zf (N,): the object's points' pixels and shares
        of its height."""
        visual = {p.name: p.rule["texture"] for p in info.parts.values() if _rule_kind(p.rule) == "texture"}
        if not visual:
            return
        gray = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)
        contrast = _local_contrast(gray)
        found = {}
        if "barcode" in visual.values():
            found["barcode"] = _code_mask(rgb, gray, obj_mask)
        if "label" in visual.values():
            lids = [out[p.name] for p in info.parts.values() if p.name in out and p.kind == "lid"]
            # Away from the silhouette, the rims of the end faces and a lid (its rows would be "the container" above
            # a shoulder of the container's colour, which then looked like the label): edges are contrast, not print.
            searched = side & ~np.any(lids, axis=0) if lids else side
            away = cv2.erode(searched.astype(np.uint8), np.ones((9, 9), np.uint8)) > 0
            printed = _printed_rows(contrast, away, obj_mask)
            coloured = _colour_band(lab, away)
            # The band of the label's own colour, unless the printed rows hold it: print also spans the label's
            # edge stripes and the rows where the side curves away, which a band's colour misses.
            # Not when print runs on far past the band (a glass container's own texture above and below it).
            holds = (coloured is not None and (coloured & ~printed).sum() <= LABEL_PRINT_SLACK * coloured.sum()
                     and printed.sum() <= LABEL_PRINT_REACH * coloured.sum())
            rows = printed if coloured is None or holds else coloured
            band = np.zeros_like(obj_mask)
            band[rows] = obj_mask[rows]
            band = cv2.morphologyEx(band.astype(np.uint8), cv2.MORPH_CLOSE, np.ones((7, 3), np.uint8)) > 0
            height_image = np.full(obj_mask.shape, np.nan, np.float32)  # NaN where no point lies
            height_image[pix[:, 1], pix[:, 0]] = zf
            label = _container_at_edges(_label_heights(band & side, height_image), lab, obj_mask)
            other_parts = [out[p.name] for p in info.parts.values() if p.name in out and _rule_kind(p.rule) != "core"]
            on_side = side & ~np.any(other_parts, axis=0) if other_parts else side
            found["label"] = _label_columns(label, lab, on_side | label) & ~found.get("barcode", np.zeros_like(band))
        for part, kind in visual.items():
            mask = found.get(kind)
            if mask is None:
                continue
            out[part] = mask
            for other in out:
                # a label wraps the side, not the fittings on it (a carton's cap sits in the rows of its print)
                fitting = kind == "label" and info.parts[other].kind in SMALL_FITTING_KINDS
                if other != part and other not in visual and not fitting:
                    out[other] = out[other] & ~mask
