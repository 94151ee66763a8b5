"""Plan-Seq-Learn's Sequencing-module perception (Dalal et al. 2024, appendix D.2 and D.3.1).

Calibrated RGB-D fixed views -> per-object point clouds and positions (the motion planner's target),
and a scene point cloud without the robot (its collision scene):

- Projection: each view's depth map goes to world points through its K and camera pose, then the
  merged cloud is cropped to the workspace, voxel down-sampled (5 mm) and pruned of statistical
  outliers (points whose mean distance to their 20 nearest neighbours exceeds the cloud's mean of
  that quantity by `std_ratio` standard deviations).
- Segmentation: a `Segmenter` gives per-label masks and the robot's mask; masks are cleaned by
  filling holes and keeping the largest connected component. An object's position is the mean of
  its points. The mean is over the *visible* surface, so it is biased toward the cameras by up to
  about half the object's depth: on robosuite/lift (4 cm cube, agentview + sideview, 128 px) the
  estimate sits 1.2-1.3 cm from the cube's centre, ~0.8 cm toward agentview (+x) and ~0.9 cm up
  (tests/test_psl_perception.py).
- `principal_axis_angle` is the "turned" check of D.3.1 (a knob's principal axis vs vertical).

Pixel convention: pixel (row i, column j) is the ray through (u, v) = (j + 0.5, i + 0.5), i.e.
pixel *centres*, with K's principal point at (size/2, size/2) as `tasks.render.Cameras` gives it
(MuJoCo's optical axis passes through the image centre, the corner between the 4 middle pixels).
Checked on robosuite/lift: the table top (z = 0.800 m) reprojects to 0.80000 m with std < 1e-6
from agentview at 128 px with +0.5, and to 0.8016 m (std 0.3 mm) with the pixel index. The exact
inverse, world point -> pixel index, is therefore floor(u), floor(v); the calibration test in
tests/test_manipulation.py takes round(u), which is within its 5x5 window either way.

Only numpy and scipy: open3d (0.20) is a ~400 MB wheel that brings a web-visualisation stack for
what here is a few lines of numpy (a voxel grid via np.unique) and scipy's cKDTree (neighbours).
No torch either: tensors from a TensorDict convert through np.asarray (`View.from_observation`).
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

PIXEL_CENTRE = 0.5   # pixel index j covers [j, j + 1) in u; its ray passes through j + 0.5


@dataclass
class View:
    """One calibrated camera image: depth (H, W) metres along the optical axis, K (3, 3),
    pose (4, 4) world-from-camera in OpenCV axes, segmentation (H, W) body ids (-1: none),
    rgb (3, H, W) uint8."""
    depth: np.ndarray
    K: np.ndarray
    pose: np.ndarray
    segmentation: np.ndarray | None = None
    rgb: np.ndarray | None = None
    name: str = ""

    @classmethod
    def from_observation(cls, obs: Mapping, camera: str) -> View:
        """From an env's tensordict (`depth_<cam>`, `intrinsics_<cam>`, `camera_pose_<cam>`,
        optional `segmentation_<cam>`, `rgb_<cam>`); leading singleton channel dims are dropped."""
        def get(key):
            return np.asarray(obs[key]) if key in obs else None
        depth, segmentation = get(f"depth_{camera}"), get(f"segmentation_{camera}")
        return cls(depth=depth.reshape(depth.shape[-2:]), K=get(f"intrinsics_{camera}"),
                   pose=get(f"camera_pose_{camera}"),
                   segmentation=(None if segmentation is None
                                 else segmentation.reshape(segmentation.shape[-2:])),
                   rgb=get(f"rgb_{camera}"), name=camera)


# ------------------------------------------------------------------------------ point clouds
def project(depth: np.ndarray, K: np.ndarray, pose: np.ndarray, mask: np.ndarray | None = None,
            max_depth: float = 10.0) -> np.ndarray:
    """(N, 3) float64 world points of the pixels in `mask` (all if None) whose depth is finite,
    > 0 and < `max_depth` (MuJoCo renders empty sky at the far plane). Row-major pixel order."""
    depth = np.asarray(depth, np.float64)
    valid = np.isfinite(depth) & (depth > 0) & (depth < max_depth)
    if mask is not None:
        valid &= np.asarray(mask, bool)
    v, u = np.nonzero(valid)
    K, pose = np.asarray(K, np.float64), np.asarray(pose, np.float64)
    z = depth[v, u]
    camera = np.stack([z * (u + PIXEL_CENTRE - K[0, 2]) / K[0, 0],
                       z * (v + PIXEL_CENTRE - K[1, 2]) / K[1, 1], z], axis=1)
    return camera @ pose[:3, :3].T + pose[:3, 3]


def crop(points: np.ndarray, low, high) -> np.ndarray:
    """The points inside the axis-aligned box [low, high] (bounds included)."""
    inside = np.all((points >= np.asarray(low)) & (points <= np.asarray(high)), axis=1)
    return points[inside]


def voxel_downsample(points: np.ndarray, size: float = 0.005) -> np.ndarray:
    """One point per occupied voxel of edge `size`: the centroid of its points, in lexicographic
    order of the voxel index (deterministic)."""
    if len(points) == 0:
        return points.reshape(0, 3)
    keys = np.floor(points / size).astype(np.int64)
    _, inverse, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    sums = np.zeros((len(counts), 3))
    np.add.at(sums, inverse.reshape(-1), points)
    return sums / counts[:, None]


def remove_outliers(points: np.ndarray, neighbours: int = 20, std_ratio: float = 2.0) -> np.ndarray:
    """Statistical outlier removal: drop points whose mean distance to their `neighbours` nearest
    neighbours exceeds the mean of that over the cloud plus `std_ratio` standard deviations.
    A cloud of at most `neighbours` points is returned as is."""
    if len(points) <= neighbours:
        return points
    distances, _ = cKDTree(points).query(points, k=neighbours + 1)   # column 0: the point itself
    mean = distances[:, 1:].mean(axis=1)
    return points[mean <= mean.mean() + std_ratio * mean.std()]


def clean_mask(mask: np.ndarray) -> np.ndarray:
    """Fill the mask's holes and keep its largest connected component (4-connected)."""
    filled = ndimage.binary_fill_holes(np.asarray(mask, bool))
    labels, count = ndimage.label(filled)
    if count <= 1:
        return filled
    sizes = np.bincount(labels.ravel())[1:]
    return labels == 1 + int(np.argmax(sizes))


