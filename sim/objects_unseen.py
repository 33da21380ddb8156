"""A second, independently built object family ("unseen"): household objects nobody tuned on.

Built differently from sim/objects.py, which assembles MuJoCo primitives: here bodies are mesh assets
(surfaces of revolution from sampled profiles, lofted sections), handles are swept tubes of several
segments, blades and plates are extruded polygons, and open containers are real hollow shells made of
wall sectors. Proportions and rest poses differ too: tools lie across the view, not along it.

MuJoCo collides with the convex hull of each mesh, so every piece that matters for contact is convex
(a surface of revolution is split where its profile stops being concave; a swept tube is one mesh per
segment); rendering shows the true mesh. A few pieces that are not convex (whisk wires, bristle and
string fields, saw teeth) collide as their hull, which is what a gripper would meet anyway.

The contract is sim/objects.py's: a seeded builder returns an `ObjectSpec` in the object's own frame
(metres, z up, origin at the footprint centre, resting on z = 0), every geom carries its part name, and
`yaw_range` keeps the parts its tasks name in view of a camera looking along +x.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import cv2
import numpy as np

from ovalgrasp.codecs import encode_png

from . import textures
from .objects import Geom, ObjectSpec


@dataclass
class MeshGeom(Geom):
    """A mesh part: vertices (flat x y z …) and triangles (flat i j k …) in the object frame."""
    vertices: tuple[float, ...] = ()
    faces: tuple[int, ...] = ()
    texcoord: tuple[float, ...] | None = None  # flat u v … per vertex, for textured meshes

    def points(self) -> np.ndarray:
        return np.asarray(self.vertices, float).reshape(-1, 3)


def geom_points(g: Geom) -> np.ndarray:
    """Corner points of a geom of this family (meshes, and axis-aligned boxes for barcodes), object frame."""
    if isinstance(g, MeshGeom):
        return g.points()
    if g.kind != "box" or g.euler is not None or g.fromto is not None:
        raise ValueError(f"unsupported primitive in the unseen family: {g.kind}")
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * np.array(g.size)
    return corners + np.array(g.pos)


# --- colours ------------------------------------------------------------------------------------
CERAMIC = [(0.93, 0.92, 0.88), (0.22, 0.36, 0.62), (0.72, 0.22, 0.2), (0.36, 0.56, 0.46), (0.86, 0.8, 0.62)]
PLASTIC = [(0.9, 0.3, 0.35), (0.25, 0.6, 0.9), (0.3, 0.75, 0.45), (0.95, 0.8, 0.25), (0.55, 0.35, 0.75),
           (0.98, 0.55, 0.2), (0.12, 0.62, 0.6)]
STEEL = [(0.8, 0.81, 0.82), (0.68, 0.69, 0.72), (0.56, 0.57, 0.6)]
RUBBER = [(0.08, 0.08, 0.09), (0.16, 0.16, 0.18), (0.55, 0.1, 0.1), (0.12, 0.25, 0.5)]
TIMBER = [(0.74, 0.56, 0.36), (0.52, 0.34, 0.2), (0.84, 0.7, 0.5)]
FABRIC = [(0.1, 0.12, 0.2), (0.55, 0.08, 0.12), (0.1, 0.35, 0.2), (0.2, 0.2, 0.22), (0.85, 0.75, 0.2)]


def _tint(rng: np.random.Generator, palette, jitter: float = 0.05) -> tuple[float, float, float, float]:
    base = np.array(palette[int(rng.integers(len(palette)))])
    c = np.clip(base + rng.uniform(-jitter, jitter, 3), 0.03, 0.97)
    return (float(c[0]), float(c[1]), float(c[2]), 1.0)


def _darker(c, f: float = 0.45):
    return (c[0] * f, c[1] * f, c[2] * f, 1.0)


# --- rotations ----------------------------------------------------------------------------------
def rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def rot_to(d) -> np.ndarray:
    """The rotation taking +z onto the direction d."""
    d = np.asarray(d, float) / np.linalg.norm(d)
    z = np.array([0.0, 0, 1])
    v, c = np.cross(z, d), float(z @ d)
    if np.linalg.norm(v) < 1e-9:
        return np.eye(3) if c > 0 else rot_x(math.pi)
    vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + vx + vx @ vx / (1 + c)


ALONG_X = rot_y(math.pi / 2)  # local z → +x, local +x → −z (so local angle 0 points down)
ALONG_Y = rot_x(-math.pi / 2)  # local z → +y, local +y → −z (so local angle π/2 points down)
IDENTITY = np.eye(3)


# --- mesh construction --------------------------------------------------------------------------
def _tube(rings, loop: bool = False, wrap: bool = True, caps: bool = True):
    """Vertices and triangles of a closed surface through `rings` (each (n,3), or (1,3) for a point).

    Consecutive rings are joined by quads; an open chain is closed by a fan at each end. `wrap=False`
    means each ring repeats its first point at the end (a texture seam) and is not wrapped around.
    Returns (V, F, ring_vertex_count).
    """
    V, idx, F = [], [], []
    for ring in rings:
        ring = np.atleast_2d(np.asarray(ring, float))
        idx.append((len(V), len(ring)))
        V.extend(ring)
    n_ring = len(V)

    def count(n):
        return n if wrap else n - 1

    def strip(a, b):
        (sa, na), (sb, nb) = a, b
        if na > 1 and nb > 1:
            for k in range(count(na)):
                k1 = (k + 1) % na
                F.append((sa + k, sa + k1, sb + k1))
                F.append((sa + k, sb + k1, sb + k))
        elif na == 1 and nb > 1:
            for k in range(count(nb)):
                F.append((sa, sb + (k + 1) % nb, sb + k))
        elif na > 1 and nb == 1:
            for k in range(count(na)):
                F.append((sa + k, sa + (k + 1) % na, sb))

    for a, b in zip(idx[:-1], idx[1:]):
        strip(a, b)
    if loop:
        strip(idx[-1], idx[0])
    elif caps:
        (s, n), (e, m) = idx[0], idx[-1]
        if n > 1:
            V.append(np.mean(V[s:s + count(n)], axis=0))
            c = len(V) - 1
            for k in range(count(n)):
                F.append((c, s + (k + 1) % n, s + k))
        if m > 1:
            V.append(np.mean(V[e:e + count(m)], axis=0))
            c = len(V) - 1
            for k in range(count(m)):
                F.append((c, e + k, e + (k + 1) % m))
    return np.array(V), np.array(F, int), n_ring


def _signed_volume(V: np.ndarray, F: np.ndarray) -> float:
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6)


def _mesh(part: str, V: np.ndarray, F: np.ndarray, rgba, material: str | None = None, uv=None) -> MeshGeom:
    if _signed_volume(V, F) < 0:  # outward normals everywhere
        F = F[:, ::-1]
    return MeshGeom(part=part, kind="mesh", size=(), rgba=tuple(float(x) for x in rgba), material=material,
                    vertices=tuple(np.round(V, 6).ravel().tolist()), faces=tuple(int(i) for i in F.ravel()),
                    texcoord=None if uv is None else tuple(np.round(np.asarray(uv, float), 5).ravel().tolist()))


def _place(V: np.ndarray, M=IDENTITY, t=(0.0, 0.0, 0.0)) -> np.ndarray:
    return np.asarray(V, float) @ np.asarray(M, float).T + np.asarray(t, float)


def _circle(z: float, r: float, sides: int, phase: float, ridges: float = 0.0, seam: bool = False) -> np.ndarray:
    if r < 1e-6:
        return np.array([[0.0, 0.0, z]])
    k = np.arange(sides + 1 if seam else sides)
    th = phase + 2 * math.pi * k / sides
    rr = r * (1 + ridges * (k % 2))
    return np.stack([rr * np.cos(th), rr * np.sin(th), np.full(len(k), z)], axis=1)


def _concave_runs(profile: np.ndarray) -> list[list[int]]:
    """Split a (z, r) profile into runs on which r(z) is concave, so each run revolves to a convex solid."""
    slopes = np.diff(profile[:, 1]) / np.diff(profile[:, 0])
    runs, start = [], 0
    for k in range(1, len(slopes)):
        if slopes[k] > slopes[k - 1] + 1e-9:
            runs.append(list(range(start, k + 1)))
            start = k
    runs.append(list(range(start, len(profile))))
    return runs


def revolve(part: str, profile, rgba, M=IDENTITY, t=(0.0, 0.0, 0.0), sides: int = 24, down: float = 0.0,
            split: bool = True, ridges: float = 0.0, material: str | None = None, uv: bool = False) -> list[MeshGeom]:
    """A solid of revolution about local z from (z, r) samples (z increasing), placed by (M, t).

    `down` is the local angle that ends up facing down (for lying objects): a flat facet is put there so the
    polygonal solid rests instead of rocking on an edge.
    """
    prof = np.asarray(profile, float)
    if np.any(np.diff(prof[:, 0]) <= 0):
        raise ValueError("profile z must increase")
    phase = down + math.pi / sides
    geoms = []
    for run in (_concave_runs(prof) if split else [list(range(len(prof)))]):
        rings = [_circle(z, r, sides, phase, ridges, seam=uv) for z, r in prof[run]]
        V, F, n_ring = _tube(rings, wrap=not uv)
        tex = None
        if uv:
            z0, z1 = prof[run[0], 0], prof[run[-1], 0]
            tex = []
            for z, r in prof[run]:
                n = len(_circle(z, r, sides, phase, seam=True))
                tex += [(k / sides, 1 - (z - z0) / (z1 - z0)) for k in range(n)]
            tex += [(0.5, 0.5)] * (len(V) - n_ring)
        geoms.append(_mesh(part, _place(V, M, t), F, rgba, material, tex))
    return geoms


def loft(part: str, rings, rgba, M=IDENTITY, t=(0.0, 0.0, 0.0), material: str | None = None) -> MeshGeom:
    """One closed mesh through the given rings (same vertex count), e.g. a tapered handle."""
    V, F, _ = _tube(rings)
    return _mesh(part, _place(V, M, t), F, rgba, material)


def _convex_ccw(poly) -> np.ndarray:
    p = np.asarray(poly, float)
    area = 0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
    if area < 0:
        p = p[::-1]
    e = np.roll(p, -1, axis=0) - p
    cross = e[:, 0] * np.roll(e[:, 1], -1) - e[:, 1] * np.roll(e[:, 0], -1)
    if np.any(cross < -1e-12):
        raise ValueError("polygon is not convex")
    return p


def _poly_rings(poly, z0: float, z1: float):
    p = _convex_ccw(poly)
    return [np.column_stack([p, np.full(len(p), z0)]), np.column_stack([p, np.full(len(p), z1)])]


def prism(part: str, poly, z0: float, z1: float, rgba, M=IDENTITY, t=(0.0, 0.0, 0.0),
          material: str | None = None) -> MeshGeom:
    """A convex polygon (local x, y) extruded from z0 to z1, placed by (M, t)."""
    return loft(part, _poly_rings(poly, z0, z1), rgba, M, t, material)


def prism_field(part: str, pieces, rgba, M=IDENTITY, t=(0.0, 0.0, 0.0)) -> MeshGeom:
    """Many small prisms [(poly, z0, z1), …] as one mesh (bristles, strings, teeth): collides as its hull."""
    Vs, Fs, n = [], [], 0
    for poly, z0, z1 in pieces:
        V, F, _ = _tube(_poly_rings(poly, z0, z1))
        Vs.append(V)
        Fs.append(F + n)
        n += len(V)
    return _mesh(part, _place(np.vstack(Vs), M, t), np.vstack(Fs), rgba)


def _rect(x0, x1, y0, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def _rounded_rect(w: float, h: float, k: float = 0.3):
    """An octagon w × h with cut corners (a handle's cross-section), centred, in local (x, y)."""
    a, b = w / 2, h / 2
    c = k * min(a, b)
    return [(a, b - c), (a - c, b), (-a + c, b), (-a, b - c), (-a, -b + c), (-a + c, -b), (a - c, -b), (a, -b + c)]


def _section_x(poly, x: float, zc: float = 0.0) -> np.ndarray:
    """A cross-section polygon (y, z) placed in the plane x = const (for lofts along x)."""
    p = _convex_ccw(poly)
    return np.column_stack([np.full(len(p), x), p[:, 0], p[:, 1] + zc])


def sweep(part: str, path, rgba, r, r2=None, sides: int = 10, up=(0.0, 0.0, 1.0), loop: bool = False,
          segmented: bool = True) -> list[MeshGeom]:
    """A tube along a polyline: one mesh per segment (each nearly convex), or one mesh for the whole path.

    Cross-sections are ellipses with semi-axis `r` along the transported normal (seeded by `up`) and `r2`
    along the binormal; both may vary per point (a tapering spout).
    """
    P = np.asarray(path, float)
    n = len(P)
    ra = np.broadcast_to(np.asarray(r, float), (n,))
    rb = ra if r2 is None else np.broadcast_to(np.asarray(r2, float), (n,))
    T = np.empty_like(P)
    for i in range(n):
        if loop:
            d = P[(i + 1) % n] - P[i - 1]
        else:
            d = P[min(i + 1, n - 1)] - P[max(i - 1, 0)]
        T[i] = d / np.linalg.norm(d)
    N = np.empty_like(P)
    prev = np.asarray(up, float)
    for i in range(n):
        v = prev - (prev @ T[i]) * T[i]
        if np.linalg.norm(v) < 1e-8:
            v = np.cross(T[i], [1.0, 0, 0]) if abs(T[i][0]) < 0.9 else np.cross(T[i], [0, 1.0, 0])
        N[i] = v / np.linalg.norm(v)
        prev = N[i]
    B = np.cross(T, N)
    phi = 2 * math.pi * np.arange(sides) / sides
    rings = [P[i] + np.outer(ra[i] * np.cos(phi), N[i]) + np.outer(rb[i] * np.sin(phi), B[i]) for i in range(n)]
    if not segmented:
        V, F, _ = _tube(rings, loop=loop)
        return [_mesh(part, V, F, rgba)]
    pairs = list(zip(range(n - 1), range(1, n))) + ([(n - 1, 0)] if loop else [])
    out = []
    for i, j in pairs:
        V, F, _ = _tube([rings[i], rings[j]])
        out.append(_mesh(part, V, F, rgba))
    return out


def hollow(part: str, profile, wall: float, rgba, sectors: int = 18, M=IDENTITY, t=(0.0, 0.0, 0.0)
           ) -> list[MeshGeom]:
    """An open-topped container: a floor disc and the wall as convex sectors, from the outer (z, r) profile."""
    prof = np.asarray(profile, float)
    out = []
    for (z0, r0), (z1, r1) in zip(prof[:-1], prof[1:]):
        for j in range(sectors):
            a0, a1 = 2 * math.pi * j / sectors, 2 * math.pi * (j + 1) / sectors

            def quad(z, r):
                return [(r * math.cos(a0), r * math.sin(a0), z), (r * math.cos(a1), r * math.sin(a1), z),
                        ((r - wall) * math.cos(a1), (r - wall) * math.sin(a1), z),
                        ((r - wall) * math.cos(a0), (r - wall) * math.sin(a0), z)]
            V, F, _ = _tube([quad(z0, r0), quad(z1, r1)])
            out.append(_mesh(part, _place(V, M, t), F, rgba))
    (z0, r0), (z1, r1) = prof[0], prof[1]
    r_floor = r0 + (r1 - r0) * wall / (z1 - z0) - wall * 0.5
    out += revolve(part, [(z0, r0), (z0 + wall, r_floor)], rgba, M, t, sides=sectors)
    return out


def _bezier(points, n: int) -> np.ndarray:
    """A Bézier curve of any degree through n samples."""
    P = np.asarray(points, float)
    s = np.linspace(0, 1, n)[:, None]
    deg = len(P) - 1
    return sum(math.comb(deg, k) * s ** k * (1 - s) ** (deg - k) * P[k] for k in range(deg + 1))


def _finish(type_name: str, parts: list[str], geoms: list[Geom], mass: float, yaw_range, friction: float = 0.9,
            tex: dict[str, bytes] | None = None, barcode: str | None = None) -> ObjectSpec:
    """Move the object so its footprint is centred on the origin and it rests on z = 0."""
    pts = np.vstack([geom_points(g) for g in geoms])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    shift = np.array([-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2]])
    for g in geoms:
        if isinstance(g, MeshGeom):
            g.vertices = tuple(np.round(g.points() + shift, 6).ravel().tolist())
        else:
            g.pos = tuple(float(v) for v in np.array(g.pos) + shift)
    if set(g.part for g in geoms) != set(parts):
        raise AssertionError(f"{type_name}: geoms name parts {sorted(set(g.part for g in geoms))}, declared {parts}")
    return ObjectSpec(type_name, parts, geoms, mass=float(mass), friction=friction, textures=dict(tex or {}),
                      barcode=barcode, yaw_range=tuple(float(v) for v in yaw_range))


