"""Visual motion planning for PSL's Sequencing Module (Dalal et al. 2024, appendix §D.2).

The Sequencing Module moves the arm, collision-free, to a pose near the stage's target before the
local RL policy takes over. Collision checking is done against the scene *point cloud* (from the
calibrated depth cameras, robot and grasped object removed), not against the simulator's
geometry, so the module works from vision alone. The pieces, top to bottom:

- `ArmKinematics`: forward kinematics on a private `MjData` (the simulation's is never touched)
  and a sphere approximation of the arm + gripper, built once from the model's collision geoms.
  A grasped object's points can be attached to the end effector (`attach`), as the paper does
  with the object's convex hull, so the planner carries it around obstacles.
- `PointCloudCollision`: spheres vs. scene points through one cKDTree query. The same check
  serves §D.3.1's grasp test (object points vs. gripper spheres: `ArmKinematics.sphere_mask`).
- `solve_ik`: damped least squares on MuJoCo Jacobians with seeded random restarts, optionally
  only accepting collision-free solutions.
- `plan_path`: straight line if it is free, else an OMPL joint-space planner. The paper uses
  AIT* (Strub & Gammell 2020); the ompl 2.0.1 wheel has no AIT*/ABIT*, so the default is BIT*
  (AIT*'s predecessor from the same informed, batch-sampling family), stopping at its first
  solution, then path shortcutting. Planning stops after a *count* of validity checks, not a
  time, and OMPL's RNG is seeded, so a plan is reproducible given the seed.
- `densify`: waypoints close enough for a joint-space controller to track.

Self-collision is not checked (the paper checks robot vs. scene only).
"""
from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from itertools import pairwise

import mujoco
import numpy as np
from scipy.cluster.vq import kmeans2
from scipy.spatial import ConvexHull, QhullError, cKDTree

ATTACHED_RADIUS = 0.01          # m, spheres standing in for the grasped object's hull vertices
Validity = Callable[[np.ndarray], bool]   # is_valid(q): joint configuration is collision-free


# ---------------------------------------------------------------------------------------------
# Sphere approximation of collision geoms (each in its geom's local frame)


Spheres = tuple[np.ndarray, np.ndarray]   # centres (M, 3), radii (M,)


def _segment_spheres(radius: float, half_length: float, capsule: bool) -> Spheres:
    """Spheres along the z axis, spaced <= radius. Each is inflated to sqrt(r^2 + (s/2)^2) so the
    side surface between two neighbours is covered too."""
    if capsule:  # centres on the whole segment: the end caps are the end spheres
        n = max(2, math.ceil(2 * half_length / radius) + 1) if half_length > 0 else 1
        z = np.linspace(-half_length, half_length, n)
        step = 2 * half_length / (n - 1) if n > 1 else 0.0
    else:        # cylinder: one sphere per slab, centred in it, so the flat ends are covered
        n = max(1, math.ceil(2 * half_length / radius))
        step = 2 * half_length / n
        z = -half_length + step * (np.arange(n) + 0.5)
    centres = np.column_stack([np.zeros(n), np.zeros(n), z])
    return centres, np.full(n, math.hypot(radius, step / 2))


def _box_spheres(half: np.ndarray, max_per_axis: int = 4) -> Spheres:
    """A grid of cells about the box's smallest half-size; one sphere circumscribing each cell."""
    n = np.clip(np.ceil(half / half.min()), 1, max_per_axis).astype(int)
    cell = 2 * half / n
    axes = [-half[i] + cell[i] * (np.arange(n[i]) + 0.5) for i in range(3)]
    centres = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    return centres, np.full(len(centres), 0.5 * np.linalg.norm(cell))


