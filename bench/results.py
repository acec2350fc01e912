#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes bench/RESULTS.md: the project's measured figures, dated, with the command and commit.

    python3 bench/results.py [--build build/release] [--runs 20] [--workers N]
                             [--micro-filter REGEX] [--sections paper,optimising,scaling,micro]
                             [--out bench/RESULTS.md]

It runs, from the build folder given (build it first: cmake --preset release && cmake --build
--preset release):
  1. physplan-bench on its defaults (the three paper scenes, the five planners) with --runs N,
     into BUILD/bench-results/paper (the full report of that run: its index.html);
  2. physplan-bench with the optimising planner SST beside the five, once per objective of
     OBJECTIVES (action with a 10 s limit, smoothness with 30 s), --runs N each, into
     BUILD/bench-results/optimising-OBJECTIVE: SST's best cost against the best of the five, and
     every planner's robustness where the records have it;
  3. physplan-bench over each generated family of FAMILIES (clutter-N: paper (a)'s room filling
     up; lane-N: the same room and cubes with a lane kept clear from start to goal), KPIECE and
     RRT, --runs N, into BUILD/bench-results/scaling-FAMILY: the report's scaling table and
     figure (copied to bench/results-figures/scaling-FAMILY.svg), and from the records the steps
     a run took against what one step cost;
  4. physplan-micro, every benchmark matching --micro-filter, 3 repetitions, pinned to one core
     when taskset exists, into BUILD/bench-results/micro.json; bench/micro/figures.py turns it
     into the tables.
