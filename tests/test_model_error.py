"""Each body model on a simulated hexapod that is not its URDF (surfaces 3 mm off, cylinders as prisms,
joints 0.4 degrees off): what ~ray_padding removes that the model alone leaves, and what each model
keeps of the scene. Truth from the simulator, which casts against the robot it renders."""
import numpy as np
import pytest
import yaml

from aabb_body_filter.demo.gait import joint_positions
from aabb_body_filter.demo.lidar_sim import VEIL, Beam
from aabb_body_filter.demo.sim_robot import REAL_ROBOT, ModelError
from body_scene import Scene, package_text

EXACT = ModelError()


def demo_config(name):
    return yaml.safe_load(package_text("config/%s.yaml" % name))


@pytest.fixture(scope="module")
def scenes():
    urdf = package_text("urdf/hexapod.urdf")
    room = demo_config("demo_scene")["scene"]
    # at 2.1 s (seed 7) the rendered head stands 3 mm outside its box, 8 cm below the lidar
    return [Scene(urdf, "lidar_link", joint_positions(t), room, seed=seed) for t, seed in ((0.3, 3), (0.9, 9), (2.1, 7))]


def removed_in(scenes, boxes, **params):
    """What the filter removes from each scene, with the demo's publisher settings and `boxes`."""
    return [scene.removed(dict(demo_config("hexapod"), boxes=boxes), **params) for scene in scenes]


def total(scenes, boxes, removed=None, **params):
    """The scores of every scene (of `removed`, removed_in's, when given), counts summed and
    percentages averaged."""
    out = {}
    for scene, gone in zip(scenes, removed or removed_in(scenes, boxes, **params)):
        for key, value in scene.score(gone).items():
            out[key] = out.get(key, 0) + (value / len(scenes) if "%" in key else value)
    return out


def test_the_simulated_robot_stands_off_its_model_by_millimetres():
    urdf = package_text("urdf/hexapod.urdf")
    room = demo_config("demo_scene")["scene"]
    ideal = Beam(divergence=0.0, noise=0.0)
    exact = Scene(urdf, "lidar_link", joint_positions(0.3), room, error=EXACT, beam=ideal)
    real = Scene(urdf, "lidar_link", joint_positions(0.3), room, error=REAL_ROBOT, beam=ideal)
    both = (exact.labels == 1) & (real.labels == 1)
    gap = np.abs(np.linalg.norm(exact.xyz[both], axis=1) - np.linalg.norm(real.xyz[both], axis=1))
    assert both.sum() > 1000
    assert 0.0005 < np.median(gap) < 0.01, "a few millimetres off along the rays"
    assert (exact.labels != real.labels).sum() > 50, "rays that hit one robot and miss the other"


@pytest.mark.parametrize("boxes, environment_removed", [("shapes", 0.1), ("links", 0.15)])
def test_the_defaults_remove_the_real_robot_and_its_veil_and_keep_the_scene(scenes, boxes, environment_removed):
    filtered = total(scenes, boxes)
    assert filtered["robot left"] == 0
    assert filtered["veil left (%)"] <= 4.0
    assert filtered["environment removed (%)"] <= environment_removed
    # without ~ray_padding the model alone leaves the real robot's noisy returns and its veil
    unpadded = total(scenes, boxes, ray_padding=0.0)
    assert unpadded["robot left"] > 20
    assert unpadded["veil left (%)"] > 4 * filtered["veil left (%)"]


@pytest.fixture(scope="module")
def head_scenes():
    """The head under the lidar, its top 2.5 cm below it, the rendered head a few millimetres off its box:
    tilted down 17 degrees (3.0 s), and level (0.15 s)."""
    urdf = package_text("urdf/hexapod.urdf")
    room = demo_config("demo_scene")["scene"]
    return [Scene(urdf, "lidar_link", joint_positions(t), room, seed=seed) for t, seed in ((3.0, 28), (0.15, 21))]


@pytest.mark.parametrize("boxes, environment_removed", [("shapes", 0.15), ("links", 0.2)])
def test_the_head_just_under_the_lidar_leaves_neither_its_returns_nor_its_veil(head_scenes, boxes,
                                                                               environment_removed):
    """A few millimetres of model error, 2.5 cm from the lidar, is more than 3 degrees: the padding's
    bound in angle there must be wider (with 3 degrees 22 of the head's returns and 15% of the veil stay)."""
    filtered = total(head_scenes, boxes)
    assert filtered["robot"] > 10000 and filtered["veil"] > 500
    assert filtered["robot left"] == 0
    assert filtered["veil left (%)"] <= 4.0
    assert filtered["environment removed (%)"] <= environment_removed