def principal_axis_angle(points: np.ndarray, axis, reference=(0.0, 0.0, 1.0)) -> float:
    """Angle (rad) of the points' principal axis (largest-variance direction, by SVD), projected
    onto the plane orthogonal to `axis`, from the projection of `reference` (default world z:
    "from vertical"). Signed, right-handed about `axis`; a line has no direction, so the angle is
    wrapped to [-pi/2, pi/2): abs() of it is the unsigned angle from `reference`."""
    n = np.asarray(axis, np.float64) / np.linalg.norm(axis)
    centred = np.asarray(points, np.float64) - np.mean(points, axis=0)
    principal = np.linalg.svd(centred, full_matrices=False)[2][0]
    p, r = (x - np.dot(x, n) * n for x in (principal, np.asarray(reference, np.float64)))
    if np.linalg.norm(r) < 1e-9:
        raise ValueError("reference is parallel to axis: pass another reference")
    angle = np.arctan2(np.dot(np.cross(r, p), n), np.dot(r, p))
    return float((angle + np.pi / 2) % np.pi - np.pi / 2)


# ------------------------------------------------------------------------------ segmentation
class Segmenter:
    """Masks of labelled objects and of the robot in a view. Takes whole views (RGB included) so
    that a learned segmenter (SAM with a text/point prompt) can implement it."""

    def masks(self, view: View, labels: Sequence[str]) -> dict[str, np.ndarray]:
        """{label: bool (H, W)}."""
        raise NotImplementedError

    def robot_mask(self, view: View) -> np.ndarray:
        """bool (H, W): the robot's pixels."""
        raise NotImplementedError


