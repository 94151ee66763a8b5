"""tasks.psl.perception: projection, cloud clean-up, masks, the principal-axis angle (synthetic, no
simulator), and the red cube's estimated position on robosuite/lift against the simulator's."""
import numpy as np
import pytest

from tasks.psl.perception import (
    PIXEL_CENTRE,
    ScenePerception,
    SimulatorSegmenter,
    View,
    clean_mask,
    crop,
    principal_axis_angle,
    project,
    remove_outliers,
    voxel_downsample,
)

# Each test in a fork of its own: the scenes and renderers a test builds are not freed by
# Python's collector and would pile up in the test process (~0.3 GB per scene).
pytestmark = pytest.mark.forked
SIZE, FOCAL = 64, 80.0
K = np.array([[FOCAL, 0, SIZE / 2], [0, FOCAL, SIZE / 2], [0, 0, 1]])


def look_at(eye, target) -> np.ndarray:
    """World-from-camera pose, OpenCV axes (z toward the target)."""
    z = np.subtract(target, eye) / np.linalg.norm(np.subtract(target, eye))
    helper = np.array([0.0, 0.0, 1.0]) if abs(z[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(z, helper)
    x /= np.linalg.norm(x)
    pose = np.eye(4)
    pose[:3, :3] = np.stack([x, np.cross(z, x), z], axis=1)
    pose[:3, 3] = eye
    return pose


def rays(pose) -> np.ndarray:
    """(H, W, 3) world directions of the pixel centres, scaled so their camera z is 1."""
    v, u = np.mgrid[0:SIZE, 0:SIZE] + PIXEL_CENTRE
    camera = np.stack([(u - K[0, 2]) / FOCAL, (v - K[1, 2]) / FOCAL, np.ones_like(u)], axis=-1)
    return camera @ pose[:3, :3].T


def box_view(pose, low, high, far=50.0, body=1) -> View:
    """A ray-cast depth image of an axis-aligned box (background at `far`, segmentation -1)."""
    d = rays(pose)
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (np.asarray(low) - pose[:3, 3]) / d, (np.asarray(high) - pose[:3, 3]) / d
    near, exit_ = np.minimum(t1, t2).max(axis=-1), np.maximum(t1, t2).min(axis=-1)
    hit = (near <= exit_) & (near > 0)
    depth = np.where(hit, near, far).astype(np.float32)
    return View(depth=depth, K=K, pose=pose, segmentation=np.where(hit, body, -1), name="box")


def test_project_a_tilted_plane_lands_on_it_at_the_pixel_centres():
    pose = look_at([0.3, -0.8, 0.9], [0.0, 0.0, 0.0])
    normal, offset = np.array([0.1, 0.2, 1.0]) / np.linalg.norm([0.1, 0.2, 1.0]), 0.05
    d = rays(pose)
    depth = (offset - normal @ pose[:3, 3]) / (d @ normal)   # camera z of each ray's hit
    mask = np.zeros((SIZE, SIZE), bool)
    mask[10:50, 5:40] = True
    points = project(depth, K, pose, mask)
    assert points.shape == (mask.sum(), 3)
    assert np.abs(points @ normal - offset).max() < 1e-6
    camera = (points - pose[:3, 3]) @ pose[:3, :3]            # back to camera frame, then pixels
    pixels = camera @ K.T / camera[:, 2:]
    v, u = np.nonzero(mask)
    assert np.allclose(pixels[:, 0], u + 0.5) and np.allclose(pixels[:, 1], v + 0.5)


def test_project_drops_invalid_and_far_depths():
    depth = np.ones((4, 4))
    depth[0, 0], depth[0, 1], depth[0, 2], depth[0, 3] = np.nan, 0.0, -1.0, 50.0
    assert len(project(depth, K, np.eye(4))) == 12
    assert len(project(depth, K, np.eye(4), max_depth=100.0)) == 13


def test_six_views_of_a_box_give_its_surface_and_centroid():
    low, high = np.array([0.1, -0.05, 0.8]), np.array([0.18, 0.07, 0.84])
    centre = (low + high) / 2
    eyes = [centre + 0.6 * np.array(e) for e in np.vstack([np.eye(3), -np.eye(3)])]
    views = [box_view(look_at(eye, centre), low, high) for eye in eyes]
    raw = np.concatenate([project(v.depth, v.K, v.pose) for v in views])
    assert np.all((raw >= low - 1e-5) & (raw <= high + 1e-5))   # far background dropped
    on_face = np.minimum(np.abs(raw - low), np.abs(raw - high)).min(axis=1)
    assert on_face.max() < 1e-5                                 # float32 depth at 0.6 m
    perception = ScenePerception(SimulatorSegmenter(["world", "box"], {"box": ["box"]}),
                                 [-1, -1, 0], [1, 1, 2])
    points = perception.object_points(views, "box")
    assert 0 < len(points) < len(raw)
    assert np.linalg.norm(perception.object_position(views, "box") - centre) < 2e-3
    elsewhere = box_view(look_at(eyes[0], centre), low - 5, high - 5)
    assert perception.object_position([elsewhere], "box") is None


def test_crop_keeps_the_box_inclusive():
    points = np.array([[0, 0, 0], [1, 1, 1], [0.5, 0.5, 0.5], [1.01, 0.5, 0.5], [0.5, -0.01, 0.5]])
    assert np.array_equal(crop(points, [0, 0, 0], [1, 1, 1]), points[:3])


def test_voxel_downsample_keeps_one_centroid_per_voxel_in_a_fixed_order():
    rng = np.random.default_rng(0)
    corners = np.array([[0, 0, 0], [1, 0, 0], [0, 2, 1], [3, 3, 3]]) * 0.01
    groups = [corner + rng.uniform(0.0005, 0.0095, (n, 3))
              for corner, n in zip(corners, (1, 5, 9, 30))]
    points = np.concatenate(groups)
    out = voxel_downsample(points, 0.01)
    assert len(out) == 4
    order = sorted(range(4), key=lambda i: tuple(corners[i]))  # lexicographic voxel order
    assert np.allclose(out, [groups[i].mean(axis=0) for i in order], rtol=0, atol=1e-15)
    assert np.allclose(out, voxel_downsample(rng.permutation(points), 0.01), rtol=0, atol=1e-15)
    assert voxel_downsample(np.zeros((0, 3))).shape == (0, 3)


def test_remove_outliers_drops_far_points_and_keeps_the_cube():
    rng = np.random.default_rng(1)
    cube = rng.uniform(-0.05, 0.05, (2000, 3))
    directions = rng.normal(size=(20, 3))
    outliers = 0.5 * directions / np.linalg.norm(directions, axis=1, keepdims=True)
    kept = remove_outliers(np.concatenate([cube, outliers]), neighbours=20, std_ratio=2.0)
    kept_outliers = np.linalg.norm(kept, axis=1) > 0.2
    assert not kept_outliers.any()
    assert len(kept) >= 0.95 * len(cube)
    small = rng.normal(size=(20, 3))
    assert remove_outliers(small, neighbours=20) is small


def test_clean_mask_fills_holes_and_keeps_the_largest_blob():
    mask = np.zeros((20, 20), bool)
    mask[2:12, 2:12] = True
    mask[5:8, 5:8] = False          # a hole
    mask[15:18, 15:18] = True       # a smaller blob
    cleaned = clean_mask(mask)
    expected = np.zeros_like(mask)
    expected[2:12, 2:12] = True
    assert np.array_equal(cleaned, expected)
    assert not clean_mask(np.zeros((5, 5), bool)).any()


def test_simulator_segmenter_maps_body_ids_and_descendants():
    names = ["world", "table", "robot0_base", "robot0_link1", "gripper0_hand", "cube_main"]
    parents = [0, 0, 0, 2, 3, 0]
    segmenter = SimulatorSegmenter(names, {"red cube": ["cube_main"], "table": ["table"]},
                                   robot_bodies=["robot0_base"], parents=parents)
    segmentation = np.array([[-1, 0, 1], [2, 3, 4], [5, 5, 1]])
    view = View(depth=np.ones((3, 3)), K=K, pose=np.eye(4), segmentation=segmentation)
    masks = segmenter.masks(view, ["red cube", "table"])
    assert np.array_equal(masks["red cube"], segmentation == 5)
    assert np.array_equal(masks["table"], segmentation == 1)
    assert np.array_equal(segmenter.robot_mask(view), np.isin(segmentation, [2, 3, 4]))
    with pytest.raises(KeyError, match="red cube"):
        segmenter.masks(view, ["blue cube"])
    with pytest.raises(KeyError, match="unknown bodies"):
        SimulatorSegmenter(names, {"nut": ["nut_main"]})
    with pytest.raises(ValueError, match="segmentation"):
        segmenter.masks(View(depth=np.ones((3, 3)), K=K, pose=np.eye(4)), ["table"])


@pytest.mark.parametrize("angle", [-1.2, -0.5, 0.0, 0.3, 1.0, 1.5, 2.0])
def test_principal_axis_angle_of_a_rotated_rod(angle):
    rng = np.random.default_rng(2)
    rod = np.column_stack([rng.normal(0, 0.003, 500), rng.normal(0, 0.003, 500),
                           rng.uniform(-0.05, 0.05, 500)])
    c, s = np.cos(angle), np.sin(angle)
    about_y = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    tilt = np.array([[1, 0, 0], [0, np.cos(0.3), -np.sin(0.3)], [0, np.sin(0.3), np.cos(0.3)]])
    expected = (angle + np.pi / 2) % np.pi - np.pi / 2          # a line: angles mod pi
    moved = rod @ about_y.T + [0.4, 0.1, 1.0]
    assert principal_axis_angle(moved, axis=[0, 1, 0]) == pytest.approx(expected, abs=0.02)
    # tilted out of the plane (toward the axis), its projection still makes the same angle
    tilted = rod @ tilt.T @ about_y.T
    assert principal_axis_angle(tilted, axis=[0, 1, 0]) == pytest.approx(expected, abs=0.02)
    with pytest.raises(ValueError, match="parallel"):
        principal_axis_angle(rod, axis=[0, 0, 1])


# ------------------------------------------------------------------------------ in the simulator
@pytest.mark.extended
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_red_cube_position_from_two_calibrated_views(seed):
    import tasks
    from tests.conftest import compose_cfg
    env = tasks.make(compose_cfg("task=robosuite/lift", "task.obs=fixed", "task.depth=true",
                                 "task.segmentation=true", "task.image_size=128").task, seed=seed)
    td = env.reset()
    views = [View.from_observation(td, camera) for camera in env.cfg["fixed_cameras"]]
    robot = [n for n in env.body_names if n.startswith(("robot0_", "gripper0_"))]
    segmenter = SimulatorSegmenter(env.body_names, {"red cube": ["cube_main"]}, robot_bodies=robot,
                                   parents=env.scene.model.body_parentid)
    perception = ScenePerception(segmenter, [-0.5, -0.5, 0.79], [0.5, 0.5, 1.6])
    truth = env.scene.data.xpos[env.body_names.index("cube_main")]
    estimate = perception.object_position(views, "red cube")
    error = estimate - truth
    print(f"seed {seed}: cube at {np.round(truth, 4)}, error {np.linalg.norm(error) * 100:.2f} cm "
          f"(x, y, z: {np.round(error * 100, 2)} cm), "
          f"{len(perception.object_points(views, 'red cube'))} points")
    assert np.linalg.norm(error) < 0.015

    scene = perception.scene_points(views)
    without_cube = perception.scene_points(views, exclude=("red cube",))
    cube = env.scene.model.body_geomadr[env.body_names.index("cube_main")]
    half, rotation = env.scene.model.geom_size[cube], env.scene.data.geom_xmat[cube].reshape(3, 3)

    def on_cube(points):   # within 5 mm of the cube's box, above the table top (z = 0.8)
        local = (points - env.scene.data.geom_xpos[cube]) @ rotation
        return (np.all(np.abs(local) <= half + 0.005, axis=1) & (points[:, 2] > 0.805)).sum()
    assert on_cube(scene) > 50 and on_cube(without_cube) == 0
    fingers = [env.scene.data.xpos[env.body_names.index(n)] for n in robot if "finger" in n]
    assert min(np.linalg.norm(scene - f, axis=1).min() for f in fingers) > 0.02   # the robot is out


def test_cameras_open_a_context_at_their_first_image_share_it_and_draw_as_mujocos_renderer():
    """A camera set opens no GL context until its first image (an env built to read its specs
    renders nothing); sets over models with the same assets (a run's training and evaluation
    envs) share one, which the last to close frees; and the images are mujoco.Renderer's to the
    bit: RGB, and depth in metres."""
    import mujoco

    from tasks import TaskConfigError
    from tasks.render import FAST_OFF_FLAGS, Cameras, _Context
    xml = """<mujoco><asset><texture name='grid' type='2d' builtin='checker' width='64'
        height='64' rgb1='.1 .2 .3' rgb2='.8 .6 .4'/><material name='grid' texture='grid'
        texrepeat='4 4'/></asset><worldbody><light pos='0 0 2'/><camera name='c' pos='0 0 1'/>
        <geom type='plane' size='1 1 .1' material='grid'/><geom size='.1' pos='.05 0 .2'/>
        <site name='marker' pos='-.2 0 .1' size='.05'/></worldbody></mujoco>"""
    models = [mujoco.MjModel.from_xml_string(xml) for _ in range(2)]
    models[1].site_pos[0] = (0.2, 0.1, 0.1)   # not an asset: drawn from each model's own scene
    datas = [mujoco.MjData(m) for m in models]
    for m, d in zip(models, datas):
        mujoco.mj_forward(m, d)
    before = len(_Context.open)
    first, second = (Cameras(m, d, ["c"], 32, "fast", depth=True) for m, d in zip(models, datas))
    assert first._context is None and len(_Context.open) == before
    depth, segmentation = first.depth_and_segmentation("c")
    assert len(_Context.open) == before + 1
    assert second.rgb("c").shape == (3, 32, 32) and second._context is first._context
    assert abs(depth[0, 16, 16] - 0.7) < 0.01    # the sphere's top, 0.7 m below the camera
    assert segmentation[0, 16, 16] == 0 and segmentation[0, 0, 0] == 0   # sphere and plane: world
    for cameras, m, d in ((first, models[0], datas[0]), (second, models[1], datas[1])):
        with mujoco.Renderer(m, 32, 32) as renderer:
            renderer.update_scene(d, camera="c", scene_option=cameras._options["c"])
            for flag in FAST_OFF_FLAGS:
                renderer.scene.flags[flag] = 0
            assert np.array_equal(cameras.rgb("c"), renderer.render().transpose(2, 0, 1))
            renderer.update_scene(d, camera="c", scene_option=cameras._matter_options["c"])
            renderer.enable_depth_rendering()
            assert np.array_equal(cameras.depth("c")[0], renderer.render())
    assert not np.array_equal(first.rgb("c"), second.rgb("c"))   # each its own marker
    with pytest.raises(ValueError, match="without segmentation"):
        first.segmentation("c")
    first.close()
    assert len(_Context.open) == before + 1 and second.rgb("c").any()
    second.close()
    assert len(_Context.open) == before
    # A name the scene lacks is refused: mujoco would draw its free camera, and `pose` would read
    # another camera's extrinsics.
    with pytest.raises(TaskConfigError, match="no camera 'side'; valid: c$"):
        Cameras(models[0], datas[0], ["c", "side"], 32, "fast")
