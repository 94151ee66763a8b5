"""Render profiles for every task that renders with MuJoCo (`task.render=fast|default`).

On a CPU rasterizer (Mesa llvmpipe under MUJOCO_GL=egl) MuJoCo's defaults cost most of a frame:
a 4096^2 shadow map and 4x multisampling, then reflections, fog and haze, and an offscreen buffer
far larger than an 84x84 observation (llvmpipe clears all of it each frame). `fast` turns those off
and sizes the buffer to the observation;
it keeps the skybox (in DMC it is the whole background: without it the image goes black) and it
never changes the image size, channels or dtype, so a policy sees the same tensor layout under
either profile (though not the same pixels: train and evaluate under one profile).
"""
from __future__ import annotations

import atexit
import contextlib
import functools
import hashlib
import os
from typing import ClassVar

import mujoco
import mujoco.gl_context
import numpy as np

PROFILES = ("default", "fast")


class RenderError(RuntimeError):
    """The offscreen renderer could not open: one line, with the cause and what to try."""


@contextlib.contextmanager
def _gl_errors():
    """A GL backend's failure to open as a RenderError: an offscreen context that fails to open
    otherwise surfaces as an AttributeError from its destructor."""
    try:
        yield
    except Exception as error:  # noqa: BLE001 - GL backends fail in backend-specific ways
        backend = os.environ.get("MUJOCO_GL", "unset")
        cause = str(error).splitlines()[0] if str(error) else type(error).__name__
        raise RenderError(
            f"the offscreen renderer did not open under MUJOCO_GL={backend} ({cause}); try "
            "MUJOCO_GL=egl (an EGL driver: a GPU's, or Mesa's llvmpipe), MUJOCO_GL=osmesa "
            "(software), or fewer parallel jobs if memory is short; rerun the same command to "
            "resume from the last checkpoint") from None


def open_renderer(model: mujoco.MjModel, size: int) -> mujoco.Renderer:
    """A mujoco.Renderer, or a RenderError naming the GL backend and what to try."""
    with _gl_errors():
        return mujoco.Renderer(model, size, size)


def _render_assets(model: mujoco.MjModel) -> str:
    """A digest of what a model puts into a GL context (mjr_makeContext): its meshes, textures,
    height fields, skins and flexes, and the visual and statistic settings the context copies
    (offscreen buffer, shadow map, fog, clip planes). Models equal in these draw the same
    through one context, whatever their bodies, sites or materials do (those reach the GL
    through the scene, made from each model by mjv_updateScene at every image)."""
    digest = hashlib.blake2b(digest_size=16)

    def add(name, value):
        digest.update(name.encode())
        digest.update(np.ascontiguousarray(value).tobytes())

    for name in dir(model):
        if name.startswith(("tex_", "mesh_", "hfield_", "skin_", "flex_")):
            add(name, getattr(model, name))
    for group in ("global_", "quality", "headlight", "map", "scale", "rgba"):
        settings = getattr(model.vis, group)
        for name in dir(settings):
            if not name.startswith("_"):
                add(f"vis.{group}.{name}", getattr(settings, name))
    add("stat.extent", model.stat.extent)   # the clip planes', shadow's and fog's scale
    return digest.hexdigest()


class _Context:
    """A GL context and the MjrContext holding a model's meshes and textures in it, shared by
    every image of this process from models with the same render assets: a run's training and
    evaluation envs, and a camera set's RGB, depth and segmentation. Uploading the assets is
    most of a renderer's opening under llvmpipe (0.7 s for Kitchen's 31 MB of textures, more
    than the frames of a short evaluation). mujoco.Renderer always opens a context of its own, so
    `Cameras` repeats its drawing over a shared one. A fork opens its own (the key holds the pid:
    a context is not carried across processes)."""

    open: ClassVar[dict[tuple, _Context]] = {}   # (pid, size, assets) -> context

    def __init__(self, key, model: mujoco.MjModel, size: int):
        self.key, self.users = key, 0
        with _gl_errors():
            self.gl = mujoco.gl_context.GLContext(size, size)
            self.gl.make_current()
            self.mjr = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150.value)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, self.mjr)
        self.mjr.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR

    @classmethod
    def acquire(cls, model: mujoco.MjModel, size: int) -> _Context:
        key = (os.getpid(), size, _render_assets(model))
        if key not in cls.open:
            cls.open[key] = cls(key, model, size)
        context = cls.open[key]
        context.users += 1
        return context

    def release(self) -> None:
        self.users -= 1
        if self.users == 0:
            del self.open[self.key]
            self.mjr.free()
            self.gl.free()


