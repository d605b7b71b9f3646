"""The ray test through FilterSession on returns as a real lidar gives them (the simulator's range noise
and beam footprints, its truth labels), on scans, and with the sensor's origin in its own frame."""
import numpy as np

from aabb_body_filter import _core
from aabb_body_filter.demo.lidar_sim import ENVIRONMENT, ROBOT, VEIL, Beam, Solid, cast_beams
from aabb_body_filter.transforms import homogeneous

S = 1_000_000_000
IDENTITY = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
LEG_RADIUS, LEG_HALF, PAD = 0.03, 0.3, 0.01
SIM_BEAM = Beam(divergence=0.0031, noise=0.01)  # an Ouster OS1's: 0.18 degrees at half maximum, 1 cm of noise
# where the ray test's leg ends, seen from 1 m: its radius, ~ray_padding and the footprint's 1/e^2 radius
TESTED_RADIUS = LEG_RADIUS + 0.01 + 0.0026
NONE3, NONE_T = np.zeros((0, 3)), np.zeros((0, 3), np.uint32)


def session(**params):
    config = dict(shadow_test=True, max_shadow_distance=2.5,
                  scan_duration=0.0)
    config.update(params)
    s = _core.FilterSession(_core.FilterConfig.from_params(config))
    # the leg as aabb_publisher publishes it: a cylinder about z at (1, 0, 0), padded by PAD
    s.add_body_shapes(S, "base_link", ["leg"], [_core.PartShape.CYLINDER.primitive], [[2 * (LEG_HALF + PAD), LEG_RADIUS + PAD]],
                      [[1.0, 0, 0]], [[0, 0, 0, 1]], [NONE3], [NONE_T], [PAD])
    return s