Then it writes --out from those results alone: nothing in the file is typed by hand but the
reference figures of OMPL, which say where they come from. --sections picks what is measured
again; a section not picked is kept from the --out already there, with the date, commit and
command that made it. Everything takes about an hour on 2 cores (the optimising runs take
their whole time limit, the scaling runs 10 to 20 minutes, the micro-benchmarks 10). Python's standard library only.
"""
import argparse
import datetime
import json
import math
import re
import os
import platform
import shlex
import shutil
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PLANNERS = ["kpiece", "rrt", "est", "syclop-rrt", "syclop-est"]
NAMES = {"kpiece": "KPIECE", "rrt": "RRT", "est": "EST", "syclop-rrt": "SyCLoP-RRT",
         "syclop-est": "SyCLoP-EST", "sst": "SST"}
SCENES = ["paper_a", "paper_b", "paper_c"]
# The optimising planner's runs: objective, time limit [s], and the goal its median best cost
# must reach on every scene, as a share of the best median of the five paper planners.
OBJECTIVES = [("action", 10.0), ("smoothness", 30.0)]
COST_GOAL = 0.7
# The scaling runs: each family's scenes (N cubes; a tenth fixed, so 0.9 N movable), the planners.
FAMILIES = [("clutter", [10, 20, 50, 100]), ("lane", [10, 20, 50, 100])]
SCALING_PLANNERS = ["rrt", "kpiece"]
FIGURES = ROOT / "bench" / "results-figures"
SECTIONS = ["paper", "optimising", "scaling", "micro"]

# Median time-to-solve [s] of OMPL 1.5's own control planners on OMPL's ODE extension (the
# paper's setup: OMPL's planners, its OpenDE state propagator), scenes a / b / c, 20 seeds per
# planner and scene, one process per core on a 2-core machine of the kind physplan is measured
# on, every run solved within 60 s. Not regenerated here (physplan does not ship that setup).
OMPL_MEDIANS = {"kpiece": (0.26, 0.31, 0.25), "rrt": (0.59, 0.82, 0.48),
                "est": (1.3, 2.4, 1.6), "syclop-rrt": (5.6, 8.0, 1.9),
                "syclop-est": (3.9, 5.2, 2.2)}

# The paper's findings, each as the planner it names and the quantity (best = max or min).
FINDINGS = [("KPIECE has the best planning time", "kpiece", "median time", min),
            ("KPIECE has the best success rate", "kpiece", "success", max),
            ("KPIECE needs the least action", "kpiece", "median action", min),
            ("SyCLoP-RRT has the best power", "syclop-rrt", "median power", min),
            ("SyCLoP-RRT has the best smoothness", "syclop-rrt", "median smoothness", min)]


def fail(message):
    sys.exit(f"bench/results.py: {message}")


def run(command, **kwargs):
    print("+ " + " ".join(str(c) for c in command), flush=True)
    done = subprocess.run([str(c) for c in command], **kwargs)
    if done.returncode != 0:
        fail(f"'{command[0]}' failed with exit status {done.returncode}")
    return done


def text_of(command):
    try:
        return subprocess.run(command, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "?"


def machine(build):
    model = "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    compiler = "?"
    cache = build / "CMakeCache.txt"
    if cache.exists():
        for line in cache.read_text().splitlines():
            if line.startswith("CMAKE_CXX_COMPILER:"):
                compiler = text_of([line.split("=", 1)[1], "--version"]).splitlines()[0]
    packages = text_of(["dpkg-query", "-W", "-f", "${Package} ${Version}; ",
                        "libode-dev", "libfcl-dev", "libbenchmark-dev"])
    return (f"{os.cpu_count()} CPUs ({model}), {platform.system()} {platform.release()}, "
            f"{compiler}; {packages.rstrip('; ')}; load average before the runs "
            f"{os.getloadavg()[0]:.2f}")


def commit():
    head = text_of(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"])
    dirty = text_of(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"])
    return head + (" with uncommitted changes" if dirty not in ("", "?") else "")


def shown(path):
    return path.relative_to(ROOT) if path.is_relative_to(ROOT) else path


def load_records(folder):
    records = []
    with open(folder / "results.jsonl") as f:
        for line in f:
            if line.strip():
                records.append(json.loads(line))
    return records


def median(values):
    return statistics.median(values) if values else float("nan")


def by_planner_and_scene(records):
    """The records grouped by (planner, scene), in the order they were read."""
    by = {}
    for r in records:
        by.setdefault((r["planner"], r["scene"]), []).append(r)
    return by


def paper_tables(records, runs):
    by = by_planner_and_scene(records)
    out = ["| planner | " + " | ".join(
        f"({s[-1]}) solved | ({s[-1]}) median time (OMPL's) | ({s[-1]}) outside propagation"
        for s in SCENES) + " |", "|---" * (1 + 3 * len(SCENES)) + "|"]
    pooled = {}
    for p in PLANNERS:
        cells = []
        for i, s in enumerate(SCENES):
            rs = by.get((p, s), [])
            solved = sum(r["success"] for r in rs)
            planning = sum(r["propagate_seconds"] + r["other_seconds"] for r in rs)
            outside = sum(r["other_seconds"] for r in rs)
            share = f"{outside / planning:.1%}" if planning > 0 else "-"
            cells.append(f"{solved}/{len(rs)} | {median([r['time'] for r in rs]):.3f} s "
                         f"({OMPL_MEDIANS[p][i]:g} s) | {share}")
        out.append(f"| {NAMES[p]} | " + " | ".join(cells) + " |")
        rs = [r for r in records if r["planner"] == p]
        ok = [r for r in rs if r["success"]]
        pooled[p] = {"success": sum(r["success"] for r in rs) / max(len(rs), 1),
                     "solved": f"{len(ok)}/{len(rs)}",
                     "median time": median([r["time"] for r in rs]),
                     "median action": median([r["action"] for r in ok]),
                     "median power": median([r["power"] for r in ok]),
                     "median smoothness": median([r["smoothness"] for r in ok])}
    table = "\n".join(out)
    checked = sum(r.get("robustness_seconds") or 0.0 for r in records)
    total = sum(r["wall_seconds"] for r in records)
    if checked > 0 and total > 0:
        table += (f"\n\nThe robustness check (every solved run replayed in perturbed worlds) took "
                  f"{checked:.1f} s of the runs' {total:.1f} s ({checked / total:.0%}).")

    out = ["| planner | success | median time | median action [N s mm] | "
           "median power [N mm/s] | median smoothness [mm²/s⁵] |", "|---|---|---|---|---|---|"]
    for p in PLANNERS:
        q = pooled[p]
        out.append(f"| {NAMES[p]} | {q['solved']} | {q['median time']:.3f} s | "
                   f"{q['median action']:.0f} | {q['median power']:.0f} | "
                   f"{q['median smoothness']:.2g} |")
    out.append("")
    for claim, planner, key, best in FINDINGS:
        winner = best(PLANNERS, key=lambda p: pooled[p][key])
        order = sorted(PLANNERS, key=lambda p: pooled[p][key], reverse=best is max)
        tied = [q for q in PLANNERS if pooled[q][key] == pooled[winner][key]]
        verdict = "does not hold"
        if planner in tied:
            verdict = "holds" if len(tied) == 1 else f"holds, tied by {len(tied)} planners"
        out.append(f"- *{claim}*: {verdict} here; by {key}, best first: "
                   + ", ".join(NAMES[p] for p in order) + ".")
    return table, "\n".join(out)


def shown_cost(value):
    return f"{value:.0f}" if value < 1e5 else f"{value:.3g}"


def best_cost(record):
    """The run's last best cost under the run's objective; infinite without a solution."""
    costs = record.get("best_cost") or []
    return costs[-1] if record["success"] and costs else float("inf")


def robust_fraction(record):
    """The share of perturbed worlds in which the plan succeeded, or None where not checked."""
    return record.get("robust_success")


def robustness_readings(summary):
    """Per scene, the pairwise robustness tests' readings of a run's summary.md."""
    readings, scene, inside = {}, None, False
    for line in summary.read_text().splitlines():
        if line.startswith("## "):
            scene, inside = line[3:].strip(), False
        elif line.startswith("### "):
            inside = line.startswith("### Robustness")
        elif inside and scene in SCENES and (line.startswith("- ") or line.startswith("No pair")):
            readings.setdefault(scene, []).append(
                line if line.startswith("- ") else f"- {scene}: {line}")
    return readings


def optimising_table(records, objective, runs, summary=None):
    by = by_planner_and_scene(records)
    planners = PLANNERS + ["sst"]
    out = [f"| planner | " + " | ".join(f"({s[-1]}) solved | ({s[-1]}) median best {objective}"
                                        for s in SCENES) + " |", "|---" * (1 + 2 * len(SCENES)) + "|"]
    medians = {}
    for p in planners:
        cells = []
        for s in SCENES:
            rs = by.get((p, s), [])
            medians[(p, s)] = median([best_cost(r) for r in rs])
            cells.append(f"{sum(r['success'] for r in rs)}/{len(rs)} | {shown_cost(medians[(p, s)])}")
        out.append(f"| {NAMES[p]} | " + " | ".join(cells) + " |")
    verdicts = []
    for s in SCENES:
        best = min(PLANNERS, key=lambda p: medians[(p, s)])
        ratio = medians[("sst", s)] / medians[(best, s)]
        solved = sum(r["success"] for r in by.get(("sst", s), []))
        met = ratio <= COST_GOAL and solved >= 0.95 * runs
        verdicts.append(f"- {s}: SST / {NAMES[best]} (the best of the five) = {ratio:.2g}, SST "
                        f"solved {solved}/{runs}: the goal (<= {COST_GOAL}, >= 95 % solved) is "
                        f"{'met' if met else 'missed'}.")
    table = "\n".join(out) + "\n\n" + "\n".join(verdicts)
    if not any(robust_fraction(r) is not None for r in records):
        return table
    out = ["| planner | " + " | ".join(f"({s[-1]}) robust, mean over solved runs" for s in SCENES)
           + " |", "|---" * (1 + len(SCENES)) + "|"]
    for p in planners:
        cells = []
        for s in SCENES:
            values = [robust_fraction(r) for r in by.get((p, s), [])
                      if r["success"] and robust_fraction(r) is not None]
            cells.append(f"{statistics.mean(values):.0%} ({len(values)} runs)" if values else "-")
        out.append(f"| {NAMES[p]} | " + " | ".join(cells) + " |")
    table += "\n\nRobust success: the share of the perturbed worlds (config.json's model) in which a " \
             "solved run's controls, replayed open-loop, still reach the goal under the rules.\n\n"
    table += "\n".join(out)
    if summary is not None and summary.exists():
        readings = robustness_readings(summary)
        table += "\n\nPairwise Mann-Whitney U tests on robust success (summary.md):\n\n" + \
            "\n".join(line for s in SCENES for line in readings.get(s, []))
    return table


def scaling_of(summary):
    """The report's scaling section of a run's summary.md: its text, table and slope lines."""
    lines, inside = [], False
    for line in summary.read_text().splitlines():
        if line.startswith("## "):
            inside = line.startswith("## Scaling")
        elif inside:
            lines.append(line)
    return "\n".join(lines).strip()


def slope(pairs):
    """The log-log slope from the first (N, value) to the last."""
    (n0, v0), (n1, v1) = pairs[0], pairs[-1]
    if v0 <= 0 or v1 <= 0:
        return float("nan")
    return (math.log(v1) - math.log(v0)) / (math.log(n1) - math.log(n0))


def free_path(family, n):
    """Whether the committed scene file says a free path exists (its second line)."""
    lines = (ROOT / "bench" / "scenes" / family / f"{family}-{n}.yaml").read_text().splitlines()
    return len(lines) > 1 and lines[1].startswith("# free path with nothing moved: yes")


def goal_lines(scaling, records, family, sizes):
    """Per planner: the goal (time sub-linear in N, at least 95 % solved where a path is free)."""
    out, by = [], by_planner_and_scene(records)
    for p in SCALING_PLANNERS:
        found = re.search(rf"^- {re.escape(NAMES[p])}: .* log-log slope of (-?[0-9.]+)", scaling,
                          re.MULTILINE)
        solved = {n: [r["success"] for r in by.get((p, f"{family}-{n}"), [])] for n in sizes}
        free = [n for n in sizes if free_path(family, n)]
        low = min(free, key=lambda n: sum(solved[n]) / max(len(solved[n]), 1), default=None)
        if found is None or low is None:
            out.append(f"- {NAMES[p]}: no slope or no scene with a free path; the goal is not "
                       f"measured here.")
            continue
        k, runs = sum(solved[low]), len(solved[low])
        met = float(found.group(1)) < 1 and k >= 0.95 * runs
        out.append(f"- {NAMES[p]}: slope {found.group(1)}; the fewest solved where a path is free "
                   f"({', '.join(f'{family}-{n}' for n in free)}): {k}/{runs} on {family}-{low}. "
                   f"The goal (slope below 1, >= 95 % solved) is {'met' if met else 'missed'}.")
    return "\n".join(out)


def steps_table(records, family, sizes):
    """Per planner and N, from the records: the physics steps a run took (valid and invalid),
    the time one step cost, the cubes in motion per step (moving_body_steps over the steps, one
    ODE step each on these scenes) and the time per step per body integrated (the robot and the
    cubes in motion), all medians over the runs of each run's own figure; the log-log slopes of
    steps and cost, whose sum is about the time's, and whether the cost follows what moves."""
    by = by_planner_and_scene(records)
    out = ["| planner | scene | solved | median steps a run | median µs per step | "
           "moving cubes per step, mean | µs per step per (1 + moving cubes) |",
           "|---|---|---|---|---|---|---|"]
    lines, follows = [], []
    for p in SCALING_PLANNERS:
        steps, cost, moving, per_body = [], [], [], []
        for n in sizes:
            rs = by.get((p, f"{family}-{n}"), [])
            counts = [r["valid_steps"] + r["invalid_steps"] for r in rs]
            each = [1e6 * r["propagate_seconds"] / c for r, c in zip(rs, counts) if c > 0]
            # Records written before the count have no moving_body_steps: no figure then.
            moves = [r["moving_body_steps"] / c for r, c in zip(rs, counts)
                     if c > 0 and "moving_body_steps" in r]
            bodies = [1e6 * r["propagate_seconds"] / c / (1 + r["moving_body_steps"] / c)
                      for r, c in zip(rs, counts) if c > 0 and "moving_body_steps" in r]
            steps.append((n, median(counts)))
            cost.append((n, median(each)))
            moving.append((n, median(moves)))
            per_body.append((n, median(bodies)))
            out.append(f"| {NAMES[p]} | {family}-{n} | {sum(r['success'] for r in rs)}/{len(rs)} | "
                       f"{median(counts):.0f} | {median(each):.2f} | {median(moves):.2f} | "
                       f"{median(bodies):.2f} |")
        lines.append(f"- {NAMES[p]}: from {family}-{sizes[0]} to {family}-{sizes[-1]}, the steps "
                     f"a run took grew with a log-log slope of {slope(steps):.2f} in N, the cost "
                     f"of a step with {slope(cost):.2f}.")
        # The share of the step's growth (its log-log slope) that the bodies integrated account
        # for: all of it when the cost per body integrated stays flat, none when it grows as
        # fast as the step's.
        share = 1 - slope(per_body) / slope(cost) if slope(cost) > 0 else float("nan")
        follows.append(f"{NAMES[p]} {moving[0][1]:.2f} to {moving[-1][1]:.2f} moving cubes a "
                       f"step, µs per step with a slope of {slope(cost):.2f} and per (1 + moving "
                       f"cubes) with {slope(per_body):.2f}: what moves accounts for "
                       f"{100 * share:.0f} % of the step's growth")
    lines.append(f"- What moves, {family}-N: {'; '.join(follows)} (100 %: a step costs what "
                 f"moves; 0 %: what exists, moving or not).")
    return "\n".join(out) + "\n\n" + "\n".join(lines)


