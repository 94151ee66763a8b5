"""The thesis's UR10 (ur10_space_assembly_thesis Tab. 3-1, §4.2.1) and its joint grid, in MuJoCo.

The arm is a MuJoCo model built here from the thesis's Denavit-Hartenberg table (link lengths,
offsets, masses, centres of mass), on a pedestal beside a table. Four joints move on the grids of
§4.2.1 (16 x 10 x 11 x 4 = 7040 poses); the two wrist joints beyond are held. `grid_world(cfg)`
evaluates every grid pose once (forward kinematics and contacts) and caches the result, so the
grid tasks step by table lookup. No TorchRL here: the tasks on this model are in `tasks.ur10`.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import mujoco
import numpy as np

# Tab. 3-1: a [m], d [m], alpha [rad], link mass [kg], centre of mass in the link's DH frame [m].
DH_A = (0.0, -0.612, -0.5723, 0.0, 0.0, 0.0)
DH_D = (0.1273, 0.0, 0.0, 0.1639, 0.1157, 0.0922)
DH_ALPHA = (np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0)
LINK_MASS = (7.1, 12.7, 4.27, 2.0, 2.0, 0.365)
LINK_COM = ((0.021, 0.0, 0.027), (0.38, 0.0, 0.158), (0.24, 0.0, 0.068),
            (0.0, 0.007, 0.018), (0.0, 0.007, 0.018), (0.0, 0.0, -0.026))
JOINT_NAMES = ("shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3")
GRID_JOINTS = 4  # shoulder_pan, shoulder_lift, elbow, wrist_1 move; wrist_2 and wrist_3 are held


def dh_transform(theta: float, a: float, d: float, alpha: float) -> np.ndarray:
    """Standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha)."""
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct],
                     [st, ct * ca, -ct * sa, a * st],
                     [0.0, sa, ca, d],
                     [0.0, 0.0, 0.0, 1.0]])


def dh_forward(q, tool_length: float = 0.0) -> np.ndarray:
    """Tool-tip position in the base frame from the DH chain (independent of the MJCF: tests
    check the model against it)."""
    pose = np.eye(4)
    for i in range(6):
        pose = pose @ dh_transform(q[i], DH_A[i], DH_D[i], DH_ALPHA[i])
    return (pose @ np.array([0.0, 0.0, tool_length, 1.0]))[:3]


def _quat_x(angle: float) -> str:
    return f"{np.cos(angle / 2):.9f} {np.sin(angle / 2):.9f} 0 0"


def build_mjcf(geometry: dict) -> str:
    """MJCF of the UR10 (from DH), pedestal, table, target ball and goal marker.

    Body i carries joint i about its local z; its child sits at Tz(d_i) Tx(a_i) Rx(alpha_i), so the
    chain reproduces the DH product exactly. Links are capsules along each DH offset.
    """
    base_z, table = geometry["base_height"], geometry["table"]
    radius = geometry["link_radius"]
    body_xml, closing = [], []
    for i in range(6):
        name = JOINT_NAMES[i]
        if i == 0:
            pos, quat = "0 0 0", "1 0 0 0"
        else:
            pos = f"{DH_A[i - 1]:.6f} 0 {DH_D[i - 1]:.6f}"
            quat = _quat_x(DH_ALPHA[i - 1])
        # The centre of mass is given in the link's own DH frame, i.e. at this body's child end.
        com = dh_transform(0.0, DH_A[i], DH_D[i], DH_ALPHA[i]) @ np.array([*LINK_COM[i], 1.0])
        segments = [f'<geom name="{name}_offset" type="capsule" fromto="0 0 0 0 0 {DH_D[i]:.6f}" '
                    f'size="{radius}"/>' if DH_D[i] else "",
                    f'<geom name="{name}_link" type="capsule" fromto="0 0 {DH_D[i]:.6f} '
                    f'{DH_A[i]:.6f} 0 {DH_D[i]:.6f}" size="{radius}"/>' if DH_A[i] else ""]
        body_xml.append(
            f'<body name="{name}_link" pos="{pos}" quat="{quat}">'
            f'<joint name="{name}" axis="0 0 1" range="-6.2832 6.2832"/>'
            f'<inertial pos="{com[0]:.5f} {com[1]:.5f} {com[2]:.5f}" mass="{LINK_MASS[i]}" '
            f'diaginertia="0.01 0.01 0.01"/>' + "".join(segments))
        closing.append("</body>")
    tool = (f'<body name="tool" pos="0 0 {DH_D[5]:.6f}">'
            f'<geom name="tool_magnet" type="cylinder" '
            f'fromto="0 0 0 0 0 {geometry["tool_length"]}" '
            f'size="0.03" rgba="0.6 0.6 0.6 1"/>'
            f'<site name="ee" pos="0 0 {geometry["tool_length"]}" size="0.01"/></body>')
    (x0, x1), (y0, y1), top = table["x"], table["y"], table["top"]
    ball = geometry["ball_radius"]
    return f"""
