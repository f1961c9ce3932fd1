"""make bench judges its own targets (scripts/perf/bench.py, TARGETS): each
target reads the figures it needs from a run's summary, passes or fails
each one exactly (no rounding: a speed-up of 1.7990 misses 1.8), and a
target whose sizes the run left out is "not measured", not met. The
summaries here are made up; nothing is timed."""

from __future__ import annotations

import pytest

import bench

SIZES = (999, 9999, 99999, 999999, 9999999)


def summary(one=(30.0, 29.0, 29.5, 31.0, 33.0), speedup=1.9, peak=157.0,
            snapshot=0.6, sizes=SIZES, over_spec=1.2) -> dict:
    """A bench.json summary: the 1-thread times of each size (ns), the
    same speed-up for every size and policy, peak bytes per particle, and
    every scheme at over_spec times the spec path at 1e5 and 1e6 (with
    the spec path's speed-up), its times at 1e4 and 1e7 those of the spec
    path and its peak memory the same."""
    results, speedups = [], []
    for n, ns in zip(sizes, one):
        results.append({"n": n, "threads": 1, "policy": "default",
                        "ns_per_particle_step": ns, "peak_bytes_per_particle": peak})
        for policy in ("default", "passive"):
            results.append({"n": n, "threads": 2, "policy": policy,
                            "ns_per_particle_step": ns / speedup,
                            "peak_bytes_per_particle": peak})
            speedups.append({"n": n, "policy": policy, "median_of_pairs": speedup})
    schemes = [{"scheme": sc.key, "n": n, "over_spec": over_spec, "limit": sc.limit,
                "speedups": [{"policy": policy, "median_of_pairs": speedup}
                             for policy in ("default", "passive")]}
               for sc in bench.SCHEMES for n in sizes if n in (99999, 999999)]
    scaling = [{"scheme": sc.key, "n": n, "ns_per_particle_step": ns,
                "peak_bytes_per_particle": peak}
               for sc in bench.SCHEMES for n, ns in zip(sizes, one) if n in (9999, 9999999)]
    return {"results": results, "speedups": speedups,
            "snapshot_1e6": {"ratio": snapshot}, "schemes": schemes,
            "scheme_scaling": scaling}


def met(verdicts: list[dict]) -> list:
    return [v["met"] for v in verdicts]


def test_every_target_met():
    assert met(bench.judge(summary())) == [True] * len(bench.TARGETS)


def test_a_speedup_just_under_the_target_misses_and_prints_as_such():
    verdicts = bench.judge(summary(speedup=1.7990))
    assert met(verdicts)[:8] == [True, False, True, True, True, False, True, True]
    speedups = verdicts[1]["figures"]
    assert [f["label"] for f in speedups] == [
        "1e5 default", "1e5 passive", "1e6 default", "1e6 passive",
        "1e7 default", "1e7 passive"]
    assert not any(f["passes"] for f in speedups)
    line = bench.verdict_lines(verdicts)[2]
    assert line.split()[0] == "MISSED" and "1.7990 (1e5 default) miss" in line


def test_one_size_missing_the_speedup_fails_the_target():
    s = summary()
    s["speedups"][-1]["median_of_pairs"] = 1.5  # 1e7, passive
    figures = bench.judge(s)[1]["figures"]
    assert [f["passes"] for f in figures] == [True] * 5 + [False]


@pytest.mark.parametrize("one_1e6, passes", [(40.0, True), (40.01, False)])
def test_the_one_thread_limit_is_at_most_40_ns(one_1e6, passes):
    verdicts = bench.judge(summary(one=(30.0, 29.0, 29.5, one_1e6, 33.0)))
    assert verdicts[0]["met"] is passes


def test_order_n_is_the_time_at_1e7_over_that_at_1e4():
    verdicts = bench.judge(summary(one=(30.0, 20.0, 25.0, 30.0, 30.0)))
    assert verdicts[2]["figures"][0]["value"] == pytest.approx(1.5)
    assert verdicts[2]["met"] is True
    assert bench.judge(summary(one=(30.0, 20.0, 25.0, 30.0, 30.2)))[2]["met"] is False


@pytest.mark.parametrize("peak, passes", [(200.0, True), (201.0, False)])
def test_memory_limit(peak, passes):
    verdicts = bench.judge(summary(peak=peak))
    assert verdicts[3]["met"] is passes
    assert verdicts[7]["met"] is passes  # every option set's


def test_every_option_set_has_its_own_speedups_order_n_and_memory():
    verdicts = bench.judge(summary(one=(30.0, 20.0, 25.0, 30.0, 30.2)))
    speedups, order_n, memory = verdicts[5:8]
    assert [f["label"] for f in speedups["figures"]][:4] == [
        "gradh 1e5 default", "gradh 1e5 passive", "gradh 1e6 default", "gradh 1e6 passive"]
    assert len(speedups["figures"]) == 4 * len(bench.SCHEMES)
    assert [f["label"] for f in order_n["figures"]] == [sc.key for sc in bench.SCHEMES]
    assert order_n["figures"][0]["value"] == pytest.approx(30.2 / 20.0)
    assert order_n["met"] is False and memory["met"] is True


def test_one_option_set_over_its_memory_fails_the_target():
    s = summary()
    s["scheme_scaling"][-1]["peak_bytes_per_particle"] = 250.0  # the last scheme at 1e7
    verdict = bench.judge(s)[7]
    assert [f["passes"] for f in verdict["figures"]] == [True] * (len(bench.SCHEMES) - 1) + [False]


@pytest.mark.parametrize("ratio, passes", [(0.99, True), (1.0, False)])
def test_a_snapshot_must_take_less_than_five_steps(ratio, passes):
    assert bench.judge(summary(snapshot=ratio))[4]["met"] is passes


def test_sizes_left_out_are_not_measured():
    verdicts = bench.judge(summary(sizes=(999, 9999)))
    assert met(verdicts)[:5] == [None, None, None, None, True]
    assert all(m is None for m in met(verdicts)[5:])  # the schemes: 1e5, 1e6, 1e7
    assert bench.verdict_lines(verdicts)[1].split()[:2] == ["not", "measured"]


def test_a_size_is_taken_only_near_the_size_asked():
    rows = [{"n": 999999}, {"n": 500000}]
    assert bench.at_size(rows, 1e6) == [{"n": 999999}]
    assert bench.at_size([{"n": 500000}], 1e6) == []


SCHEME_TARGETS = len(bench.TARGETS) - len(bench.SCHEMES)


@pytest.mark.parametrize("ratio, met_15, met_20", [(1.5, True, True), (1.5001, False, True),
                                                   (2.0, False, True), (2.0001, False, False)])
def test_each_scheme_is_judged_against_its_own_limit(ratio, met_15, met_20):
    verdicts = bench.judge(summary(over_spec=ratio))[SCHEME_TARGETS:]
    for scheme, verdict in zip(bench.SCHEMES, verdicts):
        assert [f["label"] for f in verdict["figures"]] == ["1e5", "1e6"]
        assert verdict["met"] is (met_20 if scheme.limit == 2.0 else met_15)


def test_one_size_over_the_limit_fails_the_scheme():
    s = summary()
    s["schemes"][1]["over_spec"] = 1.6  # the first scheme at 1e6
    verdict = bench.judge(s)[SCHEME_TARGETS]
    assert [f["passes"] for f in verdict["figures"]] == [True, False]
    assert verdict["met"] is False
