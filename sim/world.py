"""A MuJoCo tabletop: objects settled by physics, a Fetch-like head camera, and a parallel-jaw gripper.

World frame: z up, table top at `TABLE_TOP`, the camera behind the table's near edge looking along +x.
Camera frame of everything returned: optical (x right, y down, z forward), metres.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from ovalgrasp.camera import Intrinsics  # noqa: E402
from ovalgrasp.gripper import (APPROACH_TRAVEL, FINGER_THICKNESS, FINGERTIP_Z, MAX_OPENING,  # noqa: E402
                               PALM_Z)

from .objects import OBJECT_BUILDERS, ObjectSpec  # noqa: E402
from .objects_unseen import UNSEEN_BUILDERS  # noqa: E402

TABLE_TOP = 0.72
WIDTH, HEIGHT = 640, 480
FETCH_INTRINSICS = Intrinsics(fx=554.25, fy=554.25, cx=320.5, cy=240.5, width=WIDTH, height=HEIGHT)
GRIPPER_GROUP = 3  # geom group hidden from the camera
OPTICAL_FROM_MJCAM = np.diag([1.0, -1.0, -1.0])  # MuJoCo cameras look along −z with y up


@dataclass
class Placement:
    """One object instance: its type, its shape seed, and where it is dropped (world x, y, yaw)."""
    type: str
    seed: int
    x: float
    y: float
    yaw: float


@dataclass
class CameraSpec:
    height: float = 1.1
    distance: float = 0.8  # horizontal distance to the look-at point
    target_y: float = 0.0
    yaw: float = 0.0  # small sideways rotation of the viewpoint about the look-at point

    def pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Camera position and R_world_optical (columns: optical x, y, z in the world)."""
        target = np.array([self.distance, self.target_y, TABLE_TOP])
        offset = np.array([-self.distance * math.cos(self.yaw), -self.distance * math.sin(self.yaw), 0.0])
        pos = target + offset
        pos[2] = self.height
        forward = target - pos
        forward /= np.linalg.norm(forward)
        right = np.cross(forward, [0, 0, 1.0])
        right /= np.linalg.norm(right)
        down = np.cross(forward, right)
        return pos, np.stack([right, down, forward], axis=1)

    def intrinsics(self) -> Intrinsics:
        return FETCH_INTRINSICS


@dataclass
class RigCamera:
    """A pinhole camera anywhere (Fetch head at any tilt, a top-down RealSense …), looking at `target`.

    `down_hint` is the world direction the image's down (+y optical) leans towards: −z for a head camera,
    towards the robot for a camera looking straight down. Serialised with `model`, which tells it apart
    from a `CameraSpec` in scene.json.
    """
    model: str = "fetch-head"
    profile: str = ""  # e.g. "oblique", "standard", "steep", "top-down"
    pos: tuple[float, float, float] = (0.0, 0.0, 1.1)
    target: tuple[float, float, float] = (0.8, 0.0, TABLE_TOP)
    down_hint: tuple[float, float, float] = (0.0, 0.0, -1.0)
    fx: float = FETCH_INTRINSICS.fx
    fy: float = FETCH_INTRINSICS.fy
    cx: float = FETCH_INTRINSICS.cx
    cy: float = FETCH_INTRINSICS.cy
    width: int = WIDTH
    height: int = HEIGHT

    def pose(self) -> tuple[np.ndarray, np.ndarray]:
        pos = np.asarray(self.pos, float)
        forward = np.asarray(self.target, float) - pos
        forward /= np.linalg.norm(forward)
        right = np.cross(np.asarray(self.down_hint, float), forward)
        right /= np.linalg.norm(right)
        down = np.cross(forward, right)
        return pos, np.stack([right, down, forward], axis=1)

    def intrinsics(self) -> Intrinsics:
        return Intrinsics(fx=float(self.fx), fy=float(self.fy), cx=float(self.cx), cy=float(self.cy),
                          width=int(self.width), height=int(self.height))


