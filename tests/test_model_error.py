"""Each body model on a simulated hexapod that is not its URDF (surfaces 3 mm off, cylinders as prisms,
joints 0.4 degrees off): what ~ray_padding removes that the model alone leaves, and what each model
keeps of the scene. Truth from the simulator, which casts against the robot it renders."""
import numpy as np
import pytest
import yaml

from aabb_body_filter.demo.gait import joint_positions
from aabb_body_filter.demo.lidar_sim import Beam
from aabb_body_filter.demo.sim_robot import REAL_ROBOT, ModelError
from body_scene import Scene

EXACT = ModelError()


def demo_config(name):
    with open("config/%s.yaml" % name) as f:
        return yaml.safe_load(f)


@pytest.fixture(scope="module")
def scenes():
    urdf = open("urdf/hexapod.urdf").read()
    room = demo_config("demo_scene")["scene"]
    return [Scene(urdf, "lidar_link", joint_positions(t), room, seed=seed) for t, seed in ((0.3, 3), (0.9, 9))]


def total(scenes, boxes, **params):
    """The scores of every scene, counts summed and percentages averaged."""
    out = {}
    for scene in scenes:
        for key, value in scene.score(scene.removed(dict(demo_config("hexapod"), boxes=boxes), **params)).items():
            out[key] = out.get(key, 0) + (value / len(scenes) if "%" in key else value)
    return out


def test_the_simulated_robot_stands_off_its_model_by_millimetres():
    urdf = open("urdf/hexapod.urdf").read()
    room = demo_config("demo_scene")["scene"]
    ideal = Beam(divergence=0.0, noise=0.0)
    exact = Scene(urdf, "lidar_link", joint_positions(0.3), room, error=EXACT, beam=ideal)
    real = Scene(urdf, "lidar_link", joint_positions(0.3), room, error=REAL_ROBOT, beam=ideal)
    both = (exact.labels == 1) & (real.labels == 1)
    gap = np.abs(np.linalg.norm(exact.xyz[both], axis=1) - np.linalg.norm(real.xyz[both], axis=1))
    assert both.sum() > 1000
    assert 0.0005 < np.median(gap) < 0.01, "a few millimetres off along the rays"
    assert (exact.labels != real.labels).sum() > 50, "rays that hit one robot and miss the other"


@pytest.mark.parametrize("boxes", ["shapes", "links"])
def test_ray_padding_removes_what_the_model_error_leaves_and_keeps_the_scene(scenes, boxes):
    plain = total(scenes, boxes)
    padded = total(scenes, boxes, ray_padding=0.01)
    assert plain["robot left"] > 20, "the model alone leaves noisy returns of the real robot"
    assert padded["robot left"] <= 0.1 * plain["robot left"]
    assert padded["veil left (%)"] < 0.4 * plain["veil left (%)"]
    # the returns behind the padding band stay unless they lie in front of the scene beside them
    assert padded["environment removed (%)"] <= plain["environment removed (%)"] + 0.15


def test_the_robots_aabb_hides_nothing_behind_it(scenes):
    with_ray = total(scenes, "robot")
    containment = total(scenes, "robot", shadow_test=False)
    assert with_ray["robot left"] == 0
    assert with_ray["environment removed (%)"] <= containment["environment removed (%)"] + 0.1
