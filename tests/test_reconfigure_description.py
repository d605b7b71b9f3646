"""The dynamic_reconfigure descriptions (cfg/*.cfg) agree with the core: the same tunable parameters,
defaults and ranges."""
import importlib

import pytest

from aabb_body_filter import _core


def reconfigure_description(module):
    return {p["name"]: p for p in importlib.import_module("aabb_body_filter.cfg." + module).config_description["parameters"]}


@pytest.mark.parametrize("module, config_class, to_core", [
    ("BodyFilterConfig", _core.FilterConfig, lambda name, v: {name: v}),
    ("AabbPublisherConfig", _core.PublisherConfig,
     lambda name, v: {"tolerance": [v if name == "tolerance_" + a else 0.05 for a in "xyz"]}
     if name.startswith("tolerance_") else {name: v}),
])
def test_dynamic_reconfigure_offers_the_tunables_with_the_core_defaults_and_ranges(module, config_class, to_core):
    """The .cfg files' sliders end where the core's checks do, and start at the core's defaults."""
    params = reconfigure_description(module)
    core_names = {n if not n.startswith("tolerance_") else "tolerance" for n in params}
    assert core_names == set(config_class.tunable_names())
    defaults = config_class.from_params({})
    for name, p in params.items():
        default = getattr(defaults, name) if name in config_class.tunable_names() \
            else defaults.tolerance["xyz".index(name[-1])]
        assert p["default"] == default, name
        if p["type"] != "double":
            continue
        for value in (p["min"], p["max"]):
            config_class.from_params(to_core(name, value))  # accepted
        for value in (p["min"] - 1e-9, p["max"] * (1 + 1e-9)):
            with pytest.raises(ValueError):
                config_class.from_params(to_core(name, value))