@dataclass
class Backdrop:
    """What surrounds the objects: a table of any size and colour, the floor, a wall, the robot's own base.

    Everything here is background (label 0). None on a SceneSpec keeps the public suite's fixed table.
    """
    table_center: tuple[float, float] = (0.85, 0.0)
    table_half: tuple[float, float] = (0.45, 0.6)
    table_rgba: tuple[float, float, float, float] | None = None  # None: the wood texture
    table_legs: bool = True
    floor_rgba: tuple[float, float, float, float] = (0.35, 0.35, 0.38, 1.0)
    floor_tiles: bool = False
    wall_x: float | None = None  # a wall facing the robot at this x
    wall_rgba: tuple[float, float, float, float] = (0.86, 0.85, 0.8, 1.0)
    room_x: float | None = None  # the far wall of the room (so a level view shows no void above the floor)
    base: str | None = None  # "cylinder" | "box": the robot's base and torso, floor to `base_top`
    base_front_x: float = 0.3
    base_y: float = 0.0
    base_top: float = 0.6
    base_radius: float = 0.3
    base_rgba: tuple[float, float, float, float] = (0.15, 0.15, 0.16, 1.0)
    light_pos: tuple[float, float, float] = (0.6, 0.3, 2.5)
    light_diffuse: float = 0.6
    ambient: float = 0.35

    def xml(self) -> tuple[str, str]:
        """(asset XML, worldbody XML) for the background geoms."""
        assets = []
        if self.table_rgba is None:
            assets.append('<texture name="wood" type="2d" builtin="flat" rgb1="0.62 0.5 0.38" width="64" height="64" '
                          'mark="random" random="0.08" markrgb="0.55 0.43 0.32"/>'
                          '<material name="table" texture="wood" texrepeat="4 4"/>')
            table_look = 'material="table"'
        else:
            table_look = f'rgba="{_fmt(self.table_rgba)}"'
        if self.floor_tiles:
            c = np.asarray(self.floor_rgba[:3])
            assets.append(f'<texture name="tiles" type="2d" builtin="checker" rgb1="{_fmt(c)}" '
                          f'rgb2="{_fmt(np.clip(c * 0.8, 0, 1))}" width="256" height="256"/>'
                          '<material name="floor" texture="tiles" texrepeat="8 8"/>')
            floor_look = 'material="floor"'
        else:
            floor_look = f'rgba="{_fmt(self.floor_rgba)}"'
        (tx, ty), (hx, hy) = self.table_center, self.table_half
        body = [f'<light pos="{_fmt(self.light_pos)}" dir="0 -0.1 -1" diffuse="{_fmt([self.light_diffuse] * 3)}" '
                'castshadow="true"/>',
                f'<geom name="floor" type="plane" size="4 4 0.1" {floor_look}/>',
                f'<geom name="table" type="box" size="{hx:.6g} {hy:.6g} 0.02" '
                f'pos="{tx:.6g} {ty:.6g} {TABLE_TOP - 0.02:.6g}" '
                f'{table_look} friction="0.8 0.01 0.001"/>']
        if self.table_legs:
            leg_h = (TABLE_TOP - 0.04) / 2
            for k, (sx, sy) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1))):
                body.append(f'<geom name="bg_leg{k}" type="box" size="0.025 0.025 {leg_h:.6g}" '
                            f'pos="{tx + sx * (hx - 0.04):.6g} {ty + sy * (hy - 0.04):.6g} {leg_h:.6g}" {table_look}/>')
        if self.wall_x is not None:
            body.append(f'<geom name="bg_wall" type="box" size="0.03 4 1.3" pos="{self.wall_x + 0.03:.6g} 0 1.3" '
                        f'rgba="{_fmt(self.wall_rgba)}"/>')
        if self.room_x is not None:
            body.append(f'<geom name="bg_room" type="box" size="0.05 6 1.5" pos="{self.room_x + 0.05:.6g} 0 1.5" '
                        f'rgba="{_fmt(self.wall_rgba)}"/>')
        if self.base is not None:
            h = self.base_top / 2
            if self.base == "cylinder":
                body.append(f'<geom name="bg_robot_base" type="cylinder" size="{self.base_radius:.6g} {h:.6g}" '
                            f'pos="{self.base_front_x - self.base_radius:.6g} {self.base_y:.6g} {h:.6g}" '
                            f'rgba="{_fmt(self.base_rgba)}"/>')
            else:
                body.append(f'<geom name="bg_robot_base" type="box" size="{self.base_radius:.6g} {self.base_radius:.6g} '
                            f'{h:.6g}" pos="{self.base_front_x - self.base_radius:.6g} {self.base_y:.6g} {h:.6g}" '
                            f'rgba="{_fmt(self.base_rgba)}"/>')
        return "".join(assets), "\n    ".join(body)


