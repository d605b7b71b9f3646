"""The simulator's ray geometry against distances worked out by hand."""
import numpy as np
import pytest

from aabb_body_filter import _core
from aabb_body_filter.demo import raycast
from aabb_body_filter.transforms import homogeneous, rpy_matrix

O = np.zeros(3)


def unit(*v):
    v = np.array(v, dtype=float)
    return (v / np.linalg.norm(v))[None, :]


def test_plane():
    assert raycast.plane(O, unit(0, 0, -1), [0, 0, -2], [0, 0, 1])[0] == pytest.approx(2.0)
    assert raycast.plane(O, unit(1, 0, -1), [0, 0, -2], [0, 0, 1])[0] == pytest.approx(2 * np.sqrt(2))
    assert np.isinf(raycast.plane(O, unit(0, 0, 1), [0, 0, -2], [0, 0, 1])[0])  # behind
    assert np.isinf(raycast.plane(O, unit(1, 0, 0), [0, 0, -2], [0, 0, 1])[0])  # parallel


def test_box_axis_aligned_and_rotated():
    pose = homogeneous(translation=(3, 0, 0))
    assert raycast.box(O, unit(1, 0, 0), pose, [0.5, 0.5, 0.5])[0] == pytest.approx(2.5)
    assert np.isinf(raycast.box(O, unit(0, 1, 0), pose, [0.5, 0.5, 0.5])[0])
    turned = homogeneous(rpy_matrix(0, 0, np.pi / 4), (3, 0, 0))  # a corner faces the origin
    assert raycast.box(O, unit(1, 0, 0), turned, [0.5, 0.5, 0.5])[0] == pytest.approx(3 - 0.5 * np.sqrt(2))
    assert np.isinf(raycast.box(O, unit(1, 0, 0), homogeneous(), [1, 1, 1])[0])  # origin inside


def test_cylinder_side_and_cap():
    upright = homogeneous(translation=(2, 0, 0))
    assert raycast.cylinder(O, unit(1, 0, 0), upright, 0.25, 1.0)[0] == pytest.approx(1.75)
    lying = homogeneous(rpy_matrix(0, np.pi / 2, 0), (2, 0, 0))  # axis along x: the ray meets a cap
    assert raycast.cylinder(O, unit(1, 0, 0), lying, 0.25, 0.5)[0] == pytest.approx(1.5)
    assert np.isinf(raycast.cylinder(O, unit(0, 0, 1), upright, 0.25, 1.0)[0])


def test_sphere():
    assert raycast.sphere(O, unit(0, 1, 0), [0, 4, 0], 1.0)[0] == pytest.approx(3.0)
    grazing = raycast.sphere(O, unit(1, 0.25, 0), [4, 0, 0], 1.0)[0]
    assert np.isfinite(grazing) and grazing > 3.0
    assert np.isinf(raycast.sphere(O, unit(0, -1, 0), [0, 4, 0], 1.0)[0])


def test_many_rays_at_once():
    d = np.array([[1, 0, 0], [0, 1, 0], [-1, 0, 0]], dtype=float)
    t = raycast.box(O, d, homogeneous(translation=(2, 0, 0)), [0.5, 3, 0.5])
    assert t[0] == pytest.approx(1.5) and np.isinf(t[1]) and np.isinf(t[2])


