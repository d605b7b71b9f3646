"""The rviz display and the nodelet are exported so that pluginlib (and rviz's "By topic") finds them;
the rostests load both by these names."""
import os
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def exports():
    export = ET.parse(ROOT / "package.xml").getroot().find("export")
    return {child.tag: child.get("plugin").replace("${prefix}", str(ROOT)) for child in export
            if child.get("plugin")}


def classes(path):
    return {c.get("name"): c for c in ET.parse(path).getroot().iter("class")}


def test_rviz_display_is_exported_with_its_message_type():
    display = classes(exports()["rviz"])["aabb_body_filter/AABB"]
    assert display.get("base_class_type") == "rviz::Display"
    assert display.get("type") == "aabb_body_filter::AabbDisplay"
    assert display.findtext("message_type") == "aabb_body_filter/AABB"


def test_nodelet_is_exported():
    nodelet = classes(exports()["nodelet"])["aabb_body_filter/BodyFilterNodelet"]
    assert nodelet.get("base_class_type") == "nodelet::Nodelet"


def test_only_installed_plugins_are_exported():
    """An exported XML that is not installed makes pluginlib log an error on every nodelet load."""
    cmake = (ROOT / "CMakeLists.txt").read_text()
    for xml in exports().values():
        assert Path(xml).relative_to(ROOT).as_posix() in cmake, xml


def test_plugin_libraries_are_built():
    for xml in exports().values():
        library = ET.parse(xml).getroot().get("path")
        # make's build/devel, or a catkin workspace's devel space (on CMAKE_PREFIX_PATH)
        prefixes = [Path(p) for p in os.environ.get("CMAKE_PREFIX_PATH", "").split(":") if p]
        assert any((p / (library + ".so")).is_file() for p in prefixes + [ROOT / "build" / "devel"]), library