@dataclass
class SceneSpec:
    scene_id: str
    placements: list[Placement]
    camera: CameraSpec | RigCamera = field(default_factory=CameraSpec)
    backdrop: Backdrop | None = None  # None: the public suite's table and floor


@dataclass
class Render:
    rgb: np.ndarray  # (H,W,3) uint8
    depth: np.ndarray  # (H,W) float32 metres, 0 = no reading
    labels: np.ndarray  # (H,W) int32, 0 = background, else 1 + index into World.part_labels
    intrinsics: Intrinsics
    T_world_cam: np.ndarray  # (4,4) optical camera → world
    geom_ids: np.ndarray | None = None  # (H,W) int32 MuJoCo geom id per pixel, −1 = none (backgrounds too)


@dataclass
class GraspOutcome:
    lifted: bool
    touched_parts: list[str]  # parts of the target the fingers touched after closing
    touched_other_objects: bool
    reason: str  # "" when lifted, else why not
    lift_height_m: float


@dataclass(frozen=True)
class Physics:
    """How the gripper holds: the pads' friction coefficient (it decides the contact's: the pads take priority over
    the object's own) and each finger's force limit."""
    name: str
    pad_friction: float
    finger_force_n: float


DEFAULT_PHYSICS = Physics("default", 1.2, 40.0)
# A second setting, so that no figure rests on generous friction: rubber on dry plastic or metal, 20 N per finger.
STRICT_PHYSICS = Physics("strict", 0.5, 20.0)


class InvalidGrasp(ValueError):
    pass


def _fmt(v) -> str:
    return " ".join(f"{float(x):.6g}" for x in v)


def _euler_to_quat(euler) -> np.ndarray:
    q = np.zeros(4)
    mujoco.mju_euler2Quat(q, np.asarray(euler, float), "xyz")
    return q


def _gripper_xml() -> str:
    t = FINGER_THICKNESS
    pad_half = (FINGERTIP_Z - PALM_Z) / 2
    pad_z = PALM_Z + pad_half
    g = f'group="{GRIPPER_GROUP}" contype="2" conaffinity="1"'
    return f"""
    <body name="gripper_target" mocap="true" pos="0 0 3"/>
    <body name="gripper" pos="0 0 3" gravcomp="1">
      <freejoint name="gripper_free"/>
      <geom name="g_palm" type="box" size="0.065 0.02 0.016" pos="0 0 {PALM_Z - 0.016}" mass="0.4" {g} rgba=".3 .3 .3 1"/>
      <geom name="g_wrist" type="cylinder" size="0.03 0.04" pos="0 0 {PALM_Z - 0.032 - 0.04}" mass="0.3" {g} rgba=".3 .3 .3 1"/>
      <body name="finger_pos" gravcomp="1">
        <joint name="finger_pos" type="slide" axis="1 0 0" range="-0.005 0.05" damping="2"/>
        <geom name="g_finger_pos" type="box" size="{t / 2} 0.012 {pad_half}" pos="{t / 2} 0 {pad_z}" mass="0.15"
              friction="{DEFAULT_PHYSICS.pad_friction} 0.02 0.002" condim="4" priority="1" {g} rgba=".5 .5 .5 1"/>
      </body>
      <body name="finger_neg" gravcomp="1">
        <joint name="finger_neg" type="slide" axis="-1 0 0" range="-0.005 0.05" damping="2"/>
        <geom name="g_finger_neg" type="box" size="{t / 2} 0.012 {pad_half}" pos="{-t / 2} 0 {pad_z}" mass="0.15"
              friction="{DEFAULT_PHYSICS.pad_friction} 0.02 0.002" condim="4" priority="1" {g} rgba=".5 .5 .5 1"/>
      </body>
    </body>"""