@pytest.fixture(scope="module")
def grazing_scenes():
    """The lowest beams graze the trunk's top and pass the head's rim onto the trunk: returns on the
    trunk far behind where they enter its padding, and mixed pixels of the head and the trunk."""
    urdf = package_text("urdf/hexapod.urdf")
    room = demo_config("demo_scene")["scene"]
    return [Scene(urdf, "lidar_link", joint_positions(t), room, seed=seed)
            for t, seed in ((1.5, 4), (0.187, 101), (5.804, 142), (19.504, 242))]


@pytest.mark.parametrize("boxes, environment_removed", [("shapes", 0.15), ("links", 0.15)])
def test_the_robots_grazing_returns_and_its_parts_mixed_pixels_are_the_robots(grazing_scenes, boxes,
                                                                             environment_removed):
    """Noise about a surface seen at a grazing angle is measured from where the ray meets the model, not
    its padding; a return in one part's band and in front of a link's box is their mixed pixel (before
    either rule, 2 of the shapes' returns and 6 of the link boxes' stayed)."""
    filtered = total(grazing_scenes, boxes)
    assert filtered["robot"] > 10000
    assert filtered["robot left"] == 0
    assert filtered["environment removed (%)"] <= environment_removed


@pytest.fixture(scope="module")
def head_corner_scenes():
    """The cloud's lowest rows pass over the corners of the head 7-8 cm from the lidar, where the
    rendered head stands up to 3 mm inside its box: the ground 0.5-1.5 m past them."""
    urdf = package_text("urdf/hexapod.urdf")
    room = demo_config("demo_scene")["scene"]
    return [Scene(urdf, "lidar_link", joint_positions(0.1 * k + 0.037), room, seed=100 + k) for k in (3, 8, 17, 37)]


@pytest.mark.parametrize("boxes, environment_removed", [("shapes", 0.1), ("links", 0.1)])
def test_the_ground_past_the_heads_corners_is_not_its_shadow(head_corner_scenes, boxes, environment_removed):
    """A part's inner is its model shrunk by the whole padding, near the lidar too (shrunk only by
    the angle's bound there, 1.7 mm, the head's inner shadowed that ground: 0.17-0.45% of each scene
    removed)."""
    filtered = total(head_corner_scenes, boxes)
    assert filtered["robot"] > 5000
    assert filtered["robot left"] == 0
    assert filtered["veil left (%)"] <= 4.0
    assert filtered["environment removed (%)"] <= environment_removed


@pytest.fixture(scope="module")
def lowest_row_scenes():
    """The cloud's lowest row grazes the top of the trunk the lidar stands on, 5-8 cm from it: beside
    the trunk a row of mixed pixels of the trunk and the room, with no row below them to show the
    trunk nearer."""
    urdf = package_text("urdf/hexapod.urdf")
    room = demo_config("demo_scene")["scene"]
    return [Scene(urdf, "lidar_link", joint_positions(0.1 * k + 0.037), room, seed=100 + k) for k in (75, 178, 149, 166)]


@pytest.mark.parametrize("boxes, environment_removed", [("shapes", 0.15), ("links", 0.2)])
def test_the_mixed_pixels_in_the_lowest_row_beside_the_trunk_are_the_robots(lowest_row_scenes, boxes,
                                                                          environment_removed):
    """Past the grid's edge the part whose band the ray is in stands for the nearer return (before
    this, 83% of the lowest row's veil stayed, 21% of all the veil)."""
    removed = removed_in(lowest_row_scenes, boxes)
    veil = left = 0
    for scene, gone in zip(lowest_row_scenes, removed):
        lowest = (scene.labels[-1] == VEIL) & np.isfinite(scene.xyz[-1, :, 0])
        veil += lowest.sum()
        left += (lowest & ~gone[-1]).sum()
    assert veil > 200
    assert left <= 0.1 * veil
    filtered = total(lowest_row_scenes, boxes, removed)
    assert filtered["robot left"] == 0
    assert filtered["veil left (%)"] <= 4.0
    assert filtered["environment removed (%)"] <= environment_removed


def test_the_robots_aabb_hides_nothing_behind_it(scenes):
    with_ray = total(scenes, "robot")
    containment = total(scenes, "robot", shadow_test=False)
    assert with_ray["robot left"] == 0
    assert with_ray["environment removed (%)"] <= containment["environment removed (%)"] + 0.1


@pytest.fixture(scope="module")
def far_face_scenes():
    """Legs whose tips make the robot's AABB's faces: their range noise lies up to 2 cm past them."""
    urdf = package_text("urdf/hexapod.urdf")
    room = demo_config("demo_scene")["scene"]
    return [Scene(urdf, "lidar_link", joint_positions(t), room, seed=seed)
            for t, seed in ((2.79, 120), (6.626, 148), (35.396, 358), (39.095, 385))]