def filtered(s, xyz, frame="base_link", found=(IDENTITY,), rows=2):
    """Which of the points (N, 3), `rows` rows of the lidar's grid, the session removes (an organized
    cloud: removed points become NaN)."""
    xyz = np.asarray(xyz, np.float32).reshape(rows, -1, 3)
    layout = _core.CloudLayout(fields=[("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1)], width=xyz.shape[1], height=rows,
                               point_step=12, row_step=12 * xyz.shape[1])
    data = xyz.tobytes()
    plan = s.plan_cloud(S, frame, layout, data)
    assert plan.outcome.verdict == _core.Verdict.OK, plan.outcome.warning
    outcome, r = s.filter_cloud(plan, list(found)[:len(plan.queries)], layout, data)
    assert outcome.verdict == _core.Verdict.OK, outcome.warning
    return np.isnan(np.frombuffer(r["data"], np.float32).reshape(-1, 3)[:, 0])


def test_noisy_returns_and_the_veil_of_a_leg_are_removed_and_the_scene_beside_it_kept():
    rng = np.random.default_rng(5)
    azimuth, elevation = np.meshgrid(np.linspace(-0.3, 0.3, 600), np.linspace(-0.2, 0.2, 40))
    directions = np.column_stack([(np.cos(elevation) * np.cos(azimuth)).ravel(),
                                  (np.cos(elevation) * np.sin(azimuth)).ravel(), np.sin(elevation).ravel()])
    leg = [Solid(_core.PartShape.CYLINDER, homogeneous(translation=(1.0, 0.0, 0.0)), radius=LEG_RADIUS, half_length=LEG_HALF)]
    wall = ([(np.array([3.0, 0, 0]), np.array([-1.0, 0, 0]))], [])
    distance, label = cast_beams(np.zeros(3), directions, leg, wall, 50.0, SIM_BEAM, rng)
    xyz = directions * distance[:, None]
    removed = filtered(session(), xyz, rows=40)
    robot, veil, env = label == ROBOT, label == VEIL, label == ENVIRONMENT
    assert robot.sum() > 500 and veil.sum() > 20
    assert not (robot & ~removed).any(), "robot returns left"
    assert (veil & ~removed).sum() <= 0.01 * veil.sum(), "veil left"
    # the wall is kept wherever the ray passes the leg by more than the ray test's padding and footprint
    u = directions
    axis_distance = np.abs(u[:, 1] / np.hypot(u[:, 0], u[:, 1]))  # the ray's from the leg's axis, seen from above
    beside = env & (axis_distance > TESTED_RADIUS)
    assert beside.sum() > 1000 and not (beside & removed).any(), "the wall beside the leg removed"
    assert (env & removed).sum() <= 0.05 * env.sum()


def test_the_default_tolerance_takes_the_range_noise_of_a_3_cm_lidar():
    """With the defaults, a return up to 3 sigma of a 3 cm lidar in front of the leg is the leg's (a 1 cm
    lidar's 5 sigma, one in 3.5 million returns, left 1 robot return a minute in the demo); one farther
    in front, beyond the tolerance and the padding, is something between the sensor and the leg."""
    s = _core.FilterSession(_core.FilterConfig.from_params({}))
    s.add_body_shapes(S, "base_link", ["leg"], [_core.PartShape.CYLINDER.primitive], [[2 * (LEG_HALF + PAD), LEG_RADIUS + PAD]],
                      [[1.0, 0, 0]], [[0, 0, 0, 1]], [NONE3], [NONE_T], [PAD])
    offsets = np.array([0.0, 0.01, -0.02, 0.025])  # the rays' y: through the axis to beside the rim
    surface = 1.0 - np.sqrt(LEG_RADIUS ** 2 - offsets ** 2)
    in_front = np.array([0.03, 0.06, 0.09, 0.13])[:, None]  # m: 1, 2, 3 sigma, and beyond the tolerance
    x = (surface[None, :] - in_front).ravel()
    xyz = np.column_stack([x, np.tile(offsets, 4) * x / np.tile(surface, 4), np.zeros_like(x)])
    removed = filtered(s, xyz).reshape(4, -1)
    assert removed[:3].all(), removed
    assert not removed[3].any(), removed


def test_the_sensor_origin_comes_from_its_frame():
    s = session(sensor_frame="sensor")
    # in lidar_link = base_link: behind the leg as seen from the origin, beside it from (0, 0.5, 0)
    behind = [[2.0, 0.0, 0.0], [2.5, 0.0, 0.1]]
    plan = s.plan_cloud(S, "base_link", _core.CloudLayout(fields=[("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1)],
                                                          width=1, height=2, point_step=12, row_step=12),
                        np.asarray(behind, np.float32).tobytes())
    assert [(q.target_frame, q.source_frame) for q in plan.queries][-1] == ("base_link", "sensor")
    assert filtered(session(sensor_frame="sensor"), behind, found=(IDENTITY, IDENTITY)).all()
    moved = (0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0)  # base_link <- sensor: the sensor 0.5 m to the side
    assert not filtered(session(sensor_frame="sensor"), behind, found=(IDENTITY, moved)).any()


def test_scans_cast_their_rays_from_their_own_origin():
    s = session(min_range=0.2)
    angles = np.array([0.0, 0.0, 0.2, 0.0, 0.1])
    ranges = np.array([2.0, 0.93, 2.0, 0.85, 0.15], np.float32)  # behind, just in front, beside, in front, too near
    expected = [True, True, False, False, True]
    for angle, r, want in zip(angles, ranges, expected):
        info = _core.ScanInfo(stamp_ns=S, frame_id="base_link", ranges=1, intensities=0, angle_min=float(angle),
                              angle_increment=0.0, time_increment=0.0, range_min=0.05, range_max=10.0)
        plan = s.plan_scan(info)
        outcome, out, _ = s.filter_scan(plan, [IDENTITY] * len(plan.queries), info, np.array([r], np.float32))
        assert np.isnan(out[0]) == want, (angle, r)


SLICES, PERIOD, SPEED = 20, 0.1, 1.0  # the sweep cast in slices (s), the leg's speed across it (m/s)


def leg_y(t, start=-0.05):
    return start + SPEED * t  # m, the moving leg's axis at (1, y, z) at t s after the stamp


def moving_leg_sweep(seed, start=-0.05):
    """The simulator's noisy sweep (azimuth -0.25 to 0.25 rad) of a leg moving across it from y = start
    at 1 m, posed at each slice's time: points (x, y, z, t ns), labels and directions, organized (40, 200): 0.14 degrees a column, as a 2560-column lidar."""
    rng = np.random.default_rng(seed)
    azimuth, elevation = np.meshgrid(np.linspace(-0.25, 0.25, 200), np.linspace(-0.2, 0.2, 40))
    directions = np.stack([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth),
                           np.sin(elevation)], axis=-1)
    wall = ([(np.array([3.0, 0, 0]), np.array([-1.0, 0, 0]))], [])
    points = np.zeros(azimuth.shape, [("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("t", "<u4")])
    label = np.empty(azimuth.shape, np.uint8)
    for columns in np.array_split(np.arange(azimuth.shape[1]), SLICES):
        t = (columns[0] + columns[-1] + 1) / 2 / azimuth.shape[1] * PERIOD
        leg = [Solid(_core.PartShape.CYLINDER, homogeneous(translation=(1.0, leg_y(t, start), 0.0)), radius=LEG_RADIUS,
                     half_length=LEG_HALF)]
        d = directions[:, columns].reshape(-1, 3)
        distance, lab = cast_beams(np.zeros(3), d, leg, wall, 50.0, SIM_BEAM, rng)
        xyz = (d * distance[:, None]).reshape(-1, len(columns), 3)
        points["x"][:, columns], points["y"][:, columns], points["z"][:, columns] = xyz[..., 0], xyz[..., 1], xyz[..., 2]
        label[:, columns] = lab.reshape(-1, len(columns))
        points["t"][:, columns] = int(t * S)
    return points, label, directions


def removed_from_sweep(points, box_ms, lookups=None, start=-0.05, **params):
    """What FilterSession removes from the sweep with the leg's boxes at box_ms (ms after the stamp),
    given the first `lookups` of the plan's transforms (default: all, identities)."""
    config = dict(shadow_test=True, max_shadow_distance=2.5,
                  time_field="t")
    config.update(params)
    s = _core.FilterSession(_core.FilterConfig.from_params(config))
    for ms in box_ms:
        s.add_body_shapes(S + ms * S // 1000, "base_link", ["leg"], [_core.PartShape.CYLINDER.primitive],
                          [[2 * (LEG_HALF + PAD), LEG_RADIUS + PAD]], [[1.0, leg_y(ms / 1000, start), 0]], [[0, 0, 0, 1]],
                          [NONE3], [NONE_T], [PAD])
    h, w = points.shape
    layout = _core.CloudLayout(fields=[("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1), ("t", 12, 6, 1)], width=w,
                               height=h, point_step=16, row_step=16 * w)
    plan = s.plan_cloud(S, "base_link", layout, points.tobytes())
    assert plan.outcome.verdict == _core.Verdict.OK, plan.outcome.warning
    found = [IDENTITY] * (len(plan.queries) if lookups is None else lookups)
    outcome, r = s.filter_cloud(plan, found, layout, points.tobytes())
    assert outcome.verdict == _core.Verdict.OK, outcome.warning
    return np.isnan(np.frombuffer(r["data"], np.float32).reshape(-1, 4)[:, 0]).reshape(h, w), [q.wait for q in plan.queries]


def beside_the_leg(points, label, directions, start=-0.05):
    """The wall where the ray passes the leg of its own time by more than the ray test's padding and footprint."""
    y_at = leg_y(points["t"] / S, start)
    u = directions
    return (label == ENVIRONMENT) & (np.abs(u[..., 1] - y_at * u[..., 0]) / np.hypot(u[..., 0], u[..., 1]) >
                                     TESTED_RADIUS)


def test_a_leg_that_moves_during_the_sweep_is_tested_where_it_was_at_each_return():
    """A leg crossing the view at 1 m/s during a 0.1 s sweep, cast by the simulator in 20 slices (the
    leg posed at each slice's time, noisy returns, mixed pixels), boxes every 10 ms: each return meets
    the leg of its own time, between the boxes around it. Tested against every box of the sweep, the
    wall beside the leg's path would go; against the box before each return only, robot returns stay."""
    points, label, directions = moving_leg_sweep(7)
    removed, _ = removed_from_sweep(points, range(-10, 120, 10))
    robot, veil = label == ROBOT, label == VEIL
    assert robot.sum() > 500 and veil.sum() > 20
    assert not (robot & ~removed).any(), "robot returns left"
    assert (veil & ~removed).sum() <= 0.01 * veil.sum(), "veil left"
    beside = beside_the_leg(points, label, directions)
    assert beside.sum() > 1000 and not (beside & removed).any(), "the wall beside the leg removed"
    every_box, _ = removed_from_sweep(points, range(-10, 120, 10), time_field="", scan_duration=PERIOD)
    assert (beside & every_box).sum() > 100, "tested against every pose of the sweep, the leg's path goes"


def test_the_end_of_the_sweep_meets_the_leg_blended_towards_the_box_after_it():
    """Boxes every 40 ms, the last in the sweep at 90 ms: the returns after it (to 97.5 ms) meet the
    leg blended towards the box at 130 ms, after the sweep. Without the lookups for that box (its
    transform missing) the cloud is still filtered, with the boxes of the sweep alone, where the
    leg at 90 ms is up to 7.5 mm behind: robot returns stay. The ray test's own lookups do not wait."""
    start = 0.13  # the leg at y = 0.225 m at 95 ms, where the sweep looks then
    points, label, directions = moving_leg_sweep(8, start)
    boxes = (-30, 10, 50, 90, 130)
    removed, waits = removed_from_sweep(points, boxes, start=start)
    # the containment's four poses (the first box's clamped to the sweep's start), then the ray test's
    # own: the first box at its stamp and the box after the sweep, looked up without waiting
    assert waits == [True] * 4 + [False] * 2
    robot, veil = label == ROBOT, label == VEIL
    late = points["t"] > 90 * S // 1000
    assert (robot & late).sum() > 50
    assert not (robot & ~removed).any(), "robot returns left"
    assert (veil & ~removed).sum() <= 0.01 * veil.sum(), "veil left"
    assert not (beside_the_leg(points, label, directions, start) & removed).any(), "the wall beside the leg removed"
    # without ~ray_padding and ~motion_tolerance (which cover that much of the robot's error from its
    # model and of its motion)
    exact = dict(ray_padding=0.0, motion_tolerance=0.0)
    blended, _ = removed_from_sweep(points, boxes, start=start, **exact)
    assert not (robot & ~blended).any(), "robot returns left without the padding"
    in_sweep, _ = removed_from_sweep(points, boxes, lookups=4, start=start, **exact)
    assert (robot & late & ~in_sweep).sum() > 0, "the returns after the last box of the sweep met the leg at 90 ms"
    allowed, _ = removed_from_sweep(points, boxes, lookups=4, start=start, ray_padding=0.0)
    assert not (robot & late & ~allowed).any(), "~motion_tolerance covers the leg's 10 ms of travel"