# Yaw ranges for a camera looking along +x.
def _across(rng):  # a long object lying across the view, either end to the left
    return (math.pi / 2 - 0.6, math.pi / 2 + 0.6) if rng.random() < 0.5 else (-math.pi / 2 - 0.6, -math.pi / 2 + 0.6)


def _sideways(rng):  # features at ±x of the object (spout and handle) seen side-on
    return (1.0, 2.1) if rng.random() < 0.5 else (-2.1, -1.0)


FACING = (-0.4, 0.4)  # the −x face (label, barcode) towards the camera
ANY = (-math.pi, math.pi)


def _dots_image(rgb, hole=(25, 25, 25)) -> np.ndarray:
    img = np.empty((128, 512, 3), np.uint8)
    img[:] = (np.array(rgb[:3]) * 255).astype(np.uint8)
    for row in range(6):
        for col in range(32):
            cv2.circle(img, (8 + col * 16 + (8 if row % 2 else 0), 12 + row * 20), 4, hole, -1, cv2.LINE_AA)
    return img


def _u(rng, a, b) -> float:
    return float(rng.uniform(a, b))


# --- the builders -------------------------------------------------------------------------------
def teapot(rng):
    R, H = _u(rng, 0.065, 0.08), _u(rng, 0.085, 0.115)
    c = _tint(rng, CERAMIC)
    knob_c = c if rng.random() < 0.5 else _tint(rng, RUBBER + TIMBER)
    g = revolve("body", [(0, .55 * R), (.07 * H, .8 * R), (.28 * H, .97 * R), (.5 * H, R), (.72 * H, .93 * R),
                         (.9 * H, .72 * R), (H, .52 * R)], c, sides=28)
    g += revolve("lid", [(H - .003, .53 * R), (H + .008, .5 * R), (H + .017, .34 * R), (H + .02, .15 * R)], c, sides=28)
    g += revolve("knob", [(H + .018, .007), (H + .024, .013), (H + .032, .012), (H + .037, 0.0)], knob_c, sides=16)
    tip = (R + _u(rng, 0.06, 0.08), 0, _u(rng, 0.85, 0.95) * H)
    spout = _bezier([(.8 * R, 0, .3 * H), (R + .045, 0, .32 * H), tip], 7)
    g += sweep("spout", spout, c, np.linspace(0.014, 0.0065, 7), up=(0, 1, 0), sides=12)
    rho = _u(rng, 0.3, 0.36) * H
    cx = -R - 0.004
    arc = [(cx + rho * math.cos(a), 0, .52 * H + rho * math.sin(a)) for a in np.linspace(1.25, 2 * math.pi - 1.25, 7)]
    path = [(arc[0][0] + .014, 0, arc[0][2])] + arc + [(arc[-1][0] + .014, 0, arc[-1][2])]
    g += sweep("handle", path, c, 0.0075, 0.0055, up=(0, 1, 0))
    return _finish("teapot", ["body", "lid", "knob", "spout", "handle"], g, _u(rng, 0.6, 0.9), _sideways(rng))


