"""Shapes attached at runtime (aabb_publisher's attached_shapes) join the model as its own shapes do."""
import numpy as np
import pytest

from aabb_body_filter import _core
from aabb_body_filter.aabb_geometry import ShapeSet
from aabb_body_filter.attached_shapes import Attached, AttachError, attached_extents

LINKS = {"base_link", "hand"}
NO_TURN = (0.0, 0.0, 0.0, 1.0)


def test_a_box_on_a_link_is_bounded_where_the_link_holds_it():
    box = Attached("hand", 1, [0.2, 0.1, 0.1], (0.0, 0.0, 0.3), NO_TURN, padding=0.01)
    (extent,) = attached_extents([box], LINKS)
    assert extent.kind == _core.PartShape.BOX and extent.link == "hand"
    lo, hi = ShapeSet([extent]).bounds([np.eye(4)])
    np.testing.assert_allclose(lo, [-0.11, -0.06, 0.24])
    np.testing.assert_allclose(hi, [0.11, 0.06, 0.36])


def test_spheres_cylinders_and_hulls():
    quarter = (0.0, np.sin(np.pi / 4), 0.0, np.cos(np.pi / 4))  # the cylinder's axis along x
    cube = np.array([[x, y, z] for x in (0, 0.1) for y in (0, 0.1) for z in (0, 0.1)])
    shapes = [Attached("hand", 2, [0.05], (1.0, 0.0, 0.0), NO_TURN),
              Attached("hand", 3, [0.4, 0.02], (0.0, 0.0, 0.0), quarter),
              Attached("base_link", 0, [], (0.0, 0.0, 0.0), NO_TURN, vertices=cube)]
    sphere, cylinder, hull = attached_extents(shapes, LINKS, max_hull_planes=64)
    assert (sphere.kind, sphere.ball) == (_core.PartShape.SPHERE, 0.05)
    lo, hi = ShapeSet([cylinder]).bounds([np.eye(4)])
    np.testing.assert_allclose(hi, [0.2, 0.02, 0.02], atol=1e-12)
    assert hull.kind == _core.PartShape.HULL and len(hull.hull) == 6
    np.testing.assert_allclose(ShapeSet([hull]).bounds([np.eye(4)])[1], [0.1, 0.1, 0.1])


@pytest.mark.parametrize("shape, why", [
    (Attached("gripper", 1, [0.1, 0.1, 0.1], (0, 0, 0), NO_TURN), "no link 'gripper' in the robot model"),
    (Attached("hand", 1, [0.1, 0.1], (0, 0, 0), NO_TURN), "dimensions [0.1, 0.1] are not 3 finite numbers"),
    (Attached("hand", 4, [0.1, 0.1], (0, 0, 0), NO_TURN), "type 4 is not a box (1), sphere (2), cylinder (3)"),
    (Attached("hand", 2, [0.1], (0, 0, 0), (0, 0, 0, 0)), "is not a unit quaternion"),
    (Attached("hand", 2, [0.1], (0, np.nan, 0), NO_TURN), "its pose is not finite"),
    (Attached("hand", 0, [], (0, 0, 0), NO_TURN), "a hull (type 0) needs finite vertices"),
    (Attached("hand", 2, [0.1], (0, 0, 0), NO_TURN, padding=-1.0), "padding -1.0 is not a finite number >= 0"),
])
def test_a_shape_that_cannot_be_used_is_refused_with_the_reason(shape, why):
    with pytest.raises(AttachError) as error:
        attached_extents([Attached("hand", 2, [0.1], (0, 0, 0), NO_TURN), shape], LINKS)
    assert why in str(error.value) and "attached shape 1" in str(error.value)


def test_a_model_with_attached_shapes_counts_their_links_and_leaves_itself_unchanged():
    from aabb_body_filter.robot_boxes import BodyModel
    urdf = """<robot name="r"><link name="base_link"><collision><geometry><box size="0.2 0.2 0.2"/></geometry>
      </collision></link><link name="hand"/><joint name="j" type="fixed"><parent link="base_link"/>
      <child link="hand"/></joint></robot>"""
    model = BodyModel(_core.PublisherConfig.from_params({}), urdf, lambda package: package)
    held = model.with_attached(attached_extents([Attached("hand", 2, [0.05], (0, 0, 0.5), NO_TURN)],
                                                model.known_links))
    assert (model.frames, held.frames) == (["base_link"], ["base_link", "hand"])
    assert len(held.shapes) == 2 and len(model.shapes) == 1
    assert len(held.with_attached([]).shapes) == 1  # detached


def test_extra_shapes_are_fixed_parts_the_urdf_lacks():
    from aabb_body_filter.attached_shapes import extra_shapes_of
    (housing, loom) = extra_shapes_of([
        {"link": "base_link", "type": "cylinder", "dimensions": [0.1, 0.05], "xyz": [0, 0, 0.3]},
        {"link": "hand", "type": "box", "dimensions": [0.1, 0.2, 0.3], "rpy": [0, 0, np.pi / 2], "padding": 0.01}])
    assert (housing.type, housing.position, housing.orientation) == (3, (0.0, 0.0, 0.3), (0.0, 0.0, 0.0, 1.0))
    np.testing.assert_allclose(loom.orientation, [0, 0, np.sin(np.pi / 4), np.cos(np.pi / 4)], atol=1e-12)
    (extent,) = attached_extents([loom], LINKS)
    np.testing.assert_allclose(ShapeSet([extent]).bounds([np.eye(4)])[1], [0.11, 0.06, 0.16], atol=1e-12)


@pytest.mark.parametrize("value, why", [
    ({"link": "hand"}, "(a dict)"),
    ([{"link": "hand", "type": "cone", "dimensions": [0.1, 0.1]}], "(item 0 is not such a shape)"),
    ([{"link": "hand", "type": "box", "dimensions": [0.1, "a", 0.1]}], "(item 0 is not such a shape)"),
    ([{"link": "hand", "type": "box", "dimensions": [0.1, 0.1, 0.1], "colour": "red"}], "(item 0 is not such a shape)"),
    ([{"link": "hand", "type": "box", "dimensions": [0.1, 0.1, 0.1], "xyz": [0, 0]}], "(item 0 is not such a shape)"),
])
def test_a_bad_extra_shapes_parameter_is_one_line_naming_it(value, why):
    from aabb_body_filter.attached_shapes import extra_shapes_of
    with pytest.raises(AttachError) as error:
        extra_shapes_of(value)
    assert str(error.value).startswith("~extra_shapes: got ") and why in str(error.value)
    assert "expected a list of shapes" in str(error.value)


def test_a_set_refused_by_the_model_says_so_in_the_line_both_adapters_log():
    from aabb_body_filter.robot_boxes import BodyModel
    urdf = "<robot name='r'><link name='base_link'><collision><geometry><box size='1 1 1'/></geometry></collision></link></robot>"
    shapes = BodyModel(_core.PublisherConfig.from_params({}), urdf, None)
    points = BodyModel(_core.PublisherConfig.from_params({"mode": "points", "frames": ["base_link"]}), urdf, None)
    box = Attached("base_link", 1, [0.1, 0.1, 0.1], (0, 0, 0), NO_TURN)
    assert len(shapes.attachment([box])) == 1
    with pytest.raises(AttachError, match="^aabb_publisher: attached_shapes refused, what was attached stays: "):
        shapes.attachment([Attached("hand", 1, [0.1, 0.1, 0.1], (0, 0, 0), NO_TURN)])
    with pytest.raises(AttachError, match="~mode points has no shapes"):
        points.attachment([box])
