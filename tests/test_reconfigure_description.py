"""What is written about the parameters outside the core's tables agrees with them: the
dynamic_reconfigure descriptions (cfg/*.cfg), the shipped defaults (config/*.yaml) and docs/parameters.md."""
import ast
import importlib
import pathlib
import re

import pytest
import yaml

from aabb_body_filter import _core
from aabb_body_filter.node_support import KIND_NAMES

ROOT = pathlib.Path(__file__).parent.parent
NODES = [  # (config class, node, reconfigure module)
    (_core.FilterConfig, "body_filter", "BodyFilterConfig"),
    (_core.PublisherConfig, "aabb_publisher", "AabbPublisherConfig"),
]
CFG_TYPES = {_core.ParamKind.DOUBLE: "double", _core.ParamKind.DOUBLES: "double", _core.ParamKind.INT: "int",
             _core.ParamKind.BOOL: "bool", _core.ParamKind.CHOICE: "str", _core.ParamKind.STRING: "str"}
DOC_TYPES = KIND_NAMES  # the bullets in docs/parameters.md name the types as --help does


def reconfigure_description(module):
    return {p["name"]: p for p in importlib.import_module("aabb_body_filter.cfg." + module).config_description["parameters"]}


def rows(config_class):
    return {row["name"]: dict(row, kind=_core.ParamKind(row["kind"])) for row in config_class.table()}


@pytest.mark.parametrize("config_class, node, module", NODES)
def test_dynamic_reconfigure_offers_the_tunables_with_the_core_defaults_and_ranges(config_class, node, module):
    """The .cfg files' sliders end where the core's checks do, and start at the core's defaults."""
    params = reconfigure_description(module)
    defaults = config_class.from_params({}).reconfigure_values()
    assert set(params) == set(defaults)
    table = rows(config_class)
    for name, p in params.items():
        row = table.get(name) or table[name[:-2]]  # tolerance_x: tolerance's first axis
        assert row["tunable"], name
        assert p["type"] == CFG_TYPES[row["kind"]], name
        assert p["default"] == defaults[name], name
        if row["kind"] == _core.ParamKind.CHOICE:
            assert [c["value"] for c in ast.literal_eval(p["edit_method"])["enum"]] == row["choices"], name
        if p["type"] not in ("double", "int"):
            continue
        assert (p["min"], p["max"]) == (row["lo"], row["hi"]), name
        for value in (p["min"], p["max"]):
            config_class.from_params({}).retuned(config_class.from_reconfigure(dict(defaults, **{name: value})))
        for value in (p["min"] - 1e-9, p["max"] * (1 + 1e-9)):
            with pytest.raises(ValueError):
                config_class.from_params({}).retuned(config_class.from_reconfigure(dict(defaults, **{name: value})))


@pytest.mark.parametrize("config_class, node, module", NODES)
def test_the_shipped_config_files_name_every_parameter_with_its_default(config_class, node, module):
    given = yaml.safe_load((ROOT / "config" / (node + ".yaml")).read_text())
    if node == "aabb_publisher":  # read in Python (attached_shapes.extra_shapes_of), not from the core's table
        assert given.pop("extra_shapes") == []
    assert given == config_class.from_params({}).values()


def readme_bullets(node):
    """{name: text in the parentheses} of the parameter list of `node` in docs/parameters.md."""
    text = (ROOT / "docs" / "parameters.md").read_text()
    start = text.index("Parameters (defaults in `config/%s.yaml`):" % node)
    section = text[start:].split("\n\n")[1]
    return dict(re.findall(r"^- `~(\w+)` \(([^)]*)\)", section, re.M))


def readme_default(value):
    if isinstance(value, bool):
        return str(value).lower()
    if value == "":
        return "empty"
    return str(value)


@pytest.mark.parametrize("config_class, node, module", NODES)
def test_the_readme_documents_every_parameter_with_its_type_default_unit_and_range(config_class, node, module):
    bullets = readme_bullets(node)
    assert set(bullets) == set(config_class.parameter_names())
    for name, row in rows(config_class).items():
        text = bullets[name]
        assert text.startswith(DOC_TYPES[row["kind"]] + ","), (name, text)
        assert readme_default(row["default"]) in text, (name, text)
        if row["unit"]:
            assert ", %s" % row["unit"] in text, (name, text)
        if row["kind"] in (_core.ParamKind.DOUBLE, _core.ParamKind.INT, _core.ParamKind.DOUBLES,
                           _core.ParamKind.NUMBER_MAP):
            span = ("%g to %g" if row["lo"] < 0 else "%g-%g") % (row["lo"], row["hi"])  # "-1-1" would misread
            assert span in text, (name, text)
