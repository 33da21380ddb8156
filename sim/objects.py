"""Procedural household objects built from named parts.

Each builder takes a seeded generator and returns an `ObjectSpec` in the object's own frame:
metres, z up, origin at the centre of the footprint on the support surface, so the object rests
on z = 0 in its spawn orientation. Every part is one or more MuJoCo primitive geoms, which is what
lets segmentation rendering give per-part ground truth.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ovalgrasp.codecs import encode_png

from . import textures


@dataclass
class Geom:
    part: str
    kind: str  # box | cylinder | capsule | sphere | ellipsoid
    size: tuple[float, ...]
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    fromto: tuple[float, ...] | None = None
    euler: tuple[float, float, float] | None = None  # radians, xyz
    rgba: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)
    material: str | None = None


@dataclass
class ObjectSpec:
    type: str
    parts: list[str]
    geoms: list[Geom]
    mass: float  # kg
    friction: float = 0.9
    textures: dict[str, bytes] = field(default_factory=dict)  # texture name → PNG
    barcode: str | None = None  # EAN-13 digits when the object carries one
    # Yaw range (radians) about z that keeps every part in view of a camera looking along +x.
    yaw_range: tuple[float, float] = (-math.pi, math.pi)


def _colour(rng: np.random.Generator, palette: list[tuple[float, float, float]], jitter: float = 0.06
            ) -> tuple[float, float, float, float]:
    base = np.array(palette[int(rng.integers(len(palette)))])
    c = np.clip(base + rng.uniform(-jitter, jitter, 3), 0.02, 0.98)
    return (float(c[0]), float(c[1]), float(c[2]), 1.0)


BRIGHT = [(0.85, 0.15, 0.12), (0.15, 0.45, 0.85), (0.2, 0.7, 0.3), (0.95, 0.75, 0.1), (0.6, 0.2, 0.7),
          (0.95, 0.5, 0.1), (0.1, 0.7, 0.75)]
NEUTRAL = [(0.9, 0.9, 0.88), (0.2, 0.2, 0.22), (0.55, 0.35, 0.2), (0.6, 0.6, 0.62)]
METAL = [(0.75, 0.76, 0.78), (0.6, 0.62, 0.65)]
WOOD = [(0.6, 0.42, 0.25), (0.45, 0.3, 0.18)]
DARK = [(0.1, 0.1, 0.1), (0.15, 0.12, 0.1), (0.2, 0.05, 0.05)]


def _arc(part: str, centre, radius: float, a0: float, a1: float, thickness: float, rgba, plane: str = "xz",
         segments: int = 6) -> list[Geom]:
    """A bent bar (handle, loop) as capsules along an arc; angles in radians, 0 = +first axis."""
    cx, cy, cz = centre
    pts = []
    for a in np.linspace(a0, a1, segments + 1):
        if plane == "xz":
            pts.append((cx + radius * math.cos(a), cy, cz + radius * math.sin(a)))
        else:  # xy
            pts.append((cx + radius * math.cos(a), cy + radius * math.sin(a), cz))
    return [Geom(part, "capsule", (thickness,), fromto=(*p, *q), rgba=rgba) for p, q in zip(pts[:-1], pts[1:])]


def mug(rng):
    r, h = rng.uniform(0.035, 0.045), rng.uniform(0.08, 0.11)
    c = _colour(rng, BRIGHT + NEUTRAL)
    hr = rng.uniform(0.025, 0.032)
    geoms = [Geom("body", "cylinder", (r, h / 2), pos=(0, 0, h / 2), rgba=c)]
    geoms += _arc("handle", (r - 0.004, 0, h * 0.55), hr, -math.pi / 2, math.pi / 2, 0.006, c)
    return ObjectSpec("mug", ["body", "handle"], geoms, mass=rng.uniform(0.25, 0.35), yaw_range=(0.9, 2.2))


def kettle(rng):
    r, h = rng.uniform(0.06, 0.075), rng.uniform(0.13, 0.17)
    c = _colour(rng, METAL + BRIGHT)
    dark = _colour(rng, DARK)
    geoms = [Geom("body", "cylinder", (r, h / 2), pos=(0, 0, h / 2), rgba=c),
             Geom("lid", "cylinder", (r * 0.65, 0.006), pos=(0, 0, h + 0.006), rgba=c),
             Geom("lid", "sphere", (0.012,), pos=(0, 0, h + 0.018), rgba=dark)]
    geoms += _arc("handle", (-r + 0.01, 0, h * 0.6), h * 0.35, math.pi / 2, 3 * math.pi / 2, 0.009, dark)
    geoms.append(Geom("spout", "capsule", (0.011,), fromto=(r - 0.01, 0, h * 0.3, r + 0.06, 0, h * 0.75), rgba=c))
    # filled: ~0.6 kg of kettle and 0.6–1.0 l of water (its 1.5–3 l body half full or more), as a kettle is lifted
    return ObjectSpec("kettle", ["body", "handle", "lid", "spout"], geoms, mass=rng.uniform(1.2, 1.6),
                      yaw_range=(1.1, 2.0))


def pitcher(rng):
    r, h = rng.uniform(0.045, 0.06), rng.uniform(0.16, 0.2)
    c = _colour(rng, BRIGHT + NEUTRAL)
    geoms = [Geom("body", "cylinder", (r, h / 2), pos=(0, 0, h / 2), rgba=c),
             Geom("lid", "cylinder", (r * 0.95, 0.006), pos=(0, 0, h + 0.006), rgba=_colour(rng, NEUTRAL))]
    geoms += _arc("handle", (-r + 0.006, 0, h * 0.6), h * 0.25, math.pi / 2, 3 * math.pi / 2, 0.008, c)
    geoms.append(Geom("spout", "box", (0.02, 0.015, 0.012), pos=(r + 0.012, 0, h - 0.015), rgba=c))
    # ~0.4 kg of jug and 0.5–1.0 l of a drink (its body holds 1–2.2 l)
    return ObjectSpec("pitcher", ["body", "handle", "lid", "spout"], geoms, mass=rng.uniform(0.9, 1.4),
                      yaw_range=(1.1, 2.0))


def _long_tool(type_name: str, rng, head_part: str, handle_part: str, handle_len, handle_w, handle_h,
               head_geoms: Callable[[float, float], list[Geom]], handle_colour, mass, extra_parts=()):
    """Tools lying flat along x: handle from x = -L/2, head beyond it. Origin at the footprint centre."""
    geoms = [Geom(handle_part, "box", (handle_len / 2, handle_w / 2, handle_h / 2), pos=(0, 0, handle_h / 2),
                  rgba=handle_colour)]
    geoms += head_geoms(handle_len / 2, handle_h)
    xs = []
    for g in geoms:
        if g.fromto:
            xs += [g.fromto[0], g.fromto[3]]
        else:
            xs += [g.pos[0] - g.size[0], g.pos[0] + g.size[0]]
    shift = -(min(xs) + max(xs)) / 2
    for g in geoms:
        g.pos = (g.pos[0] + shift, g.pos[1], g.pos[2])
        if g.fromto:
            g.fromto = (g.fromto[0] + shift, *g.fromto[1:3], g.fromto[3] + shift, *g.fromto[4:])
    return ObjectSpec(type_name, [handle_part, head_part, *extra_parts], geoms, mass=mass,
                      yaw_range=(-0.5, 0.5) if rng.random() < 0.5 else (math.pi - 0.5, math.pi + 0.5))


def knife(rng):
    hl, bl = rng.uniform(0.09, 0.12), rng.uniform(0.11, 0.16)
    bw = rng.uniform(0.022, 0.032)
    steel = _colour(rng, METAL, 0.02)

    def head(x0, hh):
        return [Geom("blade", "box", (bl / 2, bw / 2, 0.0015), pos=(x0 + bl / 2, 0, hh / 2), rgba=steel)]
    return _long_tool("knife", rng, "blade", "handle", hl, 0.022, 0.018, head, _colour(rng, DARK + WOOD),
                      rng.uniform(0.08, 0.15))


def hammer(rng):
    hl = rng.uniform(0.22, 0.28)

    def head(x0, hh):
        return [Geom("head", "box", (0.015, rng.uniform(0.045, 0.055), 0.015), pos=(x0 + 0.015, 0, 0.015),
                     rgba=_colour(rng, METAL + DARK))]
    return _long_tool("hammer", rng, "head", "handle", hl, 0.026, 0.022, head, _colour(rng, WOOD + BRIGHT),
                      rng.uniform(0.45, 0.6))


def spatula(rng):
    hl = rng.uniform(0.16, 0.2)
    hw = rng.uniform(0.055, 0.07)

    def head(x0, hh):
        return [Geom("head", "box", (0.04, hw / 2, 0.002), pos=(x0 + 0.04, 0, 0.002), rgba=_colour(rng, DARK + METAL))]
    return _long_tool("spatula", rng, "head", "handle", hl, 0.022, 0.016, head, _colour(rng, DARK + WOOD + BRIGHT),
                      rng.uniform(0.06, 0.1))


def screwdriver(rng):
    hl, sl = rng.uniform(0.09, 0.11), rng.uniform(0.08, 0.12)

    def head(x0, hh):
        return [Geom("shaft", "capsule", (0.0035,), fromto=(x0, 0, hh / 2, x0 + sl, 0, hh / 2), rgba=_colour(rng, METAL))]
    return _long_tool("screwdriver", rng, "shaft", "handle", hl, 0.028, 0.028, head, _colour(rng, BRIGHT),
                      rng.uniform(0.08, 0.12))


def toothbrush(rng):
    hl = rng.uniform(0.13, 0.15)

    def head(x0, hh):
        return [Geom("head", "box", (0.014, 0.006, 0.004), pos=(x0 + 0.014, 0, 0.004), rgba=_colour(rng, BRIGHT)),
                Geom("head", "box", (0.012, 0.005, 0.006), pos=(x0 + 0.014, 0, 0.014), rgba=(0.95, 0.95, 0.95, 1))]
    return _long_tool("toothbrush", rng, "head", "handle", hl, 0.012, 0.008, head, _colour(rng, BRIGHT), 0.02)


def ladle(rng):
    hl = rng.uniform(0.2, 0.25)
    br = rng.uniform(0.035, 0.045)

    def head(x0, hh):
        return [Geom("bowl", "ellipsoid", (br, br, 0.025), pos=(x0 + br, 0, 0.025), rgba=_colour(rng, METAL + DARK))]
    return _long_tool("ladle", rng, "bowl", "handle", hl, 0.018, 0.012, head, _colour(rng, METAL + DARK),
                      rng.uniform(0.1, 0.18))


def spoon(rng):
    hl = rng.uniform(0.12, 0.15)

    def head(x0, hh):
        return [Geom("bowl", "ellipsoid", (0.025, 0.018, 0.006), pos=(x0 + 0.025, 0, 0.006), rgba=_colour(rng, METAL))]
    return _long_tool("spoon", rng, "bowl", "handle", hl, 0.014, 0.006, head, _colour(rng, METAL), 0.04)


def wrench(rng):
    hl = rng.uniform(0.14, 0.2)

    def head(x0, hh):
        c = _colour(rng, METAL)
        return [Geom("head", "box", (0.014, 0.022, 0.005), pos=(x0 + 0.014, 0, 0.005), rgba=c),
                Geom("head", "box", (0.012, 0.006, 0.005), pos=(x0 + 0.04, 0.016, 0.005), rgba=c),
                Geom("head", "box", (0.012, 0.006, 0.005), pos=(x0 + 0.04, -0.016, 0.005), rgba=c)]
    return _long_tool("wrench", rng, "head", "handle", hl, 0.02, 0.008, head, _colour(rng, METAL + DARK),
                      rng.uniform(0.15, 0.25))


def paintbrush(rng):
    hl = rng.uniform(0.15, 0.2)

    def head(x0, hh):
        return [Geom("bristles", "box", (0.025, 0.02, 0.005), pos=(x0 + 0.025, 0, 0.006), rgba=_colour(rng, NEUTRAL))]
    return _long_tool("paintbrush", rng, "bristles", "handle", hl, 0.016, 0.012, head, _colour(rng, WOOD + BRIGHT), 0.05)


def flashlight(rng):
    bl, r = rng.uniform(0.12, 0.16), rng.uniform(0.014, 0.018)
    hr = r * rng.uniform(1.35, 1.6)

    def head(x0, hh):
        return [Geom("head", "cylinder", (hr, 0.02), pos=(x0 + 0.02, 0, hr), euler=(0, math.pi / 2, 0),
                     rgba=_colour(rng, METAL + DARK))]
    spec = _long_tool("flashlight", rng, "head", "barrel", bl, 2 * r, 2 * r, head, _colour(rng, DARK + BRIGHT),
                      rng.uniform(0.15, 0.25))
    barrel = spec.geoms[0]
    barrel.kind, barrel.size, barrel.euler = "cylinder", (r, bl / 2), (0, math.pi / 2, 0)
    barrel.pos = (barrel.pos[0], 0, hr)
    return spec


def frying_pan(rng):
    r, h = rng.uniform(0.1, 0.12), rng.uniform(0.03, 0.04)
    hl = rng.uniform(0.15, 0.18)
    geoms = [Geom("pan", "cylinder", (r, h / 2), pos=(0, 0, h / 2), rgba=_colour(rng, DARK)),
             Geom("handle", "box", (hl / 2, 0.012, 0.008), pos=(r + hl / 2 - 0.005, 0, h * 0.75),
                  rgba=_colour(rng, DARK + WOOD))]
    return ObjectSpec("frying pan", ["pan", "handle"], geoms, mass=rng.uniform(0.6, 0.9),
                      yaw_range=(0.9, 2.2) if rng.random() < 0.5 else (-2.2, -0.9))


def scissors(rng):
    bl = rng.uniform(0.08, 0.1)
    steel = _colour(rng, METAL)
    plastic = _colour(rng, BRIGHT)
    geoms = [Geom("blades", "box", (bl / 2, 0.007, 0.002), pos=(bl / 2, 0.004, 0.002), euler=(0, 0, 0.06), rgba=steel),
             Geom("blades", "box", (bl / 2, 0.007, 0.002), pos=(bl / 2, -0.004, 0.006), euler=(0, 0, -0.06), rgba=steel)]
    for side in (1, -1):
        geoms += _arc("finger loops", (-0.025, side * 0.02, 0.005), 0.016, 0, 2 * math.pi, 0.005, plastic, plane="xy")
    spec = ObjectSpec("scissors", ["blades", "finger loops"], geoms, mass=0.08)
    spec.yaw_range = (-0.5, 0.5)
    return spec


def bottle(rng):
    r, h = rng.uniform(0.03, 0.038), rng.uniform(0.18, 0.23)
    c = _colour(rng, BRIGHT + NEUTRAL, 0.03)
    label_rgb = _colour(rng, BRIGHT)[:3]
    tex = "label"
    geoms = [Geom("body", "cylinder", (r, h * 0.4), pos=(0, 0, h * 0.4), rgba=c),
             Geom("body", "cylinder", (r * 0.45, h * 0.1), pos=(0, 0, h * 0.9), rgba=c),
             Geom("cap", "cylinder", (r * 0.5, 0.011), pos=(0, 0, h + 0.011), rgba=_colour(rng, BRIGHT + DARK)),
             Geom("label", "cylinder", (r + 0.0012, h * 0.16), pos=(0, 0, h * 0.42), rgba=(1, 1, 1, 1), material=tex)]
    spec = ObjectSpec("bottle", ["cap", "body", "label"], geoms, mass=rng.uniform(0.4, 0.6))
    spec.textures[tex] = encode_png(textures.label_image(rng, label_rgb))
    return spec


def soda_can(rng):
    r, h = 0.033, 0.122
    geoms = [Geom("body", "cylinder", (r, h / 2), pos=(0, 0, h / 2), rgba=_colour(rng, BRIGHT)),
             Geom("pull tab", "box", (0.011, 0.006, 0.0015), pos=(0.012, 0, h + 0.0015), rgba=_colour(rng, METAL, 0.02))]
    return ObjectSpec("soda can", ["body", "pull tab"], geoms, mass=0.36, yaw_range=(-0.4, 0.4))


def soup_can(rng):
    r, h = rng.uniform(0.036, 0.042), rng.uniform(0.1, 0.12)
    code = textures.random_ean13(rng)
    geoms = [Geom("body", "cylinder", (r, h / 2), pos=(0, 0, h / 2), rgba=_colour(rng, METAL, 0.02)),
             Geom("label", "cylinder", (r + 0.001, h * 0.36), pos=(0, 0, h / 2), rgba=(1, 1, 1, 1), material="label"),
             # Faces −x in the object frame, which is towards the camera at yaw 0.
             Geom("barcode", "box", (0.0008, 0.022, 0.016), pos=(-(r + 0.0018), 0, h / 2), rgba=(1, 1, 1, 1),
                  material="barcode")]
    spec = ObjectSpec("soup can", ["body", "label", "barcode"], geoms, mass=rng.uniform(0.35, 0.45), barcode=code,
                      yaw_range=(-0.35, 0.35))
    spec.textures["label"] = encode_png(textures.label_image(rng, _colour(rng, BRIGHT)[:3]))
    spec.textures["barcode"] = encode_png(textures.barcode_image(code))
    return spec


def cereal_box(rng):
    w, d, h = rng.uniform(0.17, 0.2), rng.uniform(0.06, 0.075), rng.uniform(0.24, 0.3)
    code = textures.random_ean13(rng)
    # Wide face towards −x; the barcode sits low on it.
    geoms = [Geom("box", "box", (d / 2, w / 2, h / 2), pos=(0, 0, h / 2), rgba=_colour(rng, BRIGHT)),
             Geom("barcode", "box", (0.0008, 0.03, 0.02), pos=(-(d / 2 + 0.0008), w * 0.2, 0.045), rgba=(1, 1, 1, 1),
                  material="barcode")]
    spec = ObjectSpec("cereal box", ["box", "barcode"], geoms, mass=rng.uniform(0.35, 0.5), barcode=code,
                      yaw_range=(-0.3, 0.3))
    spec.textures["barcode"] = encode_png(textures.barcode_image(code))
    return spec


def wine_glass(rng):
    br, bh, sh = rng.uniform(0.035, 0.042), rng.uniform(0.07, 0.09), rng.uniform(0.07, 0.09)
    c = (0.75, 0.85, 0.9, 1.0)
    geoms = [Geom("base", "cylinder", (br * 0.9, 0.004), pos=(0, 0, 0.004), rgba=c),
             Geom("stem", "cylinder", (0.005, sh / 2), pos=(0, 0, 0.008 + sh / 2), rgba=c),
             Geom("bowl", "ellipsoid", (br, br, bh / 2), pos=(0, 0, 0.008 + sh + bh / 2 - 0.005), rgba=c)]
    return ObjectSpec("wine glass", ["base", "stem", "bowl"], geoms, mass=rng.uniform(0.15, 0.2))


def cooking_pot(rng):
    r, h = rng.uniform(0.09, 0.11), rng.uniform(0.1, 0.13)
    c = _colour(rng, METAL + DARK)
    dark = _colour(rng, DARK)
    geoms = [Geom("body", "cylinder", (r, h / 2), pos=(0, 0, h / 2), rgba=c),
             Geom("lid", "cylinder", (r * 1.02, 0.006), pos=(0, 0, h + 0.006), rgba=c),
             Geom("lid knob", "cylinder", (0.015, 0.012), pos=(0, 0, h + 0.024), rgba=dark)]
    for side in (1, -1):
        geoms.append(Geom("side handles", "box", (0.02, 0.03, 0.008), pos=(0, side * (r + 0.018), h * 0.85), rgba=dark))
    return ObjectSpec("cooking pot", ["body", "side handles", "lid", "lid knob"], geoms, mass=rng.uniform(0.9, 1.3),
                      yaw_range=(-0.4, 0.4))


def spray_bottle(rng):
    r, h = rng.uniform(0.035, 0.042), rng.uniform(0.15, 0.18)
    c = _colour(rng, BRIGHT + NEUTRAL)
    head = _colour(rng, BRIGHT + DARK)
    geoms = [Geom("body", "cylinder", (r, h / 2), pos=(0, 0, h / 2), rgba=c),
             Geom("body", "cylinder", (0.014, 0.025), pos=(0, 0, h + 0.025), rgba=head),
             Geom("nozzle", "box", (0.03, 0.011, 0.012), pos=(0.025, 0, h + 0.06), rgba=head),
             Geom("trigger", "box", (0.006, 0.008, 0.025), pos=(0.035, 0, h + 0.025), rgba=_colour(rng, DARK + BRIGHT))]
    return ObjectSpec("spray bottle", ["trigger", "nozzle", "body"], geoms, mass=rng.uniform(0.4, 0.6),
                      yaw_range=(1.1, 2.0))


def power_drill(rng):
    c = _colour(rng, BRIGHT)
    dark = _colour(rng, DARK)
    geoms = [Geom("battery", "box", (0.045, 0.035, 0.02), pos=(0, 0, 0.02), rgba=dark),
             Geom("grip", "box", (0.02, 0.02, 0.055), pos=(0, 0, 0.04 + 0.055), rgba=dark),
             Geom("body", "box", (0.08, 0.03, 0.032), pos=(0.04, 0, 0.15 + 0.032), rgba=c),
             Geom("chuck", "cylinder", (0.014, 0.022), pos=(0.142, 0, 0.182), euler=(0, math.pi / 2, 0),
                  rgba=_colour(rng, METAL))]
    return ObjectSpec("power drill", ["grip", "body", "chuck", "battery"], geoms, mass=rng.uniform(1.0, 1.4),
                      yaw_range=(1.1, 2.0))


def teddy_bear(rng):
    c = _colour(rng, WOOD + [(0.8, 0.65, 0.45), (0.95, 0.9, 0.85)])
    s = rng.uniform(0.9, 1.1)
    # A flat seat under the round torso keeps it sitting instead of rocking on an ellipsoid.
    geoms = [Geom("body", "cylinder", (0.045 * s, 0.03 * s), pos=(0, 0, 0.03 * s), rgba=c),
             Geom("body", "ellipsoid", (0.047 * s, 0.042 * s, 0.05 * s), pos=(0, 0, 0.08 * s), rgba=c),
             Geom("head", "sphere", (0.042 * s,), pos=(0, 0, 0.165 * s), rgba=c),
             Geom("head", "sphere", (0.015 * s,), pos=(0, 0.03 * s, 0.195 * s), rgba=c),
             Geom("head", "sphere", (0.015 * s,), pos=(0, -0.03 * s, 0.195 * s), rgba=c)]
    for side in (1, -1):
        geoms.append(Geom("arms", "capsule", (0.014 * s,), fromto=(0.01 * s, side * 0.045 * s, 0.1 * s,
                                                                    0.04 * s, side * 0.07 * s, 0.05 * s), rgba=c))
        geoms.append(Geom("legs", "capsule", (0.017 * s,), fromto=(0.02 * s, side * 0.03 * s, 0.018 * s,
                                                                    0.09 * s, side * 0.035 * s, 0.018 * s), rgba=c))
    # Faces +x; yaw ≈ π turns its front towards the camera.
    return ObjectSpec("teddy bear", ["head", "body", "arms", "legs"], geoms, mass=rng.uniform(0.15, 0.3),
                      friction=1.1, yaw_range=(math.pi - 0.6, math.pi + 0.6))


OBJECT_BUILDERS: dict[str, Callable[[np.random.Generator], ObjectSpec]] = {
    "mug": mug, "kettle": kettle, "pitcher": pitcher, "knife": knife, "hammer": hammer,
    "frying pan": frying_pan, "spatula": spatula, "screwdriver": screwdriver, "scissors": scissors,
    "bottle": bottle, "soda can": soda_can, "soup can": soup_can, "toothbrush": toothbrush,
    "wine glass": wine_glass, "cooking pot": cooking_pot, "ladle": ladle, "flashlight": flashlight,
    "spray bottle": spray_bottle, "power drill": power_drill, "teddy bear": teddy_bear, "cereal box": cereal_box,
    "spoon": spoon, "wrench": wrench, "paintbrush": paintbrush,
}


def build_object(type_name: str, seed: int) -> ObjectSpec:
    if type_name not in OBJECT_BUILDERS:
        raise KeyError(f"unknown object type {type_name!r}; known: {', '.join(sorted(OBJECT_BUILDERS))}")
    return OBJECT_BUILDERS[type_name](np.random.default_rng(seed))
