"""BoxPace: aabb_publisher's boxes at most ~rate on average, each robot state boxed when it comes."""
import random

from aabb_body_filter.box_pace import BoxPace

RATE = 100.0
PERIOD_NS = 10_000_000


def boxed(times_ns, pace):
    """The times boxes are made for states at times_ns, as the node makes them: at once when the
    pace allows, else (the loop's) when it next does, for the newest state that came by then."""
    made, waiting = [], None
    for t in times_ns + [float("inf")]:
        if waiting is not None and pace.next_ns() <= t:
            at = max(waiting, pace.next_ns())
            pace.made(at)
            made.append(at)
            waiting = None
        if t == float("inf"):
            break
        if pace.allows(t):
            pace.made(t)
            made.append(t)
        else:
            waiting = t
    return made


def test_states_that_jitter_about_the_rate_are_each_boxed_when_they_come():
    rng = random.Random(4)
    times = [k * PERIOD_NS + rng.randint(-4_000_000, 4_000_000) for k in range(1, 1001)]
    assert boxed(times, BoxPace(RATE)) == times


def test_states_in_pairs_closer_than_a_period_are_each_boxed_when_they_come():
    times = [t for k in range(1, 200) for t in (2 * k * PERIOD_NS, 2 * k * PERIOD_NS + 6_000_000)]
    assert boxed(times, BoxPace(RATE)) == times


def test_states_three_times_the_rate_get_the_rate_and_no_more():
    times = [k * PERIOD_NS // 3 for k in range(1, 3001)]  # 10 s of states at 300 Hz
    made = boxed(times, BoxPace(RATE))
    assert 999 <= len(made) <= 1002
    # never more than two boxes within a period
    assert all(b - a >= PERIOD_NS for a, b in zip(made, made[2:]))


def test_after_a_reset_a_box_may_be_made_at_once():
    pace = BoxPace(RATE)
    pace.made(5 * PERIOD_NS)
    pace.made(5 * PERIOD_NS)
    assert not pace.allows(5 * PERIOD_NS + 1)
    pace.reset()
    assert pace.allows(0) and pace.next_ns() is None
