"""The README and docs/ say what exists: the README's size and sections, its links, the launch args and
parameters its commands and tables name, the executables they run, and the test command CI runs."""
import pathlib
import re
import xml.etree.ElementTree as ElementTree

import pytest

from aabb_body_filter import _core

ROOT = pathlib.Path(__file__).parent.parent
README = ROOT / "README.md"
PAGES = [README] + sorted((ROOT / "docs").glob("*.md")) + [ROOT / "bench" / "README.md"]
SECTIONS = ["Install", "Quick start", "Settings to check", "Which body model and ray test", "Does it work?",
            "Troubleshooting", "Coming from robot_body_filter", "filter_bag", "More"]
NOT_PARAMETERS = {"reload_model"}  # aabb_publisher's service
PYTHON_PARAMETERS = {"extra_shapes"}  # aabb_publisher's, read outside the core's table (attached_shapes.py)


def commands(text):
    """Shell lines of the page's code blocks, continuation lines joined."""
    blocks = re.findall(r"```bash\n(.*?)```", text, re.S)
    return [line.strip() for block in blocks for line in block.replace("\\\n", " ").splitlines()]


def launch_args(launch):
    return {a.get("name") for a in ElementTree.parse(str(ROOT / "launch" / launch)).getroot().iter("arg")
            if a.get("default") is not None}


def test_the_readme_is_short_and_starts_from_the_robot():
    text = README.read_text()
    assert len(text.encode()) <= 10 * 1024
    headings = re.findall(r"^## (.+)$", text, re.M)
    assert headings == SECTIONS
    assert "![" in text.split("## Install")[0]  # a picture before anything else


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_link_leads_to_a_file(page):
    for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", page.read_text()):
        if "://" not in target:
            assert (page.parent / target).exists(), target


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_roslaunch_and_rosrun_names_what_exists(page):
    scripts = {p.name for p in (ROOT / "scripts").iterdir()}
    for line in commands(page.read_text()):
        launched = re.search(r"roslaunch aabb_body_filter (\S+\.launch)(.*)", line)
        if launched:
            args = launch_args(launched.group(1))
            for name in re.findall(r"(\w+):=", launched.group(2).split("#")[0]):
                assert name in args, (page.name, launched.group(1), name)
        for script in re.findall(r"rosrun aabb_body_filter (\w+)", line):
            assert script in scripts, (page.name, script)


def test_every_parameter_the_readme_names_is_a_node_s():
    known = set(_core.FilterConfig.parameter_names()) | set(_core.PublisherConfig.parameter_names()) | \
        PYTHON_PARAMETERS
    named = set(re.findall(r"`~(\w+)", README.read_text()))
    assert named and named - NOT_PARAMETERS <= known, named - NOT_PARAMETERS - known


def test_ci_runs_the_readme_s_test_command():
    assert any(c.startswith("make test") for c in commands(README.read_text()))
    assert "\nmake test\n" in (ROOT / ".ci" / "run").read_text()