class SimulatorSegmenter(Segmenter):
    """Reads the simulator's instance masks (`view.segmentation`, body id per pixel). It stands in
    for SAM (Kirillov et al. 2023), whose weights cannot be fetched offline; the interface takes
    RGB views, so a learned segmenter can replace it.

    body_names: index = body id (`env.body_names`). grounding: label -> body names of that object
    (e.g. {"red cube": ["cube_main"]}). robot_bodies: the robot's body names. parents (optional,
    `model.body_parentid`): each named body then also covers the bodies below it in the tree."""

    def __init__(self, body_names: Sequence[str], grounding: Mapping[str, Sequence[str]],
                 robot_bodies: Sequence[str] = (), parents: Sequence[int] | None = None):
        self.body_names = list(body_names)
        index = {name: i for i, name in enumerate(self.body_names)}
        missing = [b for bodies in (*grounding.values(), robot_bodies) for b in bodies
                   if b not in index]
        if missing:
            raise KeyError(f"unknown bodies {missing}; valid: {', '.join(self.body_names)}")

        def ids(names):
            wanted = {index[n] for n in names}
            if parents is not None:
                for body in range(len(self.body_names)):
                    b = body
                    while b not in wanted and b != 0:
                        b = int(parents[b])
                    if b in wanted:
                        wanted.add(body)
            return np.array(sorted(wanted), np.int64)

        self.ids = {label: ids(bodies) for label, bodies in grounding.items()}
        self.robot_ids = ids(robot_bodies)

    @staticmethod
    def _segmentation(view: View) -> np.ndarray:
        if view.segmentation is None:
            raise ValueError(f"view {view.name!r} has no segmentation (task.segmentation=true)")
        return np.asarray(view.segmentation)

    def masks(self, view: View, labels: Sequence[str]) -> dict[str, np.ndarray]:
        unknown = [label for label in labels if label not in self.ids]
        if unknown:
            raise KeyError(f"unknown labels {unknown}; valid: {', '.join(self.ids)}")
        segmentation = self._segmentation(view)
        return {label: np.isin(segmentation, self.ids[label]) for label in labels}

    def robot_mask(self, view: View) -> np.ndarray:
        return np.isin(self._segmentation(view), self.robot_ids)


# ------------------------------------------------------------------------------ the scene
class ScenePerception:
    """Object point clouds / positions and the robot-free scene cloud from calibrated views."""

    def __init__(self, segmenter: Segmenter, workspace_low, workspace_high, voxel: float = 0.005,
                 neighbours: int = 20, std_ratio: float = 2.0, max_depth: float = 10.0):
        self.segmenter = segmenter
        self.low = np.asarray(workspace_low, np.float64)
        self.high = np.asarray(workspace_high, np.float64)
        self.voxel, self.neighbours = voxel, neighbours
        self.std_ratio, self.max_depth = std_ratio, max_depth

    def _process(self, clouds: list[np.ndarray]) -> np.ndarray:
        points = np.concatenate(clouds) if clouds else np.zeros((0, 3))
        points = voxel_downsample(crop(points, self.low, self.high), self.voxel)
        return remove_outliers(points, self.neighbours, self.std_ratio)

    def object_points(self, views: Sequence[View], label: str) -> np.ndarray:
        """(N, 3): per view the cleaned mask of `label` projected; merged, cropped, voxelised,
        pruned."""
        clouds = []
        for view in views:
            mask = clean_mask(self.segmenter.masks(view, [label])[label])
            clouds.append(project(view.depth, view.K, view.pose, mask, self.max_depth))
        return self._process(clouds)

    def object_position(self, views: Sequence[View], label: str) -> np.ndarray | None:
        """(3,) mean of the object's points (biased toward the cameras: visible surface only),
        or None where no view sees it."""
        points = self.object_points(views, label)
        return points.mean(axis=0) if len(points) else None

    def scene_points(self, views: Sequence[View], exclude: Sequence[str] = ()) -> np.ndarray:
        """(N, 3): everything in the workspace but the robot and the `exclude` labels (a grasped
        object), processed as object_points. The removed masks are hole-filled but keep all their
        components: a stray robot fragment left in the scene would collide with the robot itself."""
        clouds = []
        for view in views:
            removed = self.segmenter.robot_mask(view)
            for mask in self.segmenter.masks(view, list(exclude)).values():
                removed = removed | mask
            keep = ~ndimage.binary_fill_holes(removed)
            clouds.append(project(view.depth, view.K, view.pose, keep, self.max_depth))
        return self._process(clouds)