def saucepan(rng):
    R, H = _u(rng, 0.07, 0.09), _u(rng, 0.065, 0.085)
    c = _tint(rng, STEEL + [(0.15, 0.15, 0.16)])
    hc = _tint(rng, RUBBER + TIMBER)
    g = hollow("body", [(0, R), (H, 1.03 * R)], 0.003, c, sectors=20)
    L, a = _u(rng, 0.16, 0.2), _u(rng, 0.1, 0.22)
    z0 = 0.78 * H
    x0 = R - 0.006
    end = (x0 + L * math.cos(a), z0 + L * math.sin(a))
    rings = [_section_x(_rounded_rect(0.02, 0.013), x0, 0), _section_x(_rounded_rect(0.028, 0.01), 0, 0)]
    rings[0][:, 2] += z0
    rings[1][:, 0] = end[0]
    rings[1][:, 2] += end[1]
    g.append(loft("handle", rings, hc))
    g.append(prism("handle", _rect(x0 - 0.004, x0 + 0.03, -0.014, 0.014), z0 - 0.012, z0 + 0.01, c))
    return _finish("saucepan", ["body", "handle"], g, _u(rng, 0.7, 1.0), _sideways(rng))


def watering_can(rng):
    R, H = _u(rng, 0.065, 0.08), _u(rng, 0.15, 0.19)
    c = _tint(rng, PLASTIC + STEEL)
    g = revolve("body", [(0, .94 * R), (.012, R), (.78 * H, .96 * R), (H, .72 * R)], c, sides=26)
    g += revolve("body", [(H - .01, .38 * R), (H + .016, .38 * R)], c, sides=18)
    Ls, b = _u(rng, 0.17, 0.22), _u(rng, 0.75, 0.95)
    p0 = np.array([.7 * R, 0, .15 * H])
    d = np.array([math.cos(b), 0, math.sin(b)])
    p1 = p0 + d * (R * .3 + Ls)
    g += sweep("spout", [p0 + d * s for s in np.linspace(0, np.linalg.norm(p1 - p0), 4)], c,
               np.linspace(0.013, 0.008, 4), up=(0, 1, 0), sides=12)
    g += revolve("spout", [(0, 0.009), (0.022, 0.021), (0.028, 0.021)], _darker(c, 0.8), rot_to(d), p1, sides=16)
    path = _bezier([(-.75 * R, 0, .3 * H), (-1.5 * R, 0, .65 * H), (-1.1 * R, 0, H + .07), (0, 0, H + .07),
                    (.6 * R, 0, .95 * H)], 9)
    g += sweep("handle", path, c, 0.009, 0.007, up=(0, 1, 0))
    return _finish("watering can", ["body", "handle", "spout"], g, _u(rng, 0.5, 0.8), _sideways(rng))