def test_the_robots_noise_just_past_its_aabbs_faces_is_the_robots(far_face_scenes):
    """Within ~range_tolerance past where its ray leaves the AABB, off any surface that goes on out of it."""
    with_ray = total(far_face_scenes, "robot")
    containment = total(far_face_scenes, "robot", shadow_test=False)
    assert containment["robot left"] >= 5
    assert with_ray["robot left"] == 0
    assert with_ray["environment removed (%)"] <= containment["environment removed (%)"] + 0.05
    assert with_ray["veil left (%)"] < containment["veil left (%)"]


@pytest.fixture(scope="module")
def walking_scenes():
    """Six 1024x64 clouds of the hexapod walking in the demo's room."""
    urdf = package_text("urdf/hexapod.urdf")
    room = demo_config("demo_scene")["scene"]
    return [Scene(urdf, "lidar_link", joint_positions(0.05 + 0.137 * k), room, seed=100 + k, width=1024, height=64)
            for k in range(6)]


def test_the_ramps_of_mixed_pixels_beside_the_robots_aabb_are_the_robots(walking_scenes):
    """The beam's tails reach past every band: along a row, the returns rising from the body's to a
    scene farther than them are its mixed pixels. With one AABB, where the ray test has no band past
    the box's faces, most of the veil is such ramps."""
    with_ray = total(walking_scenes, "robot")
    containment = total(walking_scenes, "robot", shadow_test=False)
    assert containment["veil left (%)"] > 50
    assert with_ray["veil left (%)"] <= 0.5 * containment["veil left (%)"]
    assert with_ray["environment removed (%)"] <= containment["environment removed (%)"] + 0.1
    assert with_ray["robot left"] <= containment["robot left"]


QUADRUPED_STANDING = {leg + joint: angle for leg in ("fl", "fr", "rl", "rr")
                      for joint, angle in (("_thigh_joint", 0.6), ("_calf_joint", -1.2))}
OPEN_GROUND = [{"type": "plane", "point": [0, 0, -0.385], "normal": [0, 0, 1]}] + [
    {"type": "box", "centre": centre, "size": size, "yaw": 0.0}
    for centre, size in (([5.0, 0, 1.0], [0.2, 10.0, 3.0]), ([-5.0, 0, 1.0], [0.2, 10.0, 3.0]),
                         ([0, 5.0, 1.0], [10.0, 0.2, 3.0]), ([0, -5.0, 1.0], [10.0, 0.2, 3.0]))]
# another engine's robot: its hips stand up to 6 mm off the URDF's cylinders
OTHER_ENGINE = ModelError(surface=0.006, cylinder_sides=10, joint_offset=0.007)


def test_a_quadruped_with_its_lidar_2_cm_from_its_padded_trunk_keeps_its_scene():
    """The lidar on the front of the trunk, 2 cm from its padded face, the front hips 9 cm away: the
    padding bounded in angle near the sensor, the scene around it stays."""
    urdf = package_text("tests/urdf/quadruped.urdf")
    quadruped = [Scene(urdf, "lidar_link", QUADRUPED_STANDING, OPEN_GROUND, error=OTHER_ENGINE, seed=seed)
                 for seed in (2, 5)]
    filtered = total(quadruped, "shapes")
    assert filtered["robot"] > 20000
    assert filtered["robot left"] == 0
    assert filtered["environment removed (%)"] <= 1.0
    assert total(quadruped, "shapes", ray_padding=0.0)["robot left"] > 0


def test_a_laser_scan_through_the_legs_is_filtered_as_the_cloud_is():
    """A LaserScan whose plane looks down through the hexapod's legs (its sensor frame pitched by 0.5 rad)."""
    urdf = package_text("urdf/hexapod.urdf")
    room = demo_config("demo_scene")["scene"]
    scan = Scene(urdf, "lidar_link", joint_positions(0.3), room, seed=3, height=1, vertical_fov=0.0, width=2048,
                 pitch=0.5)
    params = dict(demo_config("hexapod"), boxes="shapes")
    filtered = scan.score(scan.removed_beams(params))
    assert filtered["robot"] > 300 and filtered["veil"] > 10
    assert filtered["robot left"] == 0
    assert filtered["veil left (%)"] <= 10.0
    assert filtered["environment removed (%)"] <= 0.5
    unpadded = scan.score(scan.removed_beams(params, ray_padding=0.0))
    assert unpadded["robot left"] > 50 and unpadded["veil left (%)"] > 50