@functools.cache   # once per process; a failed probe raises, is not cached, and is tried again
def check_gl() -> None:
    """Open and close one tiny renderer: a GL backend that cannot render fails here, when a task
    is built (and so when a run is checked), not at its first frame. Cheap beside the renderers
    themselves (~0.2 s against ~1 s each on a PSL scene under llvmpipe, which mostly uploads the
    scene's meshes and textures)."""
    open_renderer(mujoco.MjModel.from_xml_string(
        "<mujoco><worldbody><geom size='.1'/></worldbody></mujoco>"), 16).close()


# Scene flags `fast` turns off at render time (mjtRndFlag names, as dm_control's
# render_flag_overrides takes them).
FAST_RENDER_FLAGS = {"shadow": False, "reflection": False, "fog": False, "haze": False}
# ... as the mjtRndFlag values a scene of our own turns off
FAST_OFF_FLAGS = tuple(getattr(mujoco.mjtRndFlag, f"mjRND_{name.upper()}")
                       for name in FAST_RENDER_FLAGS)


def apply_to_model(model: mujoco.MjModel, profile: str, image_size: int | None = None) -> None:
    """Model-side settings; must run before the first render creates the GL context. Under
    `fast` the offscreen buffer is sized to `image_size`: larger renders then fail, by design."""
    if profile not in PROFILES:
        raise ValueError(f"unknown render profile {profile!r}; valid: {', '.join(PROFILES)}")
    if profile == "fast":
        model.vis.quality.shadowsize = 0   # no shadow map
        model.vis.quality.offsamples = 0   # no multisampling of the offscreen buffer
        model.mat_reflectance[:] = 0.0     # no reflection pass
        if image_size:
            model.vis.global_.offwidth = model.vis.global_.offheight = int(image_size)


def render_flag_overrides(profile: str) -> dict:
    return dict(FAST_RENDER_FLAGS) if profile == "fast" else {}