def test_a_real_beam_makes_mixed_pixels_at_an_edge_and_noise_along_it():
    """A robot box (x 1 to 1.2) in front of a wall (x = 3), beams from the origin sweeping across its edge
    at y = 0.1: footprints straddling it give a return between the two surfaces, labelled veil."""
    from aabb_body_filter.demo.lidar_sim import ENVIRONMENT, ROBOT, VEIL, Beam, Solid, cast_beams
    robot = [Solid(_core.PartShape.BOX, homogeneous(translation=(1.1, 0.0, 0.0)), half=np.array([0.1, 0.1, 0.1]))]
    scene = ([(np.array([3.0, 0, 0]), np.array([-1.0, 0, 0]))], [])
    angles = np.linspace(0.0, 0.2, 2001)
    directions = np.column_stack([np.cos(angles), np.sin(angles), np.zeros_like(angles)])
    beam = Beam(divergence=0.01, noise=0.0)
    distance, label = cast_beams(np.zeros(3), directions, robot, scene, 50.0, beam, np.random.default_rng(0))
    edge = np.arctan2(0.1, 1.0)
    # a mixed pixel holds at least 2.6% of each surface's energy (5 cm of the 1.9 m between them):
    # its centre ray lies within 1.94 sigma of the edge, inside the 1/e^2 radius (2 sigma)
    reach = 2 * beam.sigma
    assert np.all(label[angles < edge - reach] == ROBOT) and np.all(label[angles > edge + reach] == ENVIRONMENT)
    veil = label == VEIL
    assert veil.sum() > 10 and np.all(np.abs(angles[veil] - edge) < reach)
    assert np.any(np.abs(angles[veil] - edge) > beam.divergence / 2), "the tails make mixed pixels past the FWHM"
    assert np.all((distance[veil] > 1.05) & (distance[veil] < 2.95)), "a mixed pixel lies on neither surface"
    noisy, _ = cast_beams(np.zeros(3), directions, robot, scene, 50.0, Beam(noise=0.01), np.random.default_rng(1))
    far = angles > 0.15
    assert abs(np.std(noisy[far] * np.cos(angles[far]) - 3.0) - 0.01) < 0.002


def test_footprints_are_cast_where_they_can_touch_an_edge_and_give_what_casting_all_of_them_gives():
    """The simulator casts a beam's footprint only near a robot shape's edge; casting every beam's
    footprint must label every return the same and put it within float noise of the same range."""
    from aabb_body_filter.demo.lidar_sim import Beam, Solid, cast_beams, footprint_returns, footprints
    robot = [Solid(_core.PartShape.BOX, homogeneous(translation=(0.6, 0.1, -0.1)), half=np.array([0.05, 0.08, 0.03])),
             Solid(_core.PartShape.CYLINDER, homogeneous(translation=(0.5, -0.15, -0.2)), radius=0.02, half_length=0.12),
             Solid(_core.PartShape.SPHERE, homogeneous(translation=(0.45, -0.1, -0.32)), radius=0.025)]
    scene = ([(np.array([0, 0, -0.35]), np.array([0.0, 0, 1]))], [])
    az, el = np.meshgrid(np.linspace(-0.6, 0.6, 400), np.linspace(-0.9, 0.1, 300))
    directions = np.column_stack([(np.cos(el) * np.cos(az)).ravel(), (np.cos(el) * np.sin(az)).ravel(),
                                  np.sin(el).ravel()])
    beam = Beam(divergence=0.0035)
    distance, label = cast_beams(np.zeros(3), directions, robot, scene, 50.0, beam, np.random.default_rng(0))
    sub_d, sub_robot, weights = footprints(np.zeros(3), directions, robot, scene, beam)
    all_distance, all_label = footprint_returns(sub_d, sub_robot, weights, beam)
    assert (label == 2).sum() > 50, "the scene has edges with something behind them"
    np.testing.assert_array_equal(label, all_label)
    # straddling the robot and something else: the same mean; wholly on one shape: its centre ray, within
    # the range noise of the mean over its curvature; elsewhere the environment alone: the centre ray
    straddling, wholly = sub_robot.any(axis=1) & ~sub_robot.all(axis=1), sub_robot.all(axis=1)
    assert straddling.sum() > 200 and wholly.sum() > 1000
    np.testing.assert_allclose(distance[straddling], all_distance[straddling], atol=1e-4)
    np.testing.assert_allclose(distance[wholly], all_distance[wholly], atol=0.01)