<mujoco model="ur10_grid">
  <compiler angle="radian"/>
  <option timestep="0.002"/>
  <default><geom rgba="0.35 0.45 0.6 1" contype="1" conaffinity="1"/></default>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.8 0.8 0.8 1" contype="0"
          conaffinity="0"/>
    <geom name="pedestal" type="cylinder" fromto="0 0 0 0 0 {base_z - 0.06:.4f}" size="0.09"
          rgba="0.3 0.3 0.3 1"/>
    <geom name="table" type="box" pos="{(x0 + x1) / 2} {(y0 + y1) / 2} {top - 0.025}"
          size="{(x1 - x0) / 2} {(y1 - y0) / 2} 0.025" rgba="0.7 0.6 0.45 1"/>
    <body name="base" pos="0 0 {base_z}">
      <geom name="base_mount" type="cylinder" fromto="0 0 -0.06 0 0 0" size="0.075" contype="0"
            conaffinity="0"/>
      {"".join(body_xml)}{tool}{"".join(closing)}
    </body>
    <body name="target_ball" mocap="true" pos="0 0 {top + ball}">
      <geom type="sphere" size="{ball}" rgba="0.9 0.1 0.1 1" contype="0" conaffinity="0"/>
    </body>
    <body name="goal_marker" mocap="true" pos="0 0 {top + ball}">
      <geom type="sphere" size="{ball}" rgba="0.1 0.8 0.1 0.4" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>"""


@dataclass(frozen=True)
class GridWorld:
    """Every grid pose of the arm, evaluated once: tool tips (world frame) and collisions."""
    grids: tuple[np.ndarray, ...]   # grid angles of the 4 moving joints
    shape: tuple[int, ...]          # (16, 10, 11, 4)
    ee: np.ndarray                  # (7040, 3)
    collides: np.ndarray            # (7040,) arm touches table or pedestal

    @property
    def n_states(self) -> int:
        return int(np.prod(self.shape))

    @property
    def n_actions(self) -> int:
        return int(sum(self.shape))

    def coords(self, index: int) -> np.ndarray:
        return np.array(np.unravel_index(index, self.shape))

    def index(self, coords) -> int:
        return int(np.ravel_multi_index(tuple(coords), self.shape))

    def angles(self, index: int) -> np.ndarray:
        return np.array([g[c] for g, c in zip(self.grids, self.coords(index))])

    def move(self, index: int, action: int) -> tuple[int, bool]:
        """Set one joint to one grid angle: (next pose, blocked). A blocked move keeps the pose."""
        joint = int(np.searchsorted(np.cumsum(self.shape), action, side="right"))
        coords = self.coords(index)
        coords[joint] = action - int(np.sum(self.shape[:joint]))
        nxt = self.index(coords)
        return (index, True) if self.collides[nxt] else (nxt, False)

    def catch_states(self, point: np.ndarray, radius: float) -> np.ndarray:
        return (np.linalg.norm(self.ee - point, axis=1) < radius) & ~self.collides

    def steps_to_set(self, goal_mask: np.ndarray) -> np.ndarray:
        """Fewest actions from every pose into goal_mask: BFS over collision-free poses (inf: none).

        One action sets one joint to any of its values, so the poses one step from a set S are those
        that agree with some member of S on all joints but one: an `any` along each grid axis.
        """
        free = ~self.collides.reshape(self.shape)
        frontier = goal_mask.reshape(self.shape) & free
        dist = np.full(self.shape, np.inf)
        dist[frontier] = 0
        step = 0
        while frontier.any():
            step += 1
            reach = np.zeros(self.shape, dtype=bool)
            for axis in range(len(self.shape)):
                reach |= frontier.any(axis=axis, keepdims=True)
            frontier = reach & free & np.isinf(dist)
            dist[frontier] = step
        return dist.reshape(-1)

    def shortest_path(self, start: int, goal_mask: np.ndarray) -> list[tuple[int, int]]:
        """(action, pose after it) along one fewest-actions path from `start` into goal_mask, a
        move at least (Fig. 4-14: the optimal path, move by move)."""
        dist = self.steps_to_set(goal_mask)
        path, pose = [], start
        while not path or not goal_mask[pose]:
            action = min(range(self.n_actions), key=lambda a: dist[self.move(pose, a)[0]])
            pose = self.move(pose, action)[0]
            path.append((action, pose))
        return path

    def _one_move(self, cost: np.ndarray) -> np.ndarray:
        """Fewest actions to each pose when the poses cost `cost` now, after one more action (a
        move sets one joint to any of its values, its own included: the poses that agree with a
        source on all joints but one)."""
        best = np.full(self.shape, np.inf)
        for axis in range(len(self.shape)):
            best = np.minimum(best, cost.min(axis=axis, keepdims=True))
        return np.where(self.collides.reshape(self.shape), np.inf, best + 1)

    def steps_through(self, start: int, catch_masks: list[np.ndarray]) -> float:
        """Fewest actions from pose `start` that end a move inside each mask in turn (inf: none):
        the optimum of a reach (one mask), a pick-and-place (two) or an assembly (two a ball).

        A stage ends on the move that enters its mask, so each stage takes at least one action;
        the cost of every pose after each stage is relaxed one action at a time (BFS with the
        previous stage's costs as its sources)."""
        cost = np.full(self.shape, np.inf)
        cost[np.unravel_index(start, self.shape)] = 0.0
        for mask in catch_masks:
            cost = self._one_move(cost)
            while True:
                relaxed = np.minimum(cost, self._one_move(cost))
                if np.array_equal(relaxed, cost):
                    break
                cost = relaxed
            cost = np.where(mask.reshape(self.shape), cost, np.inf)
        return float(cost.min())


class ArmModel:
    """The MuJoCo scene: set the four moving joints, read the tool tip, test arm-table contact."""

    def __init__(self, geometry: dict, held: tuple):
        self.xml = build_mjcf(geometry)
        self.model = mujoco.MjModel.from_xml_string(self.xml)
        self.data = mujoco.MjData(self.model)
        self.held = list(held)
        self.ee_site = self.model.site("ee").id
        self.arm_geoms = {self.model.geom(f"{n}_{part}").id for n in JOINT_NAMES
                          for part in ("link", "offset") if _has_geom(self.model, f"{n}_{part}")}
        self.arm_geoms.add(self.model.geom("tool_magnet").id)
        self.obstacles = {self.model.geom("table").id, self.model.geom("pedestal").id}
        # per-geom flags: the contact test reads every contact's geom pair at once (a Python
        # loop over MjContact structs cost ~0.4 ms a step, four mj_forward calls)
        self._is_arm, self._is_obstacle = (np.isin(np.arange(self.model.ngeom), sorted(ids))
                                           for ids in (self.arm_geoms, self.obstacles))

    def pose(self, angles) -> tuple[np.ndarray, bool]:
        """Tool-tip position and whether the arm touches the table or pedestal at these angles."""
        self.data.qpos[:] = list(angles) + self.held
        mujoco.mj_forward(self.model, self.data)
        pairs = self.data.contact.geom   # (ncon, 2): a contact between the arm and an obstacle?
        touches = bool((self._is_arm[pairs].any(1) & self._is_obstacle[pairs].any(1)).any())
        return self.data.site_xpos[self.ee_site].copy(), touches

    def render(self, poses, ball, size: int = 320) -> list[np.ndarray]:
        """RGB images of the arm at each of `poses` (joint angles), the target ball at `ball`,
        from a fixed camera behind the table (Fig. 4-14)."""
        from tasks.render import open_renderer
        self.data.mocap_pos[self.model.body("target_ball").mocapid[0]] = ball
        renderer, camera = open_renderer(self.model, size), mujoco.MjvCamera()
        camera.lookat[:], camera.distance, camera.azimuth, camera.elevation = \
            (-0.6, 0.0, 0.9), 2.6, 150.0, -25.0
        images = []
        for angles in poses:
            self.pose(angles)
            renderer.update_scene(self.data, camera)
            images.append(renderer.render())
        renderer.close()
        return images

    def tool_axes(self) -> np.ndarray:
        """The tool frame's axes (columns, world frame) at the last `pose`: z along the magnet."""
        return self.data.site_xmat[self.ee_site].reshape(3, 3).copy()


def _has_geom(model, name: str) -> bool:
    return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name) >= 0