def whisk(rng):
    Lh, rh = _u(rng, 0.1, 0.13), _u(rng, 0.011, 0.014)
    Lw, Rw = _u(rng, 0.13, 0.17), _u(rng, 0.028, 0.038)
    hc = _tint(rng, PLASTIC + TIMBER + RUBBER)
    steel = _tint(rng, STEEL, 0.02)
    g = revolve("handle", [(0, .7 * rh), (.006, rh), (.5 * Lh, .92 * rh), (Lh - .01, .8 * rh), (Lh, .55 * rh)], hc,
                ALONG_X, sides=16)
    g += revolve("handle", [(Lh - .004, .5 * rh), (Lh + .012, .45 * rh)], steel, ALONG_X, sides=12)
    x0 = Lh + 0.008
    s = np.linspace(0, 1, 13)
    rho = Rw * np.sin(math.pi * s ** 1.4)
    n_loops = int(rng.integers(3, 6))
    for j in range(n_loops):
        phi = math.pi * j / n_loops + 0.2
        e = np.array([0, math.cos(phi), math.sin(phi)])
        side_a = [np.array([x0 + Lw * si, 0, 0]) + ri * e for si, ri in zip(s, rho)]
        side_b = [np.array([x0 + Lw * si, 0, 0]) - ri * e for si, ri in zip(s[-2:0:-1], rho[-2:0:-1])]
        g += sweep("wires", side_a + side_b, steel, 0.0012, sides=6, up=np.cross([1, 0, 0], e), loop=True,
                   segmented=False)
    return _finish("whisk", ["handle", "wires"], g, _u(rng, 0.08, 0.14), _across(rng))


def umbrella(rng):
    Lg, Ls, Lc = _u(rng, 0.09, 0.12), _u(rng, 0.03, 0.06), _u(rng, 0.42, 0.52)
    fabric = _tint(rng, FABRIC)
    hc = _tint(rng, RUBBER + TIMBER)
    steel = _tint(rng, STEEL, 0.02)
    g = revolve("handle", [(0, .011), (.01, .014), (Lg - .01, .013), (Lg, .009)], hc, ALONG_X, sides=14)
    if rng.random() < 0.5:  # a crook lying flat
        rho = _u(rng, 0.032, 0.042)
        hook = [(-rho * math.sin(a) + 0.004, -rho + rho * math.cos(a), 0) for a in np.linspace(0, math.pi, 8)]
        g += sweep("handle", hook, hc, 0.0105, up=(0, 0, 1))
    z0 = Lg + Ls
    g += revolve("shaft", [(Lg - .004, .005), (z0 + .01, .005)], steel, ALONG_X, sides=10)
    Rc = _u(rng, 0.024, 0.03)
    g += revolve("canopy", [(z0, .01), (z0 + .08 * Lc, .7 * Rc), (z0 + .3 * Lc, Rc), (z0 + .85 * Lc, .55 * Rc),
                            (z0 + Lc, .006)], fabric, ALONG_X, sides=16, ridges=0.18)  # folded fabric
    g += revolve("canopy", [(z0 + .5 * Lc, .84 * Rc), (z0 + .5 * Lc + .012, .82 * Rc)], _darker(fabric, 0.6), ALONG_X,
                 sides=16)  # the strap
    g += revolve("tip", [(z0 + Lc - .004, .0045), (z0 + Lc + .03, .0018)], steel, ALONG_X, sides=10)
    return _finish("umbrella", ["handle", "shaft", "canopy", "tip"], g, _u(rng, 0.3, 0.45), _across(rng))