class Cameras:
    """RGB (and optionally metric depth and per-body instance segmentation) from a model's named
    cameras, with each camera's intrinsics and pose for projecting depth to a point cloud. Images
    come upright (as mujoco.Renderer gives them: OpenGL's rows are bottom-up), drawn as
    mujoco.Renderer draws them, through a GL context shared with the other cameras of models with
    the same assets (`_Context`). The context opens at the first image: an env built only to
    read its specs (a run's check) opens none.

    Under `fast`, a camera mounted on a robot (a wrist camera) does not draw the visual meshes of
    the links it sits on: they are behind it. On robosuite's Panda these are 160k of the scene's
    182k mesh faces, and the wrist image is pixel-identical without them (tests/test_manipulation).
    """

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, names: list[str], size: int,
                 profile: str, depth: bool = False, segmentation: bool = False):
        apply_to_model(model, profile, size if profile == "fast" else None)
        if profile != "fast":   # the offscreen buffer must hold the image
            model.vis.global_.offwidth = max(model.vis.global_.offwidth, size)
            model.vis.global_.offheight = max(model.vis.global_.offheight, size)
        self.model, self.data, self.names = model, data, list(names)
        self.size, self.profile = size, profile
        self.ids = {name: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, name)
                    for name in names}
        missing = [name for name, cam in self.ids.items() if cam < 0]
        if missing:   # mujoco would draw the free camera, and `pose` would read another's
            from tasks import TaskConfigError
            valid = ", ".join(model.camera(i).name for i in range(model.ncam))
            raise TaskConfigError(f"the scene has no camera {', '.join(map(repr, missing))}; "
                                  f"valid: {valid}")
        self.channels = {"rgb", *(["depth"] if depth else []),
                         *(["segmentation"] if segmentation else [])}
        self._context: _Context | None = None
        self._scene: mujoco.MjvScene | None = None
        self._rect = mujoco.MjrRect(0, 0, size, size)
        self._cameras = {name: mujoco.MjvCamera() for name in names}
        for name, camera in self._cameras.items():
            camera.fixedcamid, camera.type = self.ids[name], mujoco.mjtCamera.mjCAMERA_FIXED
        check_gl()
        # Sites are markers, not matter: RGB draws them (Meta-World's goal markers are policy
        # input), depth and segmentation do not (a depth sensor sees none; drawn, robosuite's
        # grip-site cylinder stood in a depth cloud as an obstacle under the hand).
        self._options = {name: mujoco.MjvOption() for name in names}
        self._matter_options = {name: mujoco.MjvOption() for name in names}
        for option in self._matter_options.values():
            option.sitegroup[:] = 0
        if profile == "fast":
            self._hide_own_links(model)
        self.geom_body = np.append(model.geom_bodyid, -1)   # segmentation id -1 (no geom) stays -1

    HIDDEN_GROUP = 5   # a geom group no suite uses; cameras other than the hiding one show it

    def _hide_own_links(self, model) -> None:
        for name, cam in self.ids.items():
            mount = model.cam_bodyid[cam]
            if mount == 0:
                continue   # a camera fixed in the world sees the whole robot
            root = mount
            while model.body_parentid[root] != 0:
                root = model.body_parentid[root]
            behind = [g for g in range(model.ngeom)
                      if model.geom_contype[g] == 0 == model.geom_conaffinity[g]
                      and descends(model, model.geom_bodyid[g], root)
                      and not descends(model, model.geom_bodyid[g], mount)]
            model.geom_group[behind] = self.HIDDEN_GROUP
        for options in (self._options, self._matter_options):
            for name, option in options.items():
                option.geomgroup[self.HIDDEN_GROUP] = int(model.cam_bodyid[self.ids[name]] == 0)

    def _draw(self, name: str, channel: str, colours=None, depth=None):
        """One image of camera `name` into `colours` (uint8, HxWx3) and/or `depth` (float32,
        HxW, window depth), bottom row first. RGB draws as mujoco.Renderer does; depth and
        segmentation draw flat segment colours (its depth and segmentation modes), from which
        one pass gives both."""
        if channel not in self.channels:
            raise ValueError(f"these cameras were built without {channel}")
        if self._context is None:
            self._context = _Context.acquire(self.model, self.size)
            # mujoco.Renderer's scene; the exit hook frees the context while EGL is still loaded,
            # and holds this object alive until close(): renderers freed by the garbage
            # collector have hung a run
            self._scene = mujoco.MjvScene(self.model, maxgeom=10000)
            atexit.register(self.close)
        matter = channel != "rgb"
        mujoco.mjv_updateScene(self.model, self.data,
                               (self._matter_options if matter else self._options)[name], None,
                               self._cameras[name], mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        flags = self._scene.flags
        if self.profile == "fast":
            for flag in FAST_OFF_FLAGS:
                flags[flag] = 0
        flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = matter
        self._context.gl.make_current()
        mujoco.mjr_render(self._rect, self._scene, self._context.mjr)
        mujoco.mjr_readPixels(colours, depth, self._rect, self._context.mjr)

    def rgb(self, name) -> np.ndarray:
        """uint8 (3, size, size)."""
        colours = np.empty((self.size, self.size, 3), np.uint8)
        self._draw(name, "rgb", colours=colours)
        return np.ascontiguousarray(np.flipud(colours).transpose(2, 0, 1))

    def depth(self, name) -> np.ndarray:
        """float32 (1, size, size): distance along the optical axis, in metres."""
        depth = np.empty((self.size, self.size), np.float32)
        self._draw(name, "depth", depth=depth)
        return np.flipud(self._metres(depth))[None].copy()

    def segmentation(self, name) -> np.ndarray:
        """int64 (1, size, size): the id of the body whose geom covers the pixel (-1: none)."""
        colours = np.empty((self.size, self.size, 3), np.uint8)
        self._draw(name, "segmentation", colours=colours)
        return np.flipud(self.geom_body[self._geoms(colours)])[None].astype(np.int64).copy()

    def depth_and_segmentation(self, name, per: str = "body") -> tuple[np.ndarray, np.ndarray]:
        """`depth(name)` and `segmentation(name)` from one pass. `per="geom"` gives geom ids
        instead of body ids (parts of a body: a door's handle)."""
        colours = np.empty((self.size, self.size, 3), np.uint8)
        depth = np.empty((self.size, self.size), np.float32)
        self._draw(name, "depth", colours=colours, depth=depth)
        ids = self._geoms(colours)
        if per == "body":
            ids = self.geom_body[ids]
        return (np.flipud(self._metres(depth))[None].copy(),
                np.flipud(ids)[None].astype(np.int64).copy())

    def _metres(self, depth: np.ndarray) -> np.ndarray:
        """Window depth (reversed z) to metres, as mujoco.Renderer does it."""
        extent = self.model.stat.extent
        near = np.float32(self.model.vis.map.znear * extent)
        far = np.float32(self.model.vis.map.zfar * extent)
        c = np.float32(-0.5) * (-(far + near) / (far - near)) - np.float32(0.5)
        d = np.float32(-0.5) * (-(np.float32(2) * far * near) / (far - near))
        return (d / (depth.astype(np.float64) + c)).astype(np.float32)

    def _geoms(self, colours: np.ndarray) -> np.ndarray:
        """The model geom of each pixel of a segment-colour image (-1: none): colour = the scene
        geom's segment id + 1, and the scene's geoms say which model geom each is."""
        colours = colours.astype(np.int64)
        segment = colours[..., 0] | colours[..., 1] << 8 | colours[..., 2] << 16
        n = self._scene.ngeom
        geom_of_segment = np.full(n + 1, -1, np.int64)
        for index in range(n):
            geom = self._scene.geoms[index]
            if geom.segid >= 0 and geom.objtype == mujoco.mjtObj.mjOBJ_GEOM:
                geom_of_segment[geom.segid + 1] = geom.objid
        return geom_of_segment[np.minimum(segment, n)]

    def intrinsics(self, name) -> np.ndarray:
        """3x3 pinhole matrix K of the square image (MuJoCo's fovy is vertical)."""
        focal = 0.5 * self.size / np.tan(np.deg2rad(self.model.cam_fovy[self.ids[name]]) / 2)
        centre = self.size / 2
        return np.array([[focal, 0, centre], [0, focal, centre], [0, 0, 1]], np.float32)

    def pose(self, name) -> np.ndarray:
        """4x4 world-from-camera transform, OpenCV axes (x right, y down, z forward): a pixel
        (u, v) at depth d is at pose @ [d (u - cx) / f, d (v - cy) / f, d, 1]."""
        cam = self.ids[name]
        pose = np.eye(4, dtype=np.float32)
        # MuJoCo cameras look along -z with y up; OpenCV's look along +z with y down.
        pose[:3, :3] = self.data.cam_xmat[cam].reshape(3, 3) @ np.diag([1.0, -1.0, -1.0])
        pose[:3, 3] = self.data.cam_xpos[cam]
        return pose

    def close(self) -> None:
        if self._context is not None:
            self._context.release()
        self._context = self._scene = None
        atexit.unregister(self.close)   # the exit hook holds this object (and its model) alive


def descends(model, body: int, ancestor: int) -> bool:
    """Whether `body` is `ancestor` or lies below it in the kinematic tree."""
    while body != ancestor and body != 0:
        body = model.body_parentid[body]
    return body == ancestor