# The grid is cached per config, and lru_cache keys must be hashable: a config's nested dicts and
# lists are frozen into tuples (lists tagged, so that they thaw back into lists) and thawed for use.
def _freeze(value):
    if isinstance(value, dict):
        return tuple(sorted((k, _freeze(v)) for k, v in value.items()))
    if isinstance(value, (list, tuple)):
        return ("__seq__",) + tuple(_freeze(v) for v in value)
    return value


def _unfreeze(value):
    if isinstance(value, tuple) and value and value[0] == "__seq__":
        return [_unfreeze(v) for v in value[1:]]
    if isinstance(value, tuple):
        return {k: _unfreeze(v) for k, v in value}
    return value


def grid_world(cfg) -> GridWorld:
    """The grid of a task config (`joint_grid`, `held_joints`, `geometry`), built once."""
    return _grid_world(tuple(tuple(g) for g in cfg["joint_grid"].values()),
                       tuple(cfg["held_joints"].values()), _freeze(dict(cfg["geometry"])))


@functools.lru_cache(maxsize=8)
def _grid_world(grid_key: tuple, held: tuple, geometry_key: tuple) -> GridWorld:
    arm = ArmModel(_unfreeze(geometry_key), held)
    grids = tuple(np.asarray(g, dtype=np.float64) for g in grid_key)
    shape = tuple(len(g) for g in grids)
    ee = np.empty((int(np.prod(shape)), 3))
    collides = np.zeros(len(ee), dtype=bool)
    for index, coords in enumerate(np.ndindex(*shape)):
        ee[index], collides[index] = arm.pose([g[c] for g, c in zip(grids, coords)])
    return GridWorld(grids, shape, ee, collides)