def spray_can(rng):
    R, H = _u(rng, 0.026, 0.033), _u(rng, 0.15, 0.2)
    c = _tint(rng, PLASTIC + STEEL)
    g = revolve("body", [(0, .92 * R), (.006, R), (.85 * H, R), (.93 * H, .75 * R), (H, .42 * R)], c, sides=28)
    nc = _tint(rng, PLASTIC + RUBBER)
    g += revolve("nozzle", [(H - .002, .34 * R), (H + .016, .34 * R), (H + .02, .24 * R)], nc, sides=16)
    g += revolve("nozzle", [(0, .003), (.006, .003)], _darker(nc, 0.3), ALONG_X, (.34 * R - .002, 0, H + .01), sides=8)
    g += revolve("label", [(.22 * H, R + .0012), (.72 * H, R + .0012)], (1, 1, 1, 1), sides=28, material="label", uv=True)
    tex = {"label": encode_png(textures.label_image(rng, _tint(rng, PLASTIC)[:3]))}
    return _finish("spray can", ["body", "nozzle", "label"], g, _u(rng, 0.3, 0.45), ANY, tex=tex)


def thermos(rng):
    R, H = _u(rng, 0.034, 0.043), _u(rng, 0.2, 0.27)
    c = _tint(rng, STEEL + PLASTIC)
    cap_c = _tint(rng, RUBBER + PLASTIC)
    g = revolve("body", [(0, .93 * R), (.008, R), (.8 * H, R), (.86 * H, .9 * R)], c, sides=28)
    g += revolve("body", [(.3 * H, R + .0015), (.42 * H, R + .0015)], _darker(c, 0.6), sides=28)
    g += revolve("cap", [(.85 * H, .95 * R), (H - .006, .95 * R), (H, .85 * R)], cap_c, sides=28)
    return _finish("thermos", ["body", "cap"], g, _u(rng, 0.45, 0.7), ANY)


def cleaver(rng):
    Lb, hb, Lh = _u(rng, 0.16, 0.2), _u(rng, 0.07, 0.09), _u(rng, 0.1, 0.12)
    tb = _u(rng, 0.0025, 0.0035)
    steel = _tint(rng, STEEL, 0.02)
    hc = _tint(rng, RUBBER + TIMBER)
    hh = 0.018
    e = -(hb - 0.012)
    blade = [(0, e), (Lb - .015, e - .004), (Lb, e + .01), (Lb, .004), (Lb - .01, .012), (0, .012)]
    g = [prism("blade", blade, hh / 2 - tb / 2, hh / 2 + tb / 2, steel)]
    rings = [_section_x(_rounded_rect(0.024, hh), 0.006, hh / 2), _section_x(_rounded_rect(0.026, hh * 1.05), -Lh, hh / 2)]
    g.append(loft("handle", rings, hc))
    for x in np.linspace(-0.2 * Lh, -0.8 * Lh, 3):
        g += revolve("handle", [(hh - .001, .0032), (hh + .0012, .0028)], steel, IDENTITY, (x, 0, 0), sides=10)
    return _finish("cleaver", ["blade", "handle"], g, _u(rng, 0.35, 0.55), _across(rng))


def mallet(rng):
    Lh, Lhd, Rh = _u(rng, 0.22, 0.28), _u(rng, 0.09, 0.12), _u(rng, 0.028, 0.038)
    hc = _tint(rng, TIMBER)
    head_c = _tint(rng, RUBBER + TIMBER + [(0.92, 0.92, 0.9)])
    g = revolve("handle", [(0, .012), (.008, .0135), (Lh * .6, .012), (Lh, .0105)], hc, ALONG_X, sides=14)
    g += revolve("head", [(-Lhd / 2, .85 * Rh), (-Lhd / 2 + .006, Rh), (Lhd / 2 - .006, Rh), (Lhd / 2, .85 * Rh)],
                 head_c, ALONG_Y, (Lh + Rh - 0.012, 0, 0), sides=20, down=math.pi / 2)
    return _finish("mallet", ["head", "handle"], g, _u(rng, 0.35, 0.6), _across(rng))


def ice_cream_scoop(rng):
    Lh, R = _u(rng, 0.1, 0.12), _u(rng, 0.025, 0.03)
    hc = _tint(rng, PLASTIC + RUBBER)
    steel = _tint(rng, STEEL, 0.02)
    g = revolve("handle", [(0, .012), (.008, .016), (.06, .017), (Lh - .015, .012), (Lh, .008)], hc, ALONG_X, sides=16)
    xb = Lh + 0.03 + R
    g += sweep("handle", [(Lh - .008, 0, 0), (xb - .8 * R, 0, .002)], steel, 0.005)
    bowl = [(-R * math.cos(a), R * math.sin(a)) for a in np.linspace(0, math.pi / 2, 7)]
    g += revolve("bowl", bowl, steel, IDENTITY, (xb, 0, 0.004), sides=20)
    g += revolve("bowl", [(0, .88 * R), (.0008, .88 * R)], _darker(steel, 0.55), IDENTITY, (xb, 0, 0.004), sides=20)
    return _finish("ice-cream scoop", ["handle", "bowl"], g, _u(rng, 0.15, 0.25), _across(rng))


def tongs(rng):
    L, w = _u(rng, 0.22, 0.28), _u(rng, 0.018, 0.024)
    gap, th = _u(rng, 0.045, 0.065), 0.0018
    steel = _tint(rng, STEEL, 0.02)
    grip = _tint(rng, RUBBER + PLASTIC)
    tipc = _tint(rng, PLASTIC + RUBBER) if rng.random() < 0.5 else steel
    xs = 0.58 * L

    def arm_upper(x0, x1, part, colour, wid0, wid1):
        z0 = 0.006 + (gap - 0.006) * x0 / L
        z1 = 0.006 + (gap - 0.006) * x1 / L
        rings = [np.array([[x0, -wid0 / 2, z0], [x0, wid0 / 2, z0], [x0, wid0 / 2, z0 + th], [x0, -wid0 / 2, z0 + th]]),
                 np.array([[x1, -wid1 / 2, z1], [x1, wid1 / 2, z1], [x1, wid1 / 2, z1 + th], [x1, -wid1 / 2, z1 + th]])]
        return loft(part, rings, colour)
    g = [prism("handle", _rect(0, xs, -w / 2, w / 2), 0, th, grip),
         prism("tips", [(xs, -w / 2), (L - .012, -.6 * w), (L, -.3 * w), (L, .3 * w), (L - .012, .6 * w), (xs, w / 2)],
               0, th, tipc),
         arm_upper(0, xs, "handle", grip, w, w), arm_upper(xs, L, "tips", tipc, w, 1.15 * w)]
    g += revolve("handle", [(-w / 2 - .002, .008), (w / 2 + .002, .008)], steel, ALONG_Y, (-0.004, 0, 0.008), sides=14,
                 down=math.pi / 2)
    return _finish("tongs", ["handle", "tips"], g, _u(rng, 0.12, 0.2), _across(rng))