def build_spec(type_name: str, seed: int) -> ObjectSpec:
    """An object of either family (the names are disjoint), from its seed."""
    builders = {**OBJECT_BUILDERS, **UNSEEN_BUILDERS}
    if type_name not in builders:
        raise KeyError(f"unknown object type {type_name!r}; known: {', '.join(sorted(builders))}")
    return builders[type_name](np.random.default_rng(seed))


def scene_xml(scene: SceneSpec) -> tuple[str, dict[str, bytes], list[ObjectSpec]]:
    """MJCF for the scene, its texture assets, and the built object specs (in placement order)."""
    specs = [build_spec(p.type, p.seed) for p in scene.placements]
    f = DEFAULT_PHYSICS.finger_force_n  # each execution applies its own setting (World.execute_grasp)
    assets: dict[str, bytes] = {}
    asset_xml, bodies = [], []
    for i, (pl, spec) in enumerate(zip(scene.placements, specs)):
        for tex_name, png in spec.textures.items():
            fname = f"o{i}_{tex_name}.png"
            assets[fname] = png
            asset_xml.append(f'<texture name="o{i}_{tex_name}" type="2d" file="{fname}"/>'
                             f'<material name="o{i}_{tex_name}" texture="o{i}_{tex_name}" texuniform="false"/>')
        quat = _euler_to_quat((0, 0, pl.yaw))
        geoms = []
        for k, g in enumerate(spec.geoms):
            if g.kind == "mesh":  # sim/objects_unseen.MeshGeom
                uv = f' texcoord="{_fmt(g.texcoord)}"' if g.texcoord else ""
                asset_xml.append(f'<mesh name="o{i}_m{k}" vertex="{_fmt(g.vertices)}" '
                                 f'face="{" ".join(map(str, g.faces))}"{uv}/>')
                attrs = [f'name="o{i}/{g.part}/{k}"', 'type="mesh"', f'mesh="o{i}_m{k}"',
                         f'rgba="{_fmt(g.rgba)}"', f'friction="{spec.friction} 0.01 0.001"']
                if g.material:
                    attrs.append(f'material="o{i}_{g.material}"')
                geoms.append(f"<geom {' '.join(attrs)}/>")
                continue
            attrs = [f'name="o{i}/{g.part}/{k}"', f'type="{g.kind}"', f'size="{_fmt(g.size)}"',
                     f'rgba="{_fmt(g.rgba)}"', f'friction="{spec.friction} 0.01 0.001"']
            if g.fromto is not None:
                attrs.append(f'fromto="{_fmt(g.fromto)}"')
            else:
                attrs.append(f'pos="{_fmt(g.pos)}"')
                if g.euler is not None:
                    attrs.append(f'euler="{_fmt(g.euler)}"')
            if g.material:
                attrs.append(f'material="o{i}_{g.material}"')
            geoms.append(f"<geom {' '.join(attrs)}/>")
        bodies.append(f'<body name="o{i}" pos="{pl.x:.6g} {pl.y:.6g} {TABLE_TOP + 0.004:.6g}" quat="{_fmt(quat)}">'
                      f'<freejoint name="o{i}_free"/>{"".join(geoms)}</body>')
    cam_pos, R = scene.camera.pose()
    R_mj = R @ OPTICAL_FROM_MJCAM
    K = scene.camera.intrinsics()
    fx, fy = K.fx, K.fy
    # MuJoCo's principal point sits at (W−1)/2 in OpenCV pixel coordinates; shift it to cx, cy.
    px = (K.width - 1) / 2 - K.cx
    py = (K.height - 1) / 2 - K.cy
    sensor = f"{K.width * 1e-5:.6g} {K.height * 1e-5:.6g}"  # 10 µm pixels; only the pixel ratios matter
    if scene.backdrop is None:  # the public suite's room, unchanged
        headlight = "0.35 0.35 0.35"
        bg_assets = """
    <texture name="wood" type="2d" builtin="flat" rgb1="0.62 0.5 0.38" width="64" height="64" mark="random"
             random="0.08" markrgb="0.55 0.43 0.32"/>
    <material name="table" texture="wood" texrepeat="4 4"/>"""
        bg_bodies = f"""<light pos="0.6 0.3 2.5" dir="0 -0.1 -1" diffuse="0.6 0.6 0.6" castshadow="true"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.35 0.35 0.38 1"/>
    <geom name="table" type="box" size="0.45 0.6 0.02" pos="0.85 0 {TABLE_TOP - 0.02}" material="table"
          friction="0.8 0.01 0.001"/>"""
    else:
        headlight = _fmt([scene.backdrop.ambient] * 3)
        bg_assets, bg_bodies = scene.backdrop.xml()
        bg_assets = "\n    " + bg_assets
    xml = f"""<mujoco model="{scene.scene_id}">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="Euler" cone="elliptic" impratio="10"/>
  <default><geom solref="0.004 1" solimp="0.95 0.99 0.001"/></default>
  <visual><map znear="0.05" zfar="6"/><quality shadowsize="2048"/><global offwidth="{K.width}" offheight="{K.height}"/>
    <headlight ambient="{headlight}" diffuse="0.4 0.4 0.4"/></visual>
  <asset>{''.join(asset_xml)}{bg_assets}
  </asset>
  <worldbody>
    {bg_bodies}
    <camera name="head" pos="{_fmt(cam_pos)}" xyaxes="{_fmt(R_mj[:, 0])} {_fmt(R_mj[:, 1])}"
            focalpixel="{fx} {fy}" principalpixel="{px} {py}" resolution="{K.width} {K.height}" sensorsize="{sensor}"/>
    {''.join(bodies)}
    {_gripper_xml()}
  </worldbody>
  <equality><weld name="grip_hold" body1="gripper_target" body2="gripper" relpose="0 0 0 1 0 0 0"
                  solref="0.004 1"/></equality>
  <actuator>
    <position name="act_pos" joint="finger_pos" kp="2000" kv="30" ctrlrange="-0.02 0.05" forcerange="{-f} {f}"/>
    <position name="act_neg" joint="finger_neg" kp="2000" kv="30" ctrlrange="-0.02 0.05" forcerange="{-f} {f}"/>
  </actuator>
</mujoco>"""
    return xml, assets, specs