def tables_with_rows(markdown):
    """figures.py's tables, without the comment line and the tables the filter left empty."""
    kept = []
    for table in markdown.strip().split("\n\n"):
        lines = [l for l in table.splitlines() if not l.startswith("<!--")]
        if len(lines) > 2:
            kept.append("\n".join(lines))
    return "\n\n".join(kept)


def the_command(args, section):
    words = ["python3", "bench/results.py", "--sections", section]
    for flag, value, default in (("--build", str(args.build), "build/release"),
                                 ("--runs", str(args.runs), "20"),
                                 ("--micro-filter", args.micro_filter, ".")):
        if value != default and (flag != "--micro-filter" or section == "micro"):
            words += [flag, shlex.quote(value)]
    return " ".join(words)


def kept_sections(path):
    """The sections of an earlier RESULTS.md, by name (the marker line before each)."""
    kept, name = {}, None
    if path.exists():
        for line in path.read_text().splitlines(keepends=True):
            if line.startswith("<!-- section: "):
                name = line.split()[2]
                kept[name] = ""
            elif name:
                kept[name] += line
    return kept


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default="build/release", type=Path)
    parser.add_argument("--runs", default=20, type=int)
    parser.add_argument("--workers", default=os.cpu_count() or 1, type=int)
    parser.add_argument("--micro-filter", default=".", help="physplan-micro's --benchmark_filter")
    parser.add_argument("--sections", default=",".join(SECTIONS),
                        help="what to measure again, of " + ", ".join(SECTIONS))
    parser.add_argument("--out", default=ROOT / "bench" / "RESULTS.md", type=Path)
    args = parser.parse_args()
    if args.runs < 1:
        fail(f"--runs {args.runs}: expected a number of runs >= 1")
    sections = [x for x in args.sections.split(",") if x]
    for x in sections:
        if x not in SECTIONS:
            fail(f"--sections {args.sections}: unknown section '{x}'; expected some of "
                 + ", ".join(SECTIONS))
    build = args.build if args.build.is_absolute() else Path.cwd() / args.build
    bench = build / "bench" / "paper" / "physplan-bench"
    micro = build / "bench" / "micro" / "physplan-micro"
    for program in [bench] + ([micro] if "micro" in sections else []):
        if not program.exists():
            fail(f"--build {args.build}: no {program.relative_to(build)} in it; build it first: "
                 f"cmake --preset release && cmake --build --preset release")
    results = build / "bench-results"
    results.mkdir(parents=True, exist_ok=True)
    where, at = machine(build), commit()
    kept = kept_sections(args.out)

    def stamp(section):
        date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        return (f"Measured by `{the_command(args, section)}` on {date}, at commit {at}.\n"
                f"Machine: {where}.\n")

    def fresh(folder):
        if folder.exists():
            shutil.rmtree(folder)
        return folder

    written = {}
    if "paper" in sections:
        paper = fresh(results / "paper")
        run([bench, "--runs", args.runs, "--workers", args.workers, "--out", paper],
            stdout=subprocess.DEVNULL)
        speed, findings = paper_tables(load_records(paper), args.runs)
        written["paper"] = f"""## The paper benchmark

{stamp("paper")}
`physplan-bench --runs {args.runs} --workers {args.workers}` (the three paper scenes, the five
planners, 60 s a run, base seed 1, the paper's rules on); the report of this run was written to
`{shown(paper)}` (its index.html).
"Solved" counts runs whose controls, replayed from the start, reach the goal under the rules.
"Outside propagation" is the planners' own counters: planning time not spent propagating.

{speed}

In brackets, OMPL 1.5's medians for the same scenes: its own planners on its own ODE setup (the
paper's), 20 seeds, measured once and not regenerated here. That setup differs from physplan's
push world in its contact model and friction, so the ratio of the two medians compares whole
systems (planner, physics, contacts), not planners.

### Against the paper's findings

Pooled over the three scenes; action, power and smoothness over the solved runs, computed on
the re-simulated trajectory (metrics/README.md). Pairwise tests per scene are in the run's
summary.md.

{findings}
"""

    if "optimising" in sections:
        parts = []
        for objective, limit in OBJECTIVES:
            folder = fresh(results / f"optimising-{objective}")
            flags = ["--planners", ",".join(PLANNERS + ["sst"]), "--objective", objective,
                     "--runs", args.runs, "--time-limit", f"{limit:g}", "--workers", args.workers]
            run([bench, *flags, "--out", folder], stdout=subprocess.DEVNULL)
            parts.append(f"""### {objective.capitalize()}, {limit:g} s a run

`physplan-bench {" ".join(str(f) for f in flags)}`; the report (summary.md has the pairwise tests
and the cost at fixed times): `{shown(folder)}`.

{optimising_table(load_records(folder), objective, args.runs, folder / "summary.md")}
""")
        written["optimising"] = f"""## An optimising planner: SST on the paper's criteria

{stamp("optimising")}
SST minimises the objective for its whole time limit; the five paper planners stop at their
first solution. "Median best" is over every run, a failed run counted as infinite, each cost the
metric of the run's re-simulated solution. The goal: SST's median at most {COST_GOAL} x the best
median of the five on every scene, with at least 95 % of its runs solved.

""" + "\n".join(parts)

    if "scaling" in sections:
        parts = []
        FIGURES.mkdir(parents=True, exist_ok=True)
        for family, sizes in FAMILIES:
            folder = fresh(results / f"scaling-{family}")
            flags = ["--scenes", ",".join(f"{family}-{n}" for n in sizes),
                     "--planners", ",".join(SCALING_PLANNERS), "--runs", args.runs,
                     "--workers", args.workers]
            run([bench, *flags, "--out", folder], stdout=subprocess.DEVNULL)
            figure = FIGURES / f"scaling-{family}.svg"
            shutil.copyfile(folder / "figure_scaling.svg", figure)
            scaling, records = scaling_of(folder / "summary.md"), load_records(folder)
            parts.append(f"""### {family}-N

`physplan-bench {" ".join(str(f) for f in flags)}`; the report: `{shown(folder)}`.

{scaling}

{goal_lines(scaling, records, family, sizes)}

![median time against N on {family}-N]({os.path.relpath(figure, args.out.resolve().parent)})

Where the time went: the physics steps a run took against what one step cost, and the cubes in
motion per step (the records' valid_steps + invalid_steps, propagate_seconds and
moving_body_steps: the cubes ODE integrated, summed over planning's steps; each column the
median over all runs of the run's own figure).

{steps_table(records, family, sizes)}
""")
        written["scaling"] = f"""## Scaling with the number of cubes

{stamp("scaling")}
Two generated families in paper (a)'s room (bench/scenes/README.md): clutter-N fills the room
with N cubes, so the task itself changes with N (from N = 50 on no path is free, cubes must be
pushed); lane-N is the same room and cubes with a lane 30 wide kept clear from the start to the
goal, the same task at every N amid N cubes. N in the tables is the number of movable bodies
(0.9 x the cubes: a tenth are fixed).

""" + "\n".join(parts)

    if "micro" in sections:
        data = results / "micro.json"
        pin = ["taskset", "-c", str((os.cpu_count() or 1) - 1)] if shutil.which("taskset") else []
        micro_flags = [f"--benchmark_filter={args.micro_filter}", "--benchmark_repetitions=3",
                       "--benchmark_display_aggregates_only=true"]
        run([*pin, micro, *micro_flags, f"--benchmark_out={data}",
             "--benchmark_out_format=json"], stdout=subprocess.DEVNULL)
        micro_text = run([sys.executable, ROOT / "bench" / "micro" / "figures.py", data],
                         capture_output=True, text=True).stdout
        written["micro"] = f"""## Micro-benchmarks

{stamp("micro")}
`physplan-micro --benchmark_filter={args.micro_filter}`, 3 repetitions, pinned to one core;
medians of the CPU time (docs/benchmarking.md says what each benchmark times).

{tables_with_rows(micro_text).strip()}
"""

    page = """# Measured figures

Written by bench/results.py. Do not edit: run it again (all sections: about an hour on 2
cores; `--sections` measures some again and keeps the others). Each section names the command,
date and commit that measured it; docs/benchmarking.md says how to measure well.
"""
    for name in SECTIONS:
        body = written.get(name, kept.get(name))
        if body:
            page += f"\n<!-- section: {name} -->\n" + body.strip("\n") + "\n"
    args.out.write_text(page)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
