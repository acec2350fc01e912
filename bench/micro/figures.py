#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Prints the figures tables of bench/RESULTS.md from physplan-micro JSON results.

    python3 bench/micro/figures.py run1.json [run2.json ...]

Every figure is the median over all the runs of a benchmark in all the files (its repetitions,
and the files together), so two runs at different times can be pooled. Times are CPU times (the
machine may be shared); rates are the counters Google Benchmark computed from CPU time. Python's
standard library only.
"""
import json
import statistics
import sys


def load(paths):
    context, runs = {}, {}
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        context = context or data.get("context", {})
        for b in data["benchmarks"]:
            if b.get("run_type") == "aggregate":
                continue  # recomputed below from the runs themselves
            runs.setdefault(b.get("run_name", b["name"]), []).append(b)
    medians = {}
    for name, entries in runs.items():
        m = dict(entries[0])
        for key, value in entries[0].items():
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                m[key] = statistics.median(e[key] for e in entries if key in e)
        m["runs"] = len(entries)
        medians[name] = m
    return context, medians


def ns(entry, key="cpu_time"):
    """A time of `entry` in ns: a counter in seconds (key != cpu_time) or the CPU time."""
    if key != "cpu_time":
        return entry[key] * 1e9
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[entry["time_unit"]]
    return entry["cpu_time"] * scale


def fmt_ns(value):
    if value >= 1e6:
        return f"{value / 1e6:.2f} ms"
    if value >= 1e3:
        return f"{value / 1e3:.2f} µs"
    return f"{value:.1f} ns"


def main(paths):
    context, r = load(paths)
    get = r.get
    runs = sorted({e["runs"] for e in r.values()})
    print(f"<!-- {' '.join(paths)}: first run {context.get('date', '?')}, "
          f"{context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz, "
          f"malloc: {context.get('malloc', '?')}; medians of {'/'.join(map(str, runs))} runs -->\n")

    print("| nearest neighbours | n | query, linear | query, k-d tree | speed-up | "
          "query outside the keys' hull, k-d tree | insert, linear | insert, k-d tree |")
    print("|---|---|---|---|---|---|---|---|")
    for dim in (2, 4):
        for n in (10000, 100000):
            q_lin = get(f"NearestQuery/linear/d{dim}/n:{n}")
            q_kd = get(f"NearestQuery/kdtree/d{dim}/n:{n}")
            i_lin = get(f"NearestInsert/linear/d{dim}/n:{n}")
            i_kd = get(f"NearestInsert/kdtree/d{dim}/n:{n}")
            q_out = get(f"NearestQueryOutside/kdtree/d{dim}/n:{n}")
            if not (q_lin and q_kd and i_lin and i_kd):
                continue
            print(f"| dim {dim} | {n // 1000}k | {fmt_ns(ns(q_lin))} | {fmt_ns(ns(q_kd))} | "
                  f"{ns(q_lin) / ns(q_kd):.0f} x | {fmt_ns(ns(q_out)) if q_out else ''} | "
                  f"{fmt_ns(ns(i_lin, 'per_insert'))} | "
                  f"{fmt_ns(ns(i_kd, 'per_insert'))} ({i_kd.get('allocs', float('nan')):.2f} allocs) |")

    print("\n| point mass | open_field | narrow_passage |")
    print("|---|---|---|")
    for steps in (1, 10):
        cells = [get(f"PointMassPropagate/{s}/steps:{steps}") for s in ("open_field", "narrow_passage")]
        if all(cells):
            print(f"| propagate, {steps}-step call: time per step | "
                  + " | ".join(fmt_ns(ns(c, "per_step")) for c in cells) + " |")
    clock = get("PlannerClock/steady_clock_now")
    if clock:
        print(f"| (steady_clock::now(), read 4 times per planner iteration) | "
              f"{fmt_ns(ns(clock))} | |")

    print("\n| RRT on the point mass | iterations/s | time/iteration | iterations (mean) | "
          "nodes | solved | outside propagation | allocations/step |")
    print("|---|---|---|---|---|---|---|---|")
    for scene in ("open_field", "narrow_passage"):
        for nearest in ("kdtree", "linear"):
            e = get(f"RrtSolve/{scene}/{nearest}")
            if e:
                print(f"| solve, {scene}, {nearest}, seeds 1-8 | {e['iter/s'] / 1e6:.2f} M | "
                      f"{fmt_ns(ns(e, 'per_iter'))} | {e['iters']:.0f} | {e['nodes']:.0f} | "
                      f"{e['solved']:.0%} | {e['outside_prop']:.0%} | |")
        for nodes in (10000, 100000):
            e = get(f"RrtStep/{scene}/nodes:{nodes}/iterations:{nodes // 10}")
            if e:
                print(f"| step(), {scene}, tree of {nodes // 1000}k | {e['iter/s'] / 1e3:.0f} k | "
                      f"{fmt_ns(1e9 / e['iter/s'])} | | {e['nodes_end']:.0f} at the end | | "
                      f"{e['outside_prop']:.0%} | {e['allocs']:.2f} |")

    print("\n| memory per node, grown without reserve (as Rrt grows) | state | Tree::bytes_per_node | "
          "tree, heap | k-d tree, in use | k-d tree, heap | heap above the state |")
    print("|---|---|---|---|---|---|---|")
    for label, dim in (("point mass (state 4, key 4)", 4), ("push world (state 70, key 2)", 70)):
        for n in (10000, 100000):
            e = get(f"TreeMemory/d{dim}/n:{n}/iterations:1")
            if e:
                print(f"| {label}, n = {n // 1000}k | {e['state_B']:.0f} B | {e['tree_B']:.0f} B | "
                      f"{e['tree_heap_B']:.0f} B | {e['kd_B']:.0f} B | {e['kd_heap_B']:.0f} B | "
                      f"{e['over_state_B']:.0f} B |")

    print("\n| tree | state dim 4 | state dim 70 |")
    print("|---|---|---|")
    rows = [
        ("tree add, n = 100k, no reserve", "TreeAdd/d4/n:100000", "TreeAdd/d70/n:100000", "per_add"),
        ("tree add, n = 100k, reserved", "TreeAdd/d4/reserved/n:100000",
         "TreeAdd/d70/reserved/n:100000", "per_add"),
        ("path_to, 64 segments (per segment)", "TreePathTo/d4/segments:64",
         "TreePathTo/d70/segments:64", "per_segment"),
    ]
    for label, a, b, key in rows:
        if get(a) and get(b):
            print(f"| {label} | {fmt_ns(ns(get(a), key))} | {fmt_ns(ns(get(b), key))} |")
    print("\n| grid, 4096 occupied cells | dim 2 | dim 4 |")
    print("|---|---|---|")
    for label, name, key in (("locate + find", "GridLocateFind", "cpu_time"),
                             ("add, new cell", "GridAdd/new", "per_add"),
                             ("add, existing cell", "GridAdd/existing", "cpu_time")):
        a, b = get(f"{name}/d2/cells:4096"), get(f"{name}/d4/cells:4096")
        if a and b:
            print(f"| {label} | {fmt_ns(ns(a, key))} | {fmt_ns(ns(b, key))} |")

    planner_internals(get)
    push_world_internals(get)
    physics(get)
    clutter(r)
    metrics(get)


def planner_internals(get):
    if not (get("EstSelect/grid20/milestones:1024") or get("KpieceSelect/cells:64")):
        return
    print("\n| EST density (est_density.hpp) | milestones | select, grid 20 | select, grid 1000 | "
          "add, grid 20 | add, grid 1000 |")
    print("|---|---|---|---|---|---|")
    for n, label in ((1 << 10, "1k"), (1 << 15, "32k"), (1 << 20, "1M")):
        s20, s1k = get(f"EstSelect/grid20/milestones:{n}"), get(f"EstSelect/grid1000/milestones:{n}")
        a20, a1k = get(f"EstAdd/grid20/milestones:{n}"), get(f"EstAdd/grid1000/milestones:{n}")
        if s20 and s1k and a20 and a1k:
            print(f"| | {label} | {fmt_ns(ns(s20))} ({s20['cells']:.0f} cells) | "
                  f"{fmt_ns(ns(s1k))} ({s1k['cells']:.0f} cells) | {fmt_ns(ns(a20, 'per_add'))} | "
                  f"{fmt_ns(ns(a1k, 'per_add'))} |")
    print("\n| KPIECE cells (kpiece_cells.hpp) | cells | select cell + motion, rescore | "
          "add_motion to a cell | interior share |")
    print("|---|---|---|---|---|")
    for n, label in ((64, "64"), (4096, "4096"), (1 << 18, "262k")):
        sel, add = get(f"KpieceSelect/cells:{n}"), get(f"KpieceAddMotion/cells:{n}")
        if sel and add:
            print(f"| | {label} | {fmt_ns(ns(sel))} | {fmt_ns(ns(add))} | {sel['interior']:.1%} |")


def push_world_internals(get):
    scenes = ("paper_a", "paper_b", "paper_c")
    rows = [("write_state (contacts included)", "OdeState/write", "cpu_time"),
            ("read_state", "OdeState/read", "cpu_time"),
            ("write_state + read_state", "OdeState/write_read", "cpu_time"),
            ("contact query, FCL (physplan)", "Contacts/fcl", "cpu_time"),
            ("contact query, ODE's collider", "Contacts/ode", "cpu_time"),
            ("rules, one step (the paper's rules)", "Rules", "cpu_time"),
            ("(one propagation step, PushPropagate)", "PushPropagate", "per_step")]
    if not any(get(f"{name}/{scenes[0]}") for _, name, _ in rows[:-1]):
        return
    print("\n| push world, per step or state | " + " | ".join(scenes) + " |")
    print("|---|---|---|---|")
    for label, name, key in rows:
        cells = [get(f"{name}/{s}") for s in scenes]
        if all(cells):
            print(f"| {label} | " + " | ".join(fmt_ns(ns(c, key)) for c in cells) + " |")
    fcl = [get(f"Contacts/fcl/{s}") for s in scenes]
    ode = [get(f"Contacts/ode/{s}") for s in scenes]
    if all(fcl) and all(ode):
        print("| contacts found, FCL / ODE | " + " | ".join(
            f"{f['contacts']:.1f} / {o['contacts']:.1f}" for f, o in zip(fcl, ode)) + " |")
        print("| ODE's collider / FCL | " + " | ".join(
            f"{ns(o) / ns(f):.2f}" for f, o in zip(fcl, ode)) + " |")


def physics(get):
    scenes = ("paper_a", "paper_b", "paper_c")
    rows = [("`PushPropagate` (planning: resting bodies asleep)", "PushPropagate"),
            ("`PushPropagateAwake` (every body simulated)", "PushPropagateAwake"),
            ("`OdeFloor` (the same bodies, ODE alone)", "OdeFloor")]
    if not all(get(f"{name}/{s}") for _, name in rows for s in scenes):
        return
    print("\n| one 0.07 s propagation step, per ODE step | " + " | ".join(scenes) + " |")
    print("|---|---|---|---|")
    for label, name in rows:
        print(f"| {label} | " + " | ".join(fmt_ns(ns(get(f"{name}/{s}"), "per_step"))
                                           for s in scenes) + " |")
    print("| awake / floor | " + " | ".join(
        f"{ns(get(f'PushPropagateAwake/{s}'), 'per_step') / ns(get(f'OdeFloor/{s}'), 'per_step'):.2f}"
        for s in scenes) + " |")


def clutter(r):
    """bm_clutter.cpp: one propagation step with N movable bodies, per variant, against N = 5."""
    get = r.get
    sizes = (5, 100, 1000)
    order = ["same_motion", "alone", "asleep", "awake"]
    found = sorted({name.split("/")[2] for name in r if name.startswith("ClutterStep/")},
                   key=lambda v: order.index(v) if v in order else len(order))
    if not found:
        return
    print("\n| one 0.07 s step, N movable bodies (bm_clutter.cpp) | N | per ODE step | "
          "x N = 5 | slots awake, robot included: mean (most) | (t_N - t_5) / (N - 5) |")
    print("|---|---|---|---|---|---|")
    for variant in found:
        base = get(f"ClutterStep/n:5/{variant}")
        for n in sizes:
            e = get(f"ClutterStep/n:{n}/{variant}")
            if not e:
                continue
            t = ns(e, "per_step")
            ratio = f"{t / ns(base, 'per_step'):.2f}" if base else ""
            extra = (fmt_ns((t - ns(base, "per_step")) / (n - 5)) if base and n > 5 else "")
            print(f"| {variant} | {n} | {fmt_ns(t)} | {ratio} | "
                  f"{e['awake']:.2f} ({e['awake_max']:.0f}) | {extra} |")
    writes = [get(f"ClutterWrite/n:{n}") for n in sizes]
    if all(writes):
        print("| `World::write_state` of the workload's start states | " +
              " / ".join(str(n) for n in sizes) + " | " +
              " / ".join(fmt_ns(ns(w, "per_write")) for w in writes) + " | | | |")


def metrics(get):
    names = ("action", "power", "smoothness", "duration", "path_length", "summarise")
    if not get("Metric/action/steps:10000"):
        return
    print("\n| metric, trajectory of n steps | 10k | 100k | 1M | per step at 1M |")
    print("|---|---|---|---|---|")
    for m in names:
        cells = [get(f"Metric/{m}/steps:{n}") for n in (10000, 100000, 1000000)]
        if all(cells):
            per_step = "O(1)" if m == "duration" else fmt_ns(ns(cells[2]) / 1e6)
            print(f"| {m} | " + " | ".join(fmt_ns(ns(c)) for c in cells) + f" | {per_step} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: figures.py physplan-micro.json [more.json ...]")
    main(sys.argv[1:])