def tug_path(T_up: np.ndarray):
    """s ∈ [0,1] → gripper pose: a sideways tug and back around a lifted pose (as VGN and GraspGen's data
    generator test a hold), 2 cm, two turns, the second along x only."""
    def at(s):
        T = T_up.copy()
        T[0, 3] += 0.02 * math.sin(2 * math.pi * 2 * s)
        T[1, 3] += 0.02 * math.sin(2 * math.pi * 2 * s + math.pi / 2) * (s < 0.5)
        return T
    return at


class World:
    """One scene, compiled once: settle, render, and execute any number of grasps from the same state."""

    def __init__(self, scene: SceneSpec, settled_qpos: np.ndarray | None = None, settle_seconds: float = 1.5):
        self.scene = scene
        xml, assets, self.specs = scene_xml(scene)
        self.model = mujoco.MjModel.from_xml_string(xml, assets)
        self.data = mujoco.MjData(self.model)
        m = self.model
        for i, spec in enumerate(self.specs):  # plausible masses regardless of the solid geoms' volume
            bid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"o{i}")
            scale = spec.mass / m.body_mass[bid]
            m.body_mass[bid] *= scale
            m.body_inertia[bid] *= scale
        self.part_labels: list[tuple[int, str]] = []  # label − 1 → (instance, part)
        self._geom_label = np.zeros(m.ngeom, np.int32)
        self._geom_instance = np.full(m.ngeom, -1, np.int32)
        for i, spec in enumerate(self.specs):
            for part in spec.parts:
                self.part_labels.append((i, part))
        index = {key: n + 1 for n, key in enumerate(self.part_labels)}
        for gid in range(m.ngeom):
            name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, gid) or ""
            if name.startswith("o") and "/" in name:
                inst, part, _ = name.split("/")
                self._geom_label[gid] = index[(int(inst[1:]), part)]
                self._geom_instance[gid] = int(inst[1:])
        self._gripper_geoms = {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n)
                               for n in ("g_palm", "g_wrist", "g_finger_pos", "g_finger_neg")}
        self._finger_geoms = {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n): n
                              for n in ("g_finger_pos", "g_finger_neg")}
        self._table_geoms = {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n) for n in ("table", "floor")}
        self._obj_qadr = [m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"o{i}_free")]
                          for i in range(len(self.specs))]
        self._grip_qadr = m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "gripper_free")]
        self._grip_dadr = m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "gripper_free")]
        self._finger_qadr = [m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)]
                             for n in ("finger_pos", "finger_neg")]
        self._mocap = m.body_mocapid[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "gripper_target")]
        self._grip_body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "gripper")
        self._renderer: mujoco.Renderer | None = None
        if settled_qpos is None:
            self.settle(settle_seconds)
        else:
            self.settled_qpos = np.asarray(settled_qpos, np.float64).copy()
            self._restore()

    # --- state ------------------------------------------------------------------------------
    def _restore(self) -> None:
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[:] = self.settled_qpos
        self._park_gripper()
        mujoco.mj_forward(self.model, self.data)

    def _park_gripper(self) -> None:
        a = self._grip_qadr
        self.data.qpos[a:a + 7] = [0, 0, 3, 1, 0, 0, 0]
        self.data.mocap_pos[self._mocap] = [0, 0, 3]
        self.data.mocap_quat[self._mocap] = [1, 0, 0, 0]
        for q in self._finger_qadr:
            self.data.qpos[q] = MAX_OPENING / 2
        self.data.ctrl[:] = MAX_OPENING / 2

    def settle(self, seconds: float = 1.5) -> None:
        mujoco.mj_resetData(self.model, self.data)
        self._park_gripper()
        steps = int(seconds / self.model.opt.timestep)
        for _ in range(steps):
            mujoco.mj_step(self.model, self.data)
        self.data.qvel[:] = 0
        self.settled_qpos = self.data.qpos.copy()
        mujoco.mj_forward(self.model, self.data)

    def object_pose(self, instance: int) -> np.ndarray:
        a = self._obj_qadr[instance]
        T = np.eye(4)
        mat = np.zeros(9)
        mujoco.mju_quat2Mat(mat, self.data.qpos[a + 3:a + 7])
        T[:3, :3] = mat.reshape(3, 3)
        T[:3, 3] = self.data.qpos[a:a + 3]
        return T

    # --- camera -----------------------------------------------------------------------------
    @property
    def T_world_cam(self) -> np.ndarray:
        pos, R = self.scene.camera.pose()
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R, pos
        return T

    def render(self, hide_instances: tuple[int, ...] = ()) -> Render:
        """RGB, depth and part labels from the head camera; `hide_instances` are moved out of view."""
        self._restore()
        for i in hide_instances:
            a = self._obj_qadr[i]
            self.data.qpos[a:a + 3] = [0, 0, -5 - i]
        mujoco.mj_forward(self.model, self.data)
        K = self.scene.camera.intrinsics()
        if self._renderer is None:
            self._renderer = mujoco.Renderer(self.model, K.height, K.width)
        r = self._renderer
        opt = mujoco.MjvOption()
        opt.geomgroup[GRIPPER_GROUP] = 0
        r.update_scene(self.data, camera="head", scene_option=opt)
        rgb = r.render().copy()
        r.enable_depth_rendering()
        r.update_scene(self.data, camera="head", scene_option=opt)
        depth = r.render().astype(np.float32).copy()
        r.disable_depth_rendering()
        r.enable_segmentation_rendering()
        r.update_scene(self.data, camera="head", scene_option=opt)
        seg = r.render().copy()
        r.disable_segmentation_rendering()
        geom_ids = seg[..., 0]
        is_geom = (seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM)) & (geom_ids >= 0)
        labels = np.zeros((K.height, K.width), np.int32)
        labels[is_geom] = self._geom_label[geom_ids[is_geom]]
        depth[depth >= self.model.vis.map.zfar * self.model.stat.extent * 0.99] = 0
        self._restore()
        return Render(rgb, depth, labels, K, self.T_world_cam, np.where(is_geom, geom_ids, -1).astype(np.int32))

    def geom_pixels(self, render: Render) -> dict[str, int]:
        """Pixels per named background geom in a render (floor, table, bg_wall, bg_robot_base, …)."""
        if render.geom_ids is None:
            return {}
        ids, counts = np.unique(render.geom_ids[render.geom_ids >= 0], return_counts=True)
        out: dict[str, int] = {}
        for gid, n in zip(ids, counts):
            if self._geom_instance[gid] < 0:
                name = mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_GEOM, int(gid)) or ""
                key = "table" if name.startswith("bg_leg") else name.removeprefix("bg_")
                out[key] = out.get(key, 0) + int(n)
        return out

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    # --- grasp execution --------------------------------------------------------------------
    def _gripper_contacts(self):
        """Yield (gripper geom, other geom) for every active contact that involves the gripper."""
        d = self.data
        for c in d.contact[: d.ncon]:
            g1, g2 = int(c.geom1), int(c.geom2)
            if g1 in self._gripper_geoms and g2 not in self._gripper_geoms:
                yield g1, g2
            elif g2 in self._gripper_geoms and g1 not in self._gripper_geoms:
                yield g2, g1

    def place_gripper(self, T_world_grip: np.ndarray) -> None:
        """Put the gripper body at a pose at once (its free joint and its mocap target), contacts computed."""
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, T_world_grip[:3, :3].flatten())
        a = self._grip_qadr
        self.data.qpos[a:a + 3] = T_world_grip[:3, 3]
        self.data.qpos[a + 3:a + 7] = quat
        self._set_gripper(T_world_grip)
        mujoco.mj_forward(self.model, self.data)

    def _set_gripper(self, T_world_grip: np.ndarray) -> None:
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, T_world_grip[:3, :3].flatten())
        self.data.mocap_pos[self._mocap] = T_world_grip[:3, 3]
        self.data.mocap_quat[self._mocap] = quat

    def _run(self, seconds: float, mocap_path=None, check=None) -> str:
        """Step `seconds`; `mocap_path(t∈[0,1])` → 4×4 target; `check()` returns a failure reason or ''."""
        steps = max(1, int(round(seconds / self.model.opt.timestep)))
        for k in range(steps):
            if mocap_path is not None:
                self._set_gripper(mocap_path((k + 1) / steps))
            mujoco.mj_step(self.model, self.data)
            if check is not None:
                reason = check()
                if reason:
                    return reason
            if not np.all(np.isfinite(self.data.qpos)):
                return "simulation became unstable"
        return ""

    def _apply(self, physics: Physics) -> None:
        m = self.model
        for gid in self._finger_geoms:
            m.geom_friction[gid, 0] = physics.pad_friction  # the contact's: the pads have priority over objects
        m.actuator_forcerange[:] = [-physics.finger_force_n, physics.finger_force_n]

    def execute_grasp(self, T_cam_grasp: np.ndarray, target: int, width: float | None = None,
                      physics: Physics = DEFAULT_PHYSICS) -> GraspOutcome:
        """Pre-grasp APPROACH_TRAVEL (0.10 m) back along the approach, approach, close, lift 0.15 m, hold, shake;
        the pads' friction and the fingers' force as `physics` says.

        `T_cam_grasp` is the grasp in the optical camera frame (ARCHITECTURE §2). The gripper opens
        fully for the approach (as Fetch does); `width` is validated but only reported.
        """
        T = np.asarray(T_cam_grasp, dtype=np.float64)
        if T.shape != (4, 4) or not np.all(np.isfinite(T)):
            raise InvalidGrasp("grasp pose must be a finite 4×4 matrix")
        R = T[:3, :3]
        if not np.allclose(R.T @ R, np.eye(3), atol=1e-3) or np.linalg.det(R) < 0:
            raise InvalidGrasp("grasp rotation is not orthonormal and right-handed")
        if not np.allclose(T[3], [0, 0, 0, 1]):
            raise InvalidGrasp("grasp pose's last row must be [0, 0, 0, 1]")
        if width is not None and (not np.isfinite(width) or width < 0 or width > MAX_OPENING + 1e-6):
            raise InvalidGrasp(f"width must be within [0, {MAX_OPENING}] m, got {width}")
        if not 0 <= target < len(self.specs):
            raise InvalidGrasp(f"target instance {target} not in the scene")

        self._restore()
        self._apply(physics)
        T_wg = self.T_world_cam @ T
        approach = T_wg[:3, 2]
        T_pre = T_wg.copy()
        T_pre[:3, 3] -= APPROACH_TRAVEL * approach
        self.place_gripper(T_pre)
        rest_z = self.object_pose(target)[2, 3]

        def outcome(lifted, reason, touched=(), other=False):
            return GraspOutcome(lifted, sorted(set(touched)), other, reason,
                                float(self.object_pose(target)[2, 3] - rest_z))

        if any(True for _ in self._gripper_contacts()):
            return outcome(False, "collision at the pre-grasp pose")

        def no_contact():
            return "contact during the approach" if any(True for _ in self._gripper_contacts()) else ""

        def lerp(T0, T1):
            return lambda s: np.block([[T0[:3, :3], (T0[:3, 3] + s * (T1[:3, 3] - T0[:3, 3]))[:, None]],
                                       [np.zeros((1, 3)), np.ones((1, 1))]])

        reason = self._run(0.25, lerp(T_pre, T_wg), no_contact)
        if reason:
            return outcome(False, reason)
        self.data.ctrl[:] = -0.02  # close with the actuators' force limit
        reason = self._run(0.5)
        touched, fingers = set(), set()
        other = False
        for grip_geom, geom in self._gripper_contacts():
            if grip_geom in self._finger_geoms and self._geom_instance[geom] >= 0:
                if self._geom_instance[geom] == target:
                    touched.add(self.part_labels[self._geom_label[geom] - 1][1])
                    fingers.add(grip_geom)
                else:
                    other = True
        if reason:
            return outcome(False, reason, touched, other)
        if len(fingers) < 2:
            return outcome(False, "the fingers did not close on the object", touched, other)
        T_up = T_wg.copy()
        T_up[2, 3] += 0.15
        reason = self._run(1.0, lerp(T_wg, T_up)) or self._run(0.4)
        if not reason:
            reason = self._run(0.8, tug_path(T_up)) or self._run(0.2)
        if reason:
            return outcome(False, reason, touched, other)
        height = self.object_pose(target)[2, 3] - rest_z
        fingers_end = {g for g, o in self._gripper_contacts() if g in self._finger_geoms
                       and self._geom_instance[o] == target}
        if height < 0.10:
            return outcome(False, f"object not lifted (rose {height:.3f} m)", touched, other)
        if len(fingers_end) < 2:
            return outcome(False, "object not held by both fingers at the end", touched, other)
        return outcome(True, "", touched, other)