class TargetSampler:
    """Ball positions on the table top that some collision-free grid pose can catch."""

    def __init__(self, world: GridWorld, cfg):
        self.world, self.radius = world, float(cfg["reward"]["catch_radius"])
        geometry = cfg["geometry"]
        self.region = np.array(cfg["target_region"], dtype=np.float64)  # [[x0, x1], [y0, y1]]
        self.height = float(geometry["table"]["top"]) + float(geometry["ball_radius"])
        # Only tool tips within the catch radius of the ball's height can catch a ball on the
        # table: the nearest-pose test below needs no others (a few hundred of the ~7000 poses).
        free_ee = world.ee[~world.collides]
        self.catching_ee = free_ee[np.abs(free_ee[:, 2] - self.height) < self.radius]
        if not len(self.catching_ee):
            raise ValueError("no collision-free grid pose reaches the table top's ball height")

    def sample(self, rng: np.random.Generator, n: int, min_separation_from=None, separation=0.0,
               apart_from=None):
        """`n` catchable ball positions. With `min_separation_from`, the i-th is at least
        `separation` from its i-th point (a pick-and-place's goal from its ball); with
        `apart_from`, every one is that far from all those points and from each other (an
        assembly's balls, from the vertices and from one another)."""
        # Rejection sampling: candidates are uniform on the region; only catchable ones are kept.
        free_ee = self.catching_ee
        found = []
        while len(found) < n:
            xy = rng.uniform(self.region[:, 0], self.region[:, 1], size=(64, 2))
            points = np.column_stack([xy, np.full(len(xy), self.height)])
            nearest = np.min(np.linalg.norm(points[:, None] - free_ee[None], axis=-1), axis=1)
            for point in points[nearest < self.radius]:
                if min_separation_from is not None and \
                        np.linalg.norm(point - min_separation_from[len(found)]) < separation:
                    continue
                if apart_from is not None and np.min(np.linalg.norm(
                        np.vstack([apart_from, *found]) - point, axis=1)) < separation:
                    continue
                found.append(point)
                if len(found) == n:
                    break
        return np.array(found)