def _solid_samples(vertices: np.ndarray, spacing: float = 0.005) -> np.ndarray:
    """Points filling the convex hull of `vertices`: its surface (triangles sampled at ~spacing),
    an interior grid (2*spacing) and the frame origin (the geom's centre)."""
    hull = ConvexHull(vertices)
    rng = np.random.default_rng(0)   # fixed: the decomposition must not vary run to run
    tris = vertices[hull.simplices]
    areas = 0.5 * np.linalg.norm(np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]), axis=1)
    counts = np.ceil(areas / spacing ** 2).astype(int)
    tri = np.repeat(tris, counts, axis=0)
    u, v = rng.random((2, len(tri)))
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    edge1, edge2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    surface = tri[:, 0] + u[:, None] * edge1 + v[:, None] * edge2
    lo, hi = vertices.min(0), vertices.max(0)
    grid = np.stack(np.meshgrid(*[np.arange(lo[i], hi[i], 2 * spacing) for i in range(3)],
                                indexing="ij"), -1).reshape(-1, 3)
    inside = (grid @ hull.equations[:, :3].T + hull.equations[:, 3] <= 0).all(1)
    return np.vstack([hull.points[hull.vertices], surface, grid[inside], np.zeros((1, 3))])


def _cluster_spheres(points: np.ndarray, slack: float, max_spheres: int = 16) -> Spheres:
    """k-means the solid's points into spheres (radius: farthest member + slack). k grows until the
    largest sphere is no fatter than ~1.15x the solid's smallest half-extent (principal axes):
    ~120 spheres for a Panda."""
    centred = points - points.mean(0)
    extent = np.ptp(centred @ np.linalg.svd(centred, full_matrices=False)[2].T, axis=0) / 2
    target = 1.15 * extent.min() + slack
    for k in range(1, max_spheres + 1):
        if k == 1:
            centres, labels = points.mean(0, keepdims=True), np.zeros(len(points), int)
        else:
            centres, labels = kmeans2(points, k, minit="++", seed=np.random.default_rng(k))
        keep = np.unique(labels)
        centres = centres[keep]
        labels = np.searchsorted(keep, labels)
        dist = np.linalg.norm(points - centres[labels], axis=1)
        radii = np.zeros(len(centres))
        np.maximum.at(radii, labels, dist)
        radii += slack
        if radii.max() <= target:
            break
    return centres, radii


def geom_spheres(model: mujoco.MjModel, geom: int) -> Spheres:
    """Spheres (centres in the geom's frame, radii) covering one collision geom."""
    kind, size = model.geom_type[geom], model.geom_size[geom]
    if kind == mujoco.mjtGeom.mjGEOM_SPHERE:
        return np.zeros((1, 3)), np.array([size[0]])
    if kind in (mujoco.mjtGeom.mjGEOM_CAPSULE, mujoco.mjtGeom.mjGEOM_CYLINDER):
        return _segment_spheres(size[0], size[1], capsule=kind == mujoco.mjtGeom.mjGEOM_CAPSULE)
    if kind == mujoco.mjtGeom.mjGEOM_BOX:
        return _box_spheres(np.asarray(size, float))
    if kind == mujoco.mjtGeom.mjGEOM_MESH:
        # Compiled meshes are expressed in their geom's frame (MuJoCo recentres them).
        mesh = model.geom_dataid[geom]
        start, count = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        vertices = np.asarray(model.mesh_vert[start:start + count], float)
    elif kind == mujoco.mjtGeom.mjGEOM_ELLIPSOID:
        u = np.random.default_rng(0).normal(size=(400, 3))
        vertices = size * u / np.linalg.norm(u, axis=1, keepdims=True)
    else:
        raise ValueError(f"geom {model.geom(geom).name!r}: type {kind} has no sphere approximation")
    spacing = 0.005
    try:
        points = _solid_samples(vertices, spacing)
    except QhullError:           # flat or degenerate mesh: its vertices are the solid
        points = vertices
    return _cluster_spheres(points, slack=spacing / 2)


# ---------------------------------------------------------------------------------------------
# Kinematics