def colander(rng):
    R, D = _u(rng, 0.1, 0.12), _u(rng, 0.07, 0.09)
    c = _tint(rng, PLASTIC + STEEL)
    zf = 0.014
    g = revolve("bowl", [(zf, .55 * R), (zf + .3 * D, .8 * R), (zf + .7 * D, .95 * R), (zf + D, R)], (1, 1, 1, 1),
                sides=32, split=False, material="holes", uv=True)
    g += revolve("bowl", [(zf + D, .97 * R), (zf + D + .0008, .97 * R)], _darker(c, 0.5), sides=32)
    g += revolve("bowl", [(zf + D - .004, R + .004), (zf + D, R + .005)], c, sides=32)
    g += revolve("base", [(0, .42 * R), (zf + .002, .45 * R)], c, sides=24)
    for side in (1, -1):
        zr = zf + D - 0.006
        loop = [(0.026 * math.cos(a), side * (R - 0.004 + 0.024 * math.sin(a)), zr) for a in np.linspace(0, math.pi, 7)]
        g += sweep("handles", loop, c, 0.0055, 0.004, up=(0, 0, 1))
    tex = {"holes": encode_png(_dots_image(c))}
    return _finish("colander", ["bowl", "handles", "base"], g, _u(rng, 0.25, 0.4), (-0.5, 0.5), tex=tex)


def rolling_pin(rng):
    Lr, Rr, Lg = _u(rng, 0.2, 0.26), _u(rng, 0.024, 0.03), _u(rng, 0.075, 0.095)
    wood = _tint(rng, TIMBER)
    hc = wood if rng.random() < 0.5 else _tint(rng, PLASTIC + RUBBER)
    g = revolve("roller", [(0, .92 * Rr), (.01, Rr), (Lr - .01, Rr), (Lr, .92 * Rr)], wood, ALONG_X, sides=20)
    left = [(-Lg, .008), (-Lg + .01, .014), (-.035, .015), (-.01, .011), (.004, .009)]
    g += revolve("handles", left, hc, ALONG_X, sides=16)
    right = [(Lr - z, r) for z, r in reversed(left)]
    g += revolve("handles", right, hc, ALONG_X, sides=16)
    return _finish("rolling pin", ["roller", "handles"], g, _u(rng, 0.4, 0.7), _across(rng), friction=1.2)


def measuring_cup(rng):
    R, H = _u(rng, 0.042, 0.052), _u(rng, 0.06, 0.08)
    c = _tint(rng, PLASTIC + STEEL)
    g = hollow("body", [(0, .9 * R), (H, R)], 0.0025, c, sectors=18)
    L, w = _u(rng, 0.08, 0.1), 0.022
    end = [(R + L - w / 2 + w / 2 * math.cos(a), w / 2 * math.sin(a)) for a in np.linspace(-math.pi / 2, math.pi / 2, 7)]
    g.append(prism("handle", [(R - .004, -w / 2)] + end + [(R - .004, w / 2)], H - .004, H, c))
    g.append(prism("spout", [(-R - .014, 0), (-R + .003, -.016), (-R + .003, .016)], H - .0035, H + .001, c))
    return _finish("measuring cup", ["body", "handle", "spout"], g, _u(rng, 0.08, 0.15), _sideways(rng))


def fork(rng):
    Lh, Lt = _u(rng, 0.09, 0.11), _u(rng, 0.03, 0.04)
    n_tines = int(rng.integers(3, 5))
    hc = _tint(rng, PLASTIC + TIMBER + RUBBER)
    steel = _tint(rng, STEEL, 0.02)
    rings = [_section_x(_rounded_rect(0.018, 0.012), 0, 0.006), _section_x(_rounded_rect(0.011, 0.006), Lh, 0.003)]
    g = [loft("handle", rings, hc)]
    t = 0.0025
    g.append(prism("handle", [(Lh - .006, -.004), (Lh + .025, -.011), (Lh + .025, .011), (Lh - .006, .004)], 0, t, steel))
    hw = 0.024
    g.append(prism("tines", _rect(Lh + .025, Lh + .034, -hw / 2, hw / 2), 0, t, steel))
    pitch = hw / n_tines
    pieces = [(_rect(Lh + .033, Lh + .034 + Lt, -hw / 2 + k * pitch + .0008, -hw / 2 + (k + 1) * pitch - .0008), 0, t)
              for k in range(n_tines)]
    g.append(prism_field("tines", pieces, steel))
    return _finish("fork", ["handle", "tines"], g, _u(rng, 0.04, 0.07), _across(rng))


def pliers(rng):
    Lj, Lh = _u(rng, 0.055, 0.07), _u(rng, 0.11, 0.13)
    steel = _tint(rng, STEEL, 0.02)
    grip = _tint(rng, PLASTIC + RUBBER)
    zt = (0.001, 0.011)
    g = [prism("jaws", [(0, 0), (Lj, 0), (Lj, .003), (0, .009)], *zt, steel),
         prism("jaws", [(0, -.009), (Lj, -.003), (Lj, 0), (0, 0)], *zt, steel)]
    g += revolve("pivot", [(0, .011), (.013, .011)], _darker(steel, 0.8), sides=16)
    for side in (1, -1):
        path = [(-0.004, side * 0.004, 0.006), (-0.04, side * 0.011, 0.006), (-0.085, side * 0.02, 0.006),
                (-Lh, side * 0.028, 0.006)]
        g += sweep("handles", path, grip, 0.0055, 0.0075, up=(0, 0, 1))
    return _finish("pliers", ["handles", "jaws", "pivot"], g, _u(rng, 0.15, 0.25), _across(rng))


def saw(rng):
    Lb, hb0, hb1 = _u(rng, 0.3, 0.36), _u(rng, 0.09, 0.11), _u(rng, 0.05, 0.065)
    steel = _tint(rng, STEEL, 0.02)
    hc = _tint(rng, PLASTIC + TIMBER)
    yb, hz, tb = -0.05, 0.022, 0.0012
    z0, z1 = hz / 2 - tb / 2, hz / 2 + tb / 2
    g = [prism("blade", [(0, yb), (Lb, yb), (Lb, yb + hb1), (0, yb + hb0)], z0, z1, steel)]
    teeth = [([(x, yb + .0005), (x + .002, yb - .0035), (x + .004, yb + .0005)], z0, z1)
             for x in np.arange(0.004, Lb - 0.004, 0.004)]
    g.append(prism_field("blade", teeth, steel))
    top = yb + hb0 + 0.01
    bars = [[(-0.012, yb - 0.005), (0.012, yb - 0.005), (0.012, top), (-0.012, top)],
            [(-0.105, yb + 0.01), (-0.08, yb + 0.01), (-0.085, top - 0.005), (-0.11, top - 0.012)],
            [(-0.1, top - 0.028), (-0.011, top - 0.024), (-0.011, top), (-0.098, top - 0.004)],
            [(-0.105, yb - 0.005), (-0.011, yb - 0.005), (-0.011, yb + 0.018), (-0.103, yb + 0.022)]]
    g += [prism("handle", b, 0, hz, hc) for b in bars]
    return _finish("saw", ["blade", "handle"], g, _u(rng, 0.35, 0.5), _across(rng))