def hexagon_goals(sampler: TargetSampler, table: dict,
                  layout: dict) -> tuple[np.ndarray, np.ndarray]:
    """The six vertices of the configured hexagon (`center` [m], `circumradius` [m],
    `rotation_deg`) at the ball's height, and the goals the grid can actually place a ball at:
    each vertex moved to the nearest catching tool tip over the table. The thesis's grid has only
    a few dozen such tips, so no hexagon has all six vertices within the catch radius of one
    (conf/task/ur10/hexagon.yaml gives the best placement found); the task reports how far the
    placed balls end from the true vertices (`shape_error`)."""
    angles = np.deg2rad(float(layout["rotation_deg"])) + np.arange(6) * np.pi / 3
    center, radius = np.asarray(layout["center"], dtype=np.float64), float(layout["circumradius"])
    xy = center + radius * np.column_stack([np.cos(angles), np.sin(angles)])
    vertices = np.column_stack([xy, np.full(6, sampler.height)])
    tips = sampler.catching_ee
    on_table = ((tips[:, 0] > table["x"][0]) & (tips[:, 0] < table["x"][1])
                & (tips[:, 1] > table["y"][0]) & (tips[:, 1] < table["y"][1]))
    tips = tips[on_table]
    nearest = np.argmin(np.linalg.norm(vertices[:, None, :2] - tips[None, :, :2], axis=-1), axis=1)
    if len(set(nearest.tolist())) < 6:
        raise ValueError(f"hexagon {layout}: two vertices share the nearest catching tool tip; "
                         "make it larger or move it")
    goals = tips[nearest].copy()
    goals[:, 2] = sampler.height
    return vertices, goals


def hexagon_edges(layout: dict, height: float) -> tuple[np.ndarray, np.ndarray]:
    """The midpoints (at `height`) and headings [rad, modulo pi] of the configured hexagon's six
    edges: where its bars lie and along which direction."""
    angles = np.deg2rad(float(layout["rotation_deg"])) + np.arange(7) * np.pi / 3
    center, radius = np.asarray(layout["center"], dtype=np.float64), float(layout["circumradius"])
    corners = center + radius * np.column_stack([np.cos(angles), np.sin(angles)])
    middles, along = (corners[:-1] + corners[1:]) / 2, corners[1:] - corners[:-1]
    return (np.column_stack([middles, np.full(6, height)]),
            np.mod(np.arctan2(along[:, 1], along[:, 0]), np.pi))
