"""ModelReloader: aabb_publisher's model read again on a call or when robot_description changes."""
from types import SimpleNamespace

from aabb_body_filter.model_reload import ModelReloader
from aabb_body_filter.urdf_model import UrdfError


def reloader():
    used = []

    def build(text):
        if "broken" in text:
            raise UrdfError("robot_description is not valid XML")
        return SimpleNamespace(frames=["base_link", text], shapes=[1, 2, 3])

    return ModelReloader("A", build, used.append), used


def test_a_call_reads_the_description_even_when_it_is_the_same():
    r, used = reloader()
    ok, line = r.reload("A")
    assert ok and len(used) == 1 and "3 collision shapes" in line


def test_the_watch_reads_only_a_changed_description():
    r, used = reloader()
    assert r.changed("A") is None and not used
    ok, _ = r.changed("B")
    assert ok and used[-1].frames[1] == "B"
    assert r.changed("B") is None and len(used) == 1


def test_a_broken_description_keeps_the_model_and_is_not_tried_again_until_it_changes():
    r, used = reloader()
    ok, line = r.reload("broken 1")
    assert not ok and not used and "not valid XML" in line and "kept the model in use" in line
    assert r.changed("broken 1") is None  # the watch: refused once, quiet after
    ok, _ = r.changed("broken 2")
    assert not ok
    assert r.changed("A") is None  # back to the model's own text after a refused one: nothing to do
    assert r.text == "A" and not used


def test_no_description_is_refused():
    r, used = reloader()
    ok, line = r.reload(None)
    assert not ok and not used and "no robot_description" in line