def hairbrush(rng):
    Lh, a, b = _u(rng, 0.1, 0.12), _u(rng, 0.04, 0.05), _u(rng, 0.032, 0.04)
    c = _tint(rng, PLASTIC + TIMBER)
    pad = _tint(rng, RUBBER)
    pins = _tint(rng, [(0.1, 0.1, 0.1), (0.9, 0.9, 0.88), (0.4, 0.4, 0.42)])
    rings = [_section_x(_rounded_rect(0.022, 0.013), -Lh, 0.0065), _section_x(_rounded_rect(0.026, 0.015), 0.01, 0.0075)]
    g = [loft("handle", rings, c)]
    th = np.linspace(0, 2 * math.pi, 24, endpoint=False)
    xc = a - 0.004
    g.append(prism("head", np.column_stack([xc + a * np.cos(th), b * np.sin(th)]), 0, 0.014, c))
    g.append(prism("head", np.column_stack([xc + .88 * a * np.cos(th), .88 * b * np.sin(th)]), 0.014, 0.018, pad))
    pieces = []
    for x in np.arange(-0.8 * a, 0.8 * a + 1e-9, 0.008):
        for y in np.arange(-0.8 * b, 0.8 * b + 1e-9, 0.008):
            if (x / (.8 * a)) ** 2 + (y / (.8 * b)) ** 2 <= 1.0:
                pieces.append((_rect(xc + x - .0009, xc + x + .0009, y - .0009, y + .0009), 0.018, 0.031))
    g.append(prism_field("bristles", pieces, pins))
    return _finish("hairbrush", ["handle", "head", "bristles"], g, _u(rng, 0.08, 0.14), _across(rng))


def ketchup_bottle(rng):
    Ry, H = _u(rng, 0.03, 0.036), _u(rng, 0.16, 0.2)
    flat = np.diag([0.62, 1.0, 1.0])  # an oval bottle, broad face towards −x
    c = _tint(rng, [(0.8, 0.1, 0.08), (0.95, 0.8, 0.2), (0.85, 0.2, 0.1)], 0.04)
    g = revolve("body", [(0, .9 * Ry), (.01, Ry), (.5 * H, Ry), (.85 * H, .8 * Ry), (H, .38 * Ry)], c, flat, sides=28)
    g += revolve("label", [(.25 * H, Ry * 1.02), (.62 * H, Ry * 1.02)], (1, 1, 1, 1), np.diag([0.62 * 1.03, 1, 1]),
                 sides=28, material="label", uv=True)
    cap_c = _tint(rng, [(0.95, 0.95, 0.93), (0.1, 0.1, 0.1), (0.85, 0.15, 0.1)])
    g += revolve("cap", [(H - .003, .42 * Ry), (H + .022, .38 * Ry), (H + .026, .26 * Ry)], cap_c, sides=18)
    tex = {"label": encode_png(textures.label_image(rng, _tint(rng, PLASTIC)[:3]))}
    yaw = FACING if rng.random() < 0.5 else (math.pi - 0.4, math.pi + 0.4)
    return _finish("ketchup bottle", ["body", "cap", "label"], g, _u(rng, 0.35, 0.55), yaw, tex=tex)


def jar(rng):
    R, H = _u(rng, 0.035, 0.05), _u(rng, 0.08, 0.12)
    glass = _tint(rng, [(0.75, 0.82, 0.8), (0.6, 0.3, 0.25), (0.85, 0.6, 0.3)])
    lid_c = _tint(rng, [(0.85, 0.1, 0.1), (0.9, 0.85, 0.8), (0.2, 0.5, 0.25), (0.8, 0.7, 0.3)])
    g = revolve("body", [(0, .9 * R), (.008, R), (.8 * H, R), (.88 * H, .88 * R), (.92 * H, .84 * R)], glass, sides=28)
    g += revolve("lid", [(.9 * H, .9 * R), (H, .9 * R), (H + .004, .85 * R)], lid_c, sides=40, ridges=0.025)
    g += revolve("label", [(.2 * H, R + .0012), (.68 * H, R + .0012)], (1, 1, 1, 1), sides=28, material="label", uv=True)
    tex = {"label": encode_png(textures.label_image(rng, _tint(rng, PLASTIC + CERAMIC)[:3]))}
    return _finish("jar", ["body", "lid", "label"], g, _u(rng, 0.3, 0.5), ANY, tex=tex)


def milk_carton(rng):
    w, h, gable = _u(rng, 0.065, 0.08), _u(rng, 0.16, 0.21), _u(rng, 0.03, 0.04)
    c = _tint(rng, [(0.95, 0.95, 0.93), (0.9, 0.92, 0.97)], 0.02)
    top_c = _tint(rng, PLASTIC)
    g = [prism("body", _rect(-w / 2, w / 2, -w / 2, w / 2), 0, h, c),
         prism("body", _rect(-w / 2 - .0006, w / 2 + .0006, -w / 2 - .0006, w / 2 + .0006), h * .62, h * .78, top_c)]
    g.append(prism("top", [(-w / 2, h), (w / 2, h), (0, h + gable)], -w / 2, w / 2, top_c, rot_x(math.pi / 2)))
    g.append(prism("top", _rect(-.0015, .0015, -w / 2, w / 2), h + gable - .002, h + gable + .012, top_c))
    n = np.array([-gable, 0, w / 2])
    n /= np.linalg.norm(n)
    centre = np.array([-w / 4, 0.0, h + gable / 2])
    g += revolve("cap", [(0, .012), (.012, .012), (.014, .0105)], _tint(rng, PLASTIC), rot_to(n), centre - .002 * n,
                 sides=18)
    code = textures.random_ean13(rng)
    g.append(Geom("barcode", "box", (0.0008, 0.022, 0.016), pos=(-(w / 2 + 0.0008), w * 0.12, 0.04), rgba=(1, 1, 1, 1),
                  material="barcode"))
    tex = {"barcode": encode_png(textures.barcode_image(code))}
    return _finish("milk carton", ["body", "top", "cap", "barcode"], g, _u(rng, 0.6, 1.05), FACING, tex=tex,
                   barcode=code)