class ArmKinematics:
    """FK, Jacobians and sphere geometry of one arm, on a private MjData.

    `sync(data)` copies the live qpos (objects, gripper, other joints) into the scratch data;
    `fk(q)` then overwrites only the arm joints. Spheres cover every collision geom of the first
    arm joint's body and its descendants (links, hand, fingers), plus any attached object."""

    def __init__(self, model: mujoco.MjModel, joint_names: list[str], ee_site: str,
                 data: mujoco.MjData | None = None):
        self.model = model
        self.data = mujoco.MjData(model)
        if data is not None:
            self.sync(data)
        joints = [model.joint(name).id for name in joint_names]
        for name, j in zip(joint_names, joints):
            if model.jnt_type[j] not in (mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE):
                raise ValueError(f"joint {name!r}: only hinge and slide joints are supported")
        self.joint_names = list(joint_names)
        self.qpos_adr = model.jnt_qposadr[joints].copy()
        self.dof_adr = model.jnt_dofadr[joints].copy()
        self.limited = model.jnt_limited[joints].astype(bool)
        # an unlimited joint's box, for IK's random restarts and clamping: one turn
        self.lower = np.where(self.limited, model.jnt_range[joints, 0], -np.pi)
        self.upper = np.where(self.limited, model.jnt_range[joints, 1], np.pi)
        self.site = model.site(ee_site).id
        self.ndof = len(joints)

        # Bodies of the arm's subtree: the first joint's body and everything below it.
        root = model.jnt_bodyid[joints[0]]

        def below_root(body: int) -> bool:
            while body > 0:
                if body == root:
                    return True
                body = model.body_parentid[body]
            return False

        self.bodies = np.array([b for b in range(model.nbody) if below_root(b)])
        arm = set(self.bodies.tolist())
        geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] in arm
                 and (model.geom_contype[g] or model.geom_conaffinity[g])]
        centres, radii, owner = [], [], []
        for g in geoms:
            c, r = geom_spheres(model, g)
            centres.append(c)
            radii.append(r)
            owner.append(np.full(len(r), g))
        self.geoms = np.array(geoms)
        self._local = np.vstack(centres)               # (M, 3), in each sphere's geom frame
        self._radii = np.concatenate(radii)
        self.sphere_geom = np.concatenate(owner)        # (M,) geom id of each sphere
        self._attached = np.zeros((0, 3))               # grasped object, in the EE frame

    @property
    def num_spheres(self) -> int:
        return len(self._radii) + len(self._attached)

    def sync(self, data: mujoco.MjData) -> None:
        """Take everything but the arm joints (objects, gripper, mocap) from the live data."""
        self.data.qpos[:] = data.qpos
        self.data.mocap_pos[:] = data.mocap_pos
        self.data.mocap_quat[:] = data.mocap_quat

    def arm_qpos(self, data: mujoco.MjData) -> np.ndarray:
        return np.array(data.qpos[self.qpos_adr])

    def inside(self, q) -> np.ndarray:
        """The nearest joints within the limits (an unlimited joint as it is). MuJoCo's limits are
        soft: a joint pushed against its stop sits a little past it (4-7 mrad on Meta-World's
        Sawyer after a learned grasp)."""
        q = np.asarray(q, float)
        return np.where(self.limited, np.clip(q, self.lower, self.upper), q)

    def fk(self, q, base_qpos=None) -> tuple[np.ndarray, np.ndarray]:
        """EE site position (3,) and rotation (3, 3) at arm joints q. `base_qpos`, if given,
        replaces the synced full qpos first."""
        if base_qpos is not None:
            self.data.qpos[:] = base_qpos
        self.data.qpos[self.qpos_adr] = q
        mujoco.mj_kinematics(self.model, self.data)
        site = self.site
        return self.data.site_xpos[site].copy(), self.data.site_xmat[site].reshape(3, 3).copy()

    def jacobian(self) -> np.ndarray:
        """(6, ndof) site Jacobian [position; rotation] at the last fk, arm columns only."""
        mujoco.mj_comPos(self.model, self.data)  # mj_jac reads cdof/subtree_com, which it sets
        jacp, jacr = np.zeros((3, self.model.nv)), np.zeros((3, self.model.nv))
        mujoco.mj_jacSite(self.model, self.data, jacp, jacr, self.site)
        return np.vstack([jacp[:, self.dof_adr], jacr[:, self.dof_adr]])

    def spheres(self, q=None, mask: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """World centres (M, 3) and radii (M,) of the robot's spheres (plus the attached object)
        at joints q (None: the scratch data's qpos as the last sync/fk left it). `mask` (from
        `sphere_mask`) selects robot spheres only."""
        if q is not None:
            self.fk(q)
        else:
            mujoco.mj_kinematics(self.model, self.data)
        local, radii, geom = self._local, self._radii, self.sphere_geom
        if mask is not None:
            local, radii, geom = local[mask], radii[mask], geom[mask]
        rot = self.data.geom_xmat[geom].reshape(-1, 3, 3)
        centres = self.data.geom_xpos[geom] + np.einsum("mij,mj->mi", rot, local)
        if len(self._attached) and mask is None:
            site_rot = self.data.site_xmat[self.site].reshape(3, 3)
            held = self.data.site_xpos[self.site] + self._attached @ site_rot.T
            centres = np.vstack([centres, held])
            radii = np.concatenate([radii, np.full(len(held), ATTACHED_RADIUS)])
        return centres, radii

    def sphere_mask(self, body_prefix: str) -> np.ndarray:
        """Robot spheres whose body name starts with `body_prefix` (e.g. the gripper's, for the
        §D.3.1 grasp check against the object's points)."""
        names = [self.model.body(self.model.geom_bodyid[g]).name for g in self.sphere_geom]
        return np.array([name.startswith(body_prefix) for name in names])

    def attach(self, points_world: np.ndarray, q=None) -> None:
        """Make a grasped object (its points from vision, world frame, seen at joints q; None:
        the scratch qpos) part of the robot: its convex hull's vertices, fixed in the EE frame.
        Remove those points from the scene cloud too, or the robot collides with its load."""
        points = np.asarray(points_world, float).reshape(-1, 3)
        if len(points) >= 4:
            try:
                points = points[ConvexHull(points).vertices]
            except QhullError:   # flat or collinear: keep the points themselves
                pass
        pos, rot = self.fk(q if q is not None else self.data.qpos[self.qpos_adr])
        self._attached = (points - pos) @ rot

    def detach(self) -> None:
        self._attached = np.zeros((0, 3))


# ---------------------------------------------------------------------------------------------
# Collision against a point cloud


class PointCloudCollision:
    """Scene points (N, 3) vs. spheres. `margin` pads every sphere (depth noise, voxelisation)."""

    def __init__(self, points: np.ndarray, margin: float = 0.01):
        self.points = np.asarray(points, float).reshape(-1, 3)
        self.margin = margin
        self.tree = cKDTree(self.points) if len(self.points) else None

    def collides(self, centres: np.ndarray, radii: np.ndarray) -> bool:
        if self.tree is None:
            return False
        # One query for all spheres: nearest point within the largest padded radius; misses
        # come back as inf.
        reach = radii + self.margin
        dist, _ = self.tree.query(centres, k=1, distance_upper_bound=float(reach.max()))
        return bool((dist <= reach).any())

    def min_distance(self, centres: np.ndarray, radii: np.ndarray) -> float:
        """Smallest sphere-surface-to-point distance (negative: penetrating), margin excluded."""
        if self.tree is None:
            return math.inf
        dist, _ = self.tree.query(centres, k=1)
        return float((dist - radii).min())


def validity_checker(kin: ArmKinematics, cloud: PointCloudCollision) -> Validity:
    """is_valid(q) for `solve_ik`/`plan_path`: joints in limits, spheres clear of the cloud."""
    def is_valid(q) -> bool:
        q = np.asarray(q)
        if (q < kin.lower).any() or (q > kin.upper).any():
            return False
        return not cloud.collides(*kin.spheres(q))
    return is_valid


# ---------------------------------------------------------------------------------------------
# Inverse kinematics


def _rotation_error(target: np.ndarray, current: np.ndarray) -> np.ndarray:
    """World-frame axis-angle taking `current` to `target` (log of target @ current^T)."""
    qt, qc, err = np.zeros(4), np.zeros(4), np.zeros(4)
    mujoco.mju_mat2Quat(qt, target.reshape(-1))
    mujoco.mju_mat2Quat(qc, current.reshape(-1))
    mujoco.mju_negQuat(qc, qc)
    mujoco.mju_mulQuat(err, qt, qc)
    vel = np.zeros(3)
    mujoco.mju_quat2Vel(vel, err, 1.0)
    return vel


def solve_ik(kin: ArmKinematics, target_pos, target_rot=None, q_start=None,
             rng: np.random.Generator | None = None, restarts: int = 8, tol: float = 5e-3,
             rot_tol: float = 0.05, iters: int = 200, damping: float = 0.05,
             valid: Validity | None = None) -> np.ndarray | None:
    """Joints putting the EE site at `target_pos` (and `target_rot`, 3x3, if given): damped least
    squares, clamped to the limits, from `q_start` then from up to `restarts` random configs drawn
    from `rng`. A converged solution that `valid` rejects counts as a failed try. None if none."""
    rng = rng if rng is not None else np.random.default_rng(0)
    target_pos = np.asarray(target_pos, float)
    rows = slice(0, 6) if target_rot is not None else slice(0, 3)
    max_step = 0.2   # rad per iteration: keeps DLS in its linear regime far from the target
    seeds = [np.asarray(q_start, float)] if q_start is not None else []
    seeds += [rng.uniform(kin.lower, kin.upper) for _ in range(restarts)]
    for q in seeds:
        q = np.clip(q, kin.lower, kin.upper)
        for _ in range(iters):
            pos, rot = kin.fk(q)
            err_pos = target_pos - pos
            err_rot = (_rotation_error(np.asarray(target_rot), rot) if target_rot is not None
                       else np.zeros(3))
            if np.linalg.norm(err_pos) < tol and np.linalg.norm(err_rot) < rot_tol:
                if valid is None or valid(q):
                    return q
                break
            jac = kin.jacobian()[rows]
            err = np.concatenate([err_pos, err_rot])[rows]
            dq = jac.T @ np.linalg.solve(jac @ jac.T + damping ** 2 * np.eye(len(err)), err)
            dq *= min(1.0, max_step / (np.abs(dq).max() + 1e-12))
            q = np.clip(q + dq, kin.lower, kin.upper)
    return None


# ---------------------------------------------------------------------------------------------
# Motion planning


@dataclass
class PlanResult:
    path: list[np.ndarray] | None   # joint waypoints, start to goal; None unless status "exact"
    status: str                     # "exact" | "failed" | "start_invalid" | "goal_invalid"
    checks: int                     # validity checks spent (straight line + planner + verification)
    seconds: float


PLANNERS = ("bitstar", "rrtconnect")


def densify(path: list[np.ndarray], max_step: float) -> list[np.ndarray]:
    """Waypoints along `path` no more than `max_step` (rad, max-norm) apart, ends included."""
    out = [np.asarray(path[0], float)]
    for a, b in pairwise(path):
        a, b = np.asarray(a, float), np.asarray(b, float)
        n = max(1, math.ceil(np.abs(b - a).max() / max_step - 1e-9))
        out += [a + (b - a) * (i / n) for i in range(1, n)] + [b.copy()]
    return out


def _path_valid(path: list[np.ndarray], is_valid, resolution: float) -> bool:
    return all(is_valid(q) for q in densify(path, resolution)[1:-1])


def _ompl_plan(kin: ArmKinematics, is_valid, q_start, q_goal, budget: int, planner: str, seed: int,
               resolution: float) -> tuple[list[np.ndarray] | None, int]:
    """One OMPL query -> (waypoints or None, checks spent). All OMPL objects live in this
    scope, so nanobind frees them on return."""
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou
    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    # OMPL's seed generator is reseeded by every setSeed > 0 (0 is ignored once sampling has
    # started), and planner, sampler and simplifier draw their RNG seeds from it in a fixed order.
    ou.RNG.setSeed(seed + 1)
    n = kin.ndof
    space = ob.RealVectorStateSpace(n)
    bounds = ob.RealVectorBounds(n)
    # an unlimited joint's bounds hold both ends (OMPL refuses a start or goal outside them)
    low = np.where(kin.limited, kin.lower, np.minimum(kin.lower, np.minimum(q_start, q_goal)))
    high = np.where(kin.limited, kin.upper, np.maximum(kin.upper, np.maximum(q_start, q_goal)))
    for i in range(n):
        bounds.setLow(i, float(low[i]))
        bounds.setHigh(i, float(high[i]))
    space.setBounds(bounds)
    counter = [0]

    def check(state) -> bool:
        counter[0] += 1
        return bool(is_valid(np.array([state[i] for i in range(n)])))

    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(check)
    # OMPL's resolution is a fraction of the space's extent, and steps in the L2 norm (>= max-norm):
    # half of `resolution` so that the final check at `resolution` (other points) rarely disagrees.
    si.setStateValidityCheckingResolution(0.5 * resolution / space.getMaximumExtent())
    si.setup()
    start, goal = space.allocState(), space.allocState()
    for i in range(n):
        start[i], goal[i] = float(q_start[i]), float(q_goal[i])
    pdef = ob.ProblemDefinition(si)
    pdef.setStartAndGoalStates(start, goal)
    if planner == "bitstar":
        algo = og.BITstar(si)
        algo.setStopOnSolnImprovement(True)   # first solution is enough: it hands off to RL
    else:
        algo = og.RRTConnect(si)
    algo.setProblemDefinition(pdef)
    algo.setup()
    # A count, not seconds: the same seed explores the same samples regardless of machine load.
    out_of_checks = ob.PlannerTerminationCondition(lambda: counter[0] >= budget)
    solved = ob.exactSolnPlannerTerminationCondition(pdef)
    algo.solve(ob.plannerOrTerminationCondition(out_of_checks, solved))
    if not pdef.hasExactSolution():
        return None, counter[0]
    path = pdef.getSolutionPath()
    og.PathSimplifier(si).simplifyMax(path)   # shortcutting until no improvement (no time limit)
    waypoints = [np.array([path.getState(k)[i] for i in range(n)])
                 for k in range(path.getStateCount())]
    waypoints[0], waypoints[-1] = np.array(q_start, float), np.array(q_goal, float)
    return waypoints, counter[0]


def plan_path(kin: ArmKinematics, is_valid: Validity, q_start, q_goal,
              max_checks: int = 20000, planner: str = "bitstar", seed: int = 0,
              resolution: float = 0.01) -> PlanResult:
    """Collision-free joint path from q_start to q_goal, both taken to the nearest state within
    the joint limits (`kin.inside`: OMPL plans inside its bounds, and a start a few mrad past a
    stop is one the arm reaches from where it stands); every point of `densify(path,
    resolution)` is valid. `max_checks` bounds the search; the shortcutting and the final
    verification of a found path spend a few more (all counted in `checks`)."""
    if planner not in PLANNERS:
        raise ValueError(f"unknown planner {planner!r}; valid: {', '.join(PLANNERS)}")
    t0 = time.perf_counter()
    q_start, q_goal = kin.inside(q_start), kin.inside(q_goal)
    checks = 0

    def counted(q) -> bool:
        nonlocal checks
        checks += 1
        return is_valid(q)

    def result(path, status):
        return PlanResult(path, status, checks, time.perf_counter() - t0)

    if not counted(q_start):
        return result(None, "start_invalid")
    if not counted(q_goal):
        return result(None, "goal_invalid")
    # The common case: nothing in the way.
    if _path_valid([q_start, q_goal], counted, resolution):
        return result([q_start, q_goal], "exact")
    path, spent = _ompl_plan(kin, is_valid, q_start, q_goal, max_checks - checks, planner, seed,
                             resolution)
    checks += spent
    # OMPL checked its edges at its own points; confirm at the points an executor will visit.
    if path is None or not _path_valid(path, counted, resolution):
        return result(None, "failed")
    return result(path, "exact")