def tennis_racket(rng):
    Lh, Lt, a, b = _u(rng, 0.17, 0.2), _u(rng, 0.06, 0.08), _u(rng, 0.13, 0.15), _u(rng, 0.1, 0.115)
    frame_c = _tint(rng, PLASTIC + RUBBER + STEEL)
    grip = _tint(rng, RUBBER + [(0.95, 0.95, 0.93)])
    string_c = _tint(rng, [(0.95, 0.95, 0.9), (0.9, 0.9, 0.3), (0.95, 0.55, 0.2)])
    zc = 0.013
    xc = Lh + Lt + a
    th = np.linspace(0, 2 * math.pi, 20, endpoint=False)
    ring = np.column_stack([xc + a * np.cos(th), b * np.sin(th), np.full(20, zc)])
    g = sweep("head", ring, frame_c, 0.011, 0.006, up=(0, 0, 1), loop=True, sides=8)
    for side in (1, -1):
        p_end = (xc - a * math.cos(0.5), side * b * math.sin(0.5), zc)
        g += sweep("head", [(Lh - .01, side * .008, zc), (Lh + Lt * .6, side * .03, zc), p_end], frame_c, 0.009, 0.006,
                   up=(0, 0, 1))
    rings = [_section_x(_rounded_rect(0.027, 0.026, 0.4), 0, zc), _section_x(_rounded_rect(0.025, 0.024, 0.4), Lh, zc)]
    g.append(loft("handle", rings, grip))
    g.append(prism("handle", _rounded_rect(0.03, 0.03, 0.4), -0.008, 0.0, grip, ALONG_X, (0, 0, zc)))
    pieces, s, a2, b2 = [], 0.0009, a - 0.005, b - 0.005
    for y in np.linspace(-b2 * 0.9, b2 * 0.9, 14):
        half = a2 * math.sqrt(1 - (y / b2) ** 2)
        pieces.append((_rect(xc - half, xc + half, y - s, y + s), zc - s, zc + s))
    for x in np.linspace(-a2 * 0.9, a2 * 0.9, 16):
        half = b2 * math.sqrt(1 - (x / a2) ** 2)
        pieces.append((_rect(xc + x - s, xc + x + s, -half, half), zc + s, zc + 3 * s))
    g.append(prism_field("strings", pieces, string_c))
    return _finish("tennis racket", ["handle", "head", "strings"], g, _u(rng, 0.28, 0.34), _across(rng))


def trowel(rng):
    Lh, Lb, bw = _u(rng, 0.1, 0.12), _u(rng, 0.13, 0.16), _u(rng, 0.07, 0.09)
    hc = _tint(rng, TIMBER + PLASTIC)
    steel = _tint(rng, STEEL, 0.03)
    g = revolve("handle", [(0, .013), (.01, .016), (.6 * Lh, .017), (Lh - .01, .013), (Lh, .01)], hc, ALONG_X, sides=16)
    g += sweep("blade", [(Lh - .006, 0, 0), (Lh + .02, 0, 0), (Lh + .04, 0, -.01), (Lh + .052, 0, -.014)], steel, 0.004)
    x0, dz = Lh + 0.045, -0.016
    delta = _u(rng, 0.12, 0.22)
    half = [(0, 0), (Lb, 0), (.7 * Lb, .4 * bw), (.3 * Lb, .5 * bw), (0, .25 * bw)]
    g.append(prism("blade", half, -0.001, 0.001, steel, rot_x(delta), (x0, 0, dz)))
    g.append(prism("blade", [(x, -y) for x, y in half], -0.001, 0.001, steel, rot_x(-delta), (x0, 0, dz)))
    return _finish("trowel", ["handle", "blade"], g, _u(rng, 0.15, 0.28), _across(rng))


def plunger(rng):
    Ls, Rc, Dc = _u(rng, 0.32, 0.4), _u(rng, 0.055, 0.07), _u(rng, 0.05, 0.065)
    hc = _tint(rng, TIMBER + PLASTIC)
    cup = _tint(rng, [(0.6, 0.08, 0.08), (0.1, 0.1, 0.1), (0.85, 0.45, 0.1)])
    g = revolve("handle", [(0, .009), (.006, .012), (Ls, .012)], hc, ALONG_X, sides=14)
    z0 = Ls - 0.012
    g += revolve("cup", [(z0, .3 * Rc), (z0 + .2 * Dc, .7 * Rc), (z0 + .55 * Dc, .92 * Rc), (z0 + Dc, Rc)], cup,
                 ALONG_X, sides=24)
    g += revolve("cup", [(z0 + Dc, .9 * Rc), (z0 + Dc + .0008, .9 * Rc)], _darker(cup, 0.35), ALONG_X, sides=24)
    return _finish("plunger", ["handle", "cup"], g, _u(rng, 0.35, 0.5), _across(rng))


def pizza_cutter(rng):
    Lh, Rw = _u(rng, 0.1, 0.12), _u(rng, 0.035, 0.05)
    hc = _tint(rng, PLASTIC + RUBBER + TIMBER)
    steel = _tint(rng, STEEL, 0.02)
    r = _u(rng, 0.012, 0.014)
    g = revolve("handle", [(0, .8 * r), (.008, r), (Lh - .01, r), (Lh, .7 * r)], hc, ALONG_X, sides=16)
    xw, zw = Lh + Rw + 0.006, -r + 0.004
    g.append(prism("handle", _rect(Lh - .012, xw + .004, -.006, .006), zw + .0012, zw + .004, steel))
    g += revolve("wheel", [(zw - .001, .96 * Rw), (zw, Rw), (zw + .001, .96 * Rw)], steel, IDENTITY, (xw, 0, 0), sides=32)
    g += revolve("wheel", [(zw + .001, .007), (zw + .006, .006)], _darker(steel, 0.7), IDENTITY, (xw, 0, 0), sides=14)
    return _finish("pizza cutter", ["handle", "wheel"], g, _u(rng, 0.1, 0.18), _across(rng))


UNSEEN_BUILDERS: dict[str, Callable[[np.random.Generator], ObjectSpec]] = {
    "teapot": teapot, "saucepan": saucepan, "watering can": watering_can, "whisk": whisk, "umbrella": umbrella,
    "spray can": spray_can, "thermos": thermos, "cleaver": cleaver, "mallet": mallet,
    "ice-cream scoop": ice_cream_scoop, "tongs": tongs, "colander": colander, "rolling pin": rolling_pin,
    "measuring cup": measuring_cup, "fork": fork, "pliers": pliers, "saw": saw, "hairbrush": hairbrush,
    "ketchup bottle": ketchup_bottle, "jar": jar, "milk carton": milk_carton, "tennis racket": tennis_racket,
    "trowel": trowel, "plunger": plunger, "pizza cutter": pizza_cutter,
}

