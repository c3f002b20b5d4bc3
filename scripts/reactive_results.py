#!/usr/bin/env python3
"""The results table of the reactive swing-foot control (README): every paper scenario with the
method and each ablation, the robustness counts over seeded random tile fields (the issue's
20 fields, corner heights 0-3 cm), and, with --classes, counts per kind of terrain (single
ramps, flat steps, warped fields) that show which capability fails, and, with --slopes, sustained
sideways slopes and hills with and without ground following.

Usage: python3 scripts/reactive_results.py [--biped build/app/biped] [--fields 20] [--classes 8]
                                           [--noise-seeds 11-20] [--slopes] [--jobs 2]
                                           [--tuning-fields N] [--tuning-start 101]
                                           [--set K=V ...] [--out runs/results]
Prints Markdown tables. Each run is a real closed-loop `biped walk` (no plots, no log).
"""
import argparse, json, math, os, random, shutil, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

VARIANTS = [
    ("method", []),
    ("no swing_replan", ["controller.reactive.swing_replan=false"]),
    ("no phase_gains", ["controller.reactive.phase_gains=false"]),
    ("no update_timing", ["controller.reactive.update_timing=false"]),
    ("no replan at detection", ["controller.reactive.replan_on_contact=false"]),
]
SCENARIOS = ["paper_2cm", "paper_3cm", "early_contact", "late_contact", "slope_landing", "ramp_landing", "rough"]


EXTRA_SETS = []  # --set K=V: applied to every walk, before each variant's own settings


JOBS = [2]  # --jobs N: walks run at once


def walk(biped, scenario, sets, out):
    cmd = [biped, "walk", "--scenario", scenario, "--out", out, "--no-record", "--no-plots"]
    for s in EXTRA_SETS + list(sets):
        cmd += ["--set", s]
    run = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    path = os.path.join(out, "summary.json")
    if run.returncode not in (0, 1, 3) or not os.path.exists(path):  # 0 walked, 3 fell, 1 time ran out
        sys.exit("reactive_results.py: '%s' failed (exit %d): %s" % (" ".join(cmd), run.returncode, run.stderr.strip()[-500:]))
    with open(path) as f:
        return json.load(f)


def walk_all(biped, jobs):
    """Summaries of every (scenario, sets, out) walk, in order, JOBS[0] at a time."""
    with ThreadPoolExecutor(JOBS[0]) as ex:
        return list(ex.map(lambda j: walk(biped, *j), jobs))


def collision_row(summary):
    ev = summary["events"]
    hits = [e for e in ev if e["kind"] == "horizontal_contact"]
    if not hits:
        early = [e for e in ev if e["kind"] in ("early_landing", "late_landing")]
        kind = early[0]["kind"] + " at %.3f s" % early[0]["t_s"] if early else "-"
        return "-", "-", "-", kind
    hit = hits[0]
    foot = hit["foot"]
    lift = [e for e in ev if e["kind"] == "lift_off" and e["foot"] == foot and e["t_s"] <= hit["t_s"]][-1]
    land = [e for e in ev if e["kind"] == "landing" and e["foot"] == foot and e["t_s"] > hit["t_s"]]
    released = any(e["kind"] == "horizontal_release" and e["foot"] == foot and e.get("axis") == hit.get("axis")
                   and e["t_s"] > hit["t_s"]
                   and (not land or e["t_s"] < land[0]["t_s"]) for e in ev)
    err = "-"
    if land:
        err = "%.3f" % math.hypot(land[0]["position_m"][0] - lift["target_m"][0],
                                  land[0]["position_m"][1] - lift["target_m"][1])
    return "%.3f" % hit["t_s"], "yes" if released else "no", err, "%s foot" % foot


FIELD_ROWS = 11  # 0.3 m rows from x = 0.4 m to 3.7 m: the whole 12-step path (last footprints at 3.5 m)


def write_field(path, name, seed, tile_corners):
    """A FIELD_ROWS x 2 field of 0.3 m tiles from x = 0.4 m (the first row where the right foot's
    second swing hits it, as in paper_2cm) to past the end of a 12-step walk, so that every
    footprint is on the tiles; tile_corners(i, j) gives the corner heights of the tile in row i
    (along x) and column j (0: right, 1: left)."""
    lines = ["name: %s" % name, "duration_s: 16.0", "seed: %d" % seed, "terrain:", "  tiles:"]
    for i in range(FIELD_ROWS):
        for j, cy in enumerate((-0.15, 0.15)):
            lines.append("    - center_xy_m: [%.2f, %.2f]\n      size_m: 0.30\n      corner_heights_m: [%s]"
                         % (0.55 + 0.3 * i, cy, ", ".join(str(x) for x in tile_corners(i, j))))
    lines += ["walk:", "  steps: 12", "  step_lengths_m: [0.25, 0.25, 0.30]"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def height_map(seed, path):
    """A continuous reading of Fig. 8: random heights 0-3 cm at the vertices of a 0.3 m grid,
    shared by the tiles around them (no steps between tiles; only the field's edges are steps)."""
    rng = random.Random(seed)
    v = [[round(rng.uniform(0.0, 0.03), 4) for _ in range(3)] for _ in range(FIELD_ROWS + 1)]
    write_field(path, "height_map_%d" % seed, seed,
                lambda i, j: [v[i][j], v[i + 1][j], v[i + 1][j + 1], v[i][j + 1]])


def corners(kind, rng):
    """Corner heights of one 0.3 m tile of a field of the given kind."""
    if kind == "random":  # the fields: every corner 0-3 cm
        return [round(rng.uniform(0.0, 0.03), 4) for _ in range(4)]
    if kind == "steps_1cm" or kind == "steps_3cm":  # flat tiles, a step between tiles
        h = round(rng.uniform(0.0, 0.01 if kind == "steps_1cm" else 0.03), 4)
        return [h] * 4
    if kind == "warped_1.5cm":  # every corner 0-1.5 cm: slopes and folds, steps up to 1.5 cm
        return [round(rng.uniform(0.0, 0.015), 4) for _ in range(4)]
    raise ValueError(kind)


def random_field(seed, path, kind="random"):
    """A field whose every tile draws its own corners (corners())."""
    rng = random.Random(seed)
    write_field(path, "%s_%d" % (kind, seed), seed, lambda i, j: corners(kind, rng))


RAMPS = {"rising forward": [0, 1, 1, 0], "falling forward": [1, 0, 0, 1], "rising left": [0, 0, 1, 1],
         "rising right": [1, 1, 0, 0]}


def ramp(rise_m, shape, path):
    """One 0.26 m ramp tile under the left foot's second landing, the floor flat elsewhere."""
    lines = ["name: ramp", "duration_s: 9.0", "seed: 1", "terrain:", "  tiles:",
             "    - center_xy_m: [0.525, 0.105]\n      size_m: 0.26\n      corner_heights_m: [%s]"
             % ", ".join(str(rise_m * v) for v in RAMPS[shape]),
             "walk:", "  steps: 5", "  step_lengths_m: [0.25, 0.25, 0.30]"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


FOLDS = {"valley": [0, 1, 0, 1], "ridge": [1, 0, 1, 0]}


def fold(rise_m, shape, foot, path):
    """One 0.26 m tile folded along its (-x,-y)-(+x,+y) diagonal (a valley: that diagonal low and
    the other two corners rise_m high; a ridge: the reverse) under the left foot's second landing
    or the right foot's second, the floor flat elsewhere. A flat sole rests on two opposite
    corners of such a tile: the smallest terrain that no planar sole angle fits."""
    cx, cy = (0.525, 0.105) if foot == "left" else (0.775, -0.105)
    lines = ["name: fold", "duration_s: 9.0", "seed: 1", "terrain:", "  tiles:",
             "    - center_xy_m: [%g, %g]\n      size_m: 0.26\n      corner_heights_m: [%s]"
             % (cx, cy, ", ".join(str(rise_m * v) for v in FOLDS[shape])),
             "walk:", "  steps: 5", "  step_lengths_m: [0.25, 0.25, 0.30]"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def sustained(kind, rise_m, path):
    """Terrain under the whole walk (12 rows of 0.3 m tiles from x = 0.4 m, the vertices shared):
    "sideways": the ground falls rise_m per 0.3 m to the right, faded in from the floor over the
    first two rows; "hill": it rises rise_m per 0.3 m for six rows, then falls back to the floor."""
    def v(i, j):
        return rise_m * j * min(i / 2.0, 1.0) if kind == "sideways" else rise_m * min(i, 12 - i)
    lines = ["name: %s" % kind, "duration_s: 16.0", "seed: 1", "terrain:", "  tiles:"]
    for i in range(12):
        for j, cy in enumerate((-0.15, 0.15)):
            c = [v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)]
            lines.append("    - center_xy_m: [%.2f, %.2f]\n      size_m: 0.30\n      corner_heights_m: [%s]"
                         % (0.55 + 0.3 * i, cy, ", ".join("%.4f" % x for x in c)))
    lines += ["walk:", "  steps: 12", "  step_lengths_m: [0.25, 0.25, 0.30]"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def wilson(k, n, z=1.96):
    """The 95 % Wilson score interval of a rate of k successes in n trials."""
    p = k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return c - h, c + h


def fall_mode(s):
    """Where the tilt that ended in a fall started (the waist past 3 deg, summary.json
    fall.start) and the way it went over (fall.direction): sideways falls in single support split
    into over the stance foot's outer edge and toward the swinging foot."""
    d = s["fall"]["direction"]
    start = s["fall"]["start"]["phase"] if s["fall"]["start"] else "?"
    if d in ("forward", "backward"):
        return d
    if start.startswith("single support"):
        swing = "right" if "right swings" in start else "left"
        return "sideways in single support, " + ("toward the swinging foot" if d == swing else
                                                "over the stance foot's outer edge")
    return "sideways, started in " + start


def print_fall_modes(falls, what):
    """A table of falls by fall_mode(), with how many of them came after the walk's last step."""
    if not falls:
        return
    modes = {}
    for s in falls:
        m = modes.setdefault(fall_mode(s), [0, 0])
        m[0] += 1
        m[1] += 1 if s["fall"]["after_last_step"] else 0
    print()
    print("How %s went (summary.json `fall`):" % what)
    print()
    print("| fall | count | of which after the last step |")
    print("|---|---|---|")
    for mode, (n, after) in sorted(modes.items(), key=lambda kv: (-kv[1][0], kv[0])):
        print("| %s | %d | %d |" % (mode, n, after))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--biped", default="build/app/biped")
    ap.add_argument("--fields", type=int, default=20)
    ap.add_argument("--classes", type=int, default=0, help="fields per terrain kind (0: skip)")
    ap.add_argument("--noise-seeds", default="", metavar="A-B",
                    help="also walk every scenario with sensor noise at seeds A..B (default: skip)")
    ap.add_argument("--slopes", action="store_true",
                    help="also walk sustained sideways slopes and hills, with and without ground following")
    ap.add_argument("--tuning-fields", type=int, default=0, metavar="N",
                    help="also walk the random tile fields of seeds 101..100+N (the tuning seeds, kept apart "
                         "from the issue's 1..20) with the method and with the stance damping for every foot")
    ap.add_argument("--tuning-start", type=int, default=101, metavar="SEED",
                    help="first seed of --tuning-fields (default 101; 301 walks fields never used for tuning)")
    ap.add_argument("--jobs", type=int, default=2, help="walks run at once (default 2)")
    ap.add_argument("--set", action="append", default=[], metavar="K=V",
                    help="a parameter setting for every walk (e.g. controller.reactive.release_capture_gain=0)")
    ap.add_argument("--out", default="runs/results")
    a = ap.parse_args()
    EXTRA_SETS.extend(a.set)
    if a.tuning_start < 1:
        sys.exit("reactive_results.py: --tuning-start %d: expected a seed of at least 1" % a.tuning_start)
    if a.jobs < 1:
        sys.exit("reactive_results.py: --jobs %d: expected at least 1" % a.jobs)
    JOBS[0] = a.jobs
    os.makedirs(a.out, exist_ok=True)
    if not os.path.exists(a.biped):
        sys.exit("reactive_results.py: --biped %s: no such file (build first: bash scripts/build.sh)" % a.biped)
    # Walk a copy of the binary, so that a rebuild during the run cannot pull it away.
    copy = os.path.join(a.out, "biped")
    shutil.copy2(a.biped, copy)
    a.biped = copy
    print("| scenario | variant | first horizontal contact (s) | released | landing error (m) | note | "
          "swing-foot horizontal impulse (N s) | max tilt (deg) | fell |")
    print("|---|---|---|---|---|---|---|---|---|")
    rows = [(sc, name, sets) for sc in SCENARIOS for name, sets in VARIANTS]
    done = walk_all(a.biped, [("data/scenarios/%s.yaml" % sc, sets, os.path.join(a.out, sc, name.replace(" ", "_")))
                              for sc, name, sets in rows])
    for (sc, name, _), s in zip(rows, done):
        t, rel, err, note = collision_row(s)
        fell = "yes (%.2f s)" % s["fall_time_s"] if s["fell"] else "no"
        print("| %s | %s | %s | %s | %s | %s | %.1f | %.1f | %s |" % (sc, name, t, rel, err, note,
                                                            s["swing_horizontal_impulse_ns"], s["max_tilt_deg"], fell))
    if a.fields > 0:
        def no_falls(make, prefix):
            ok = {name: 0 for name, _ in VARIANTS}
            jobs, names = [], []
            for seed in range(1, a.fields + 1):
                path = os.path.join(a.out, "%s_%d.yaml" % (prefix, seed))
                make(seed, path)
                for name, sets in VARIANTS:
                    jobs.append((path, sets, os.path.join(a.out, "%s_%d" % (prefix, seed), name.replace(" ", "_"))))
                    names.append(name)
            for name, s in zip(names, walk_all(a.biped, jobs)):
                ok[name] += 0 if s["fell"] else 1
            return ok
        counts = no_falls(random_field, "random")
        smooth = no_falls(height_map, "height_map")
        print()
        print("Robustness: %d seeded random tile fields (corner heights 0-3 cm along the whole path), "
              "walks completed without a fall. Independent tiles: every tile draws its own four corners "
              "(steps up to 3 cm between tiles); height map: the tiles share their corners (a continuous "
              "surface, slopes up to 5.7 deg):" % a.fields)
        print()
        print("| variant | independent tiles | height map |")
        print("|---|---|---|")
        for name, _ in VARIANTS:
            print("| %s | %d / %d | %d / %d |" % (name, counts[name], a.fields, smooth[name], a.fields))
    if a.tuning_fields > 0:
        variants = [("method", []), ("stance damping for every foot", ["controller.reactive.off_plan_damping_nms_rad=0",
                                                         "controller.reactive.off_plan_tilt_rad=0"])]
        jobs, names = [], []
        first = a.tuning_start
        for seed in range(first, first + a.tuning_fields):
            path = os.path.join(a.out, "tuning_%d.yaml" % seed)
            random_field(seed, path)
            for name, sets in variants:
                jobs.append((path, sets, os.path.join(a.out, "tuning_%d" % seed, name.replace(" ", "_"))))
                names.append(name)
        ok = {name: 0 for name, _ in variants}
        falls = []
        for name, s in zip(names, walk_all(a.biped, jobs)):
            ok[name] += 0 if s["fell"] else 1
            if s["fell"] and name == "method":
                falls.append(s)
        print()
        print("%s (random tile fields of seeds %d-%d, drawn like the issue's), walks completed without a fall:"
              % ("Tuning fields" if first == 101 else "Fields", first, first + a.tuning_fields - 1))
        print()
        print("| variant | walked | per-field rate, 95 % Wilson interval |")
        print("|---|---|---|")
        for name, _ in variants:
            lo, hi = wilson(ok[name], a.tuning_fields)
            print("| %s | %d / %d | %.0f-%.0f %% |" % (name, ok[name], a.tuning_fields, 100 * lo, 100 * hi))
        print_fall_modes(falls, "the method's falls on the tuning fields")
    if a.noise_seeds:
        try:
            lo, hi = (int(v) for v in a.noise_seeds.split("-"))
            if lo > hi or lo < 0:
                raise ValueError
        except ValueError:
            sys.exit("reactive_results.py: --noise-seeds '%s' is not a range A-B of seeds (e.g. 11-20)" % a.noise_seeds)
        seeds = range(lo, hi + 1)
        print()
        print("With sensor noise (`--set sim.sensor_noise=true --set seed=N`, N = %d-%d), walks completed "
              "without a fall by the method:" % (lo, hi))
        print()
        print("| scenario | walked | falls at seeds |")
        print("|---|---|---|")
        for sc in SCENARIOS:
            fell = []
            done = walk_all(a.biped, [("data/scenarios/%s.yaml" % sc, ["sim.sensor_noise=true", "seed=%d" % seed],
                                       os.path.join(a.out, "noise", "%s_%d" % (sc, seed))) for seed in seeds])
            for seed, s in zip(seeds, done):
                if s["fell"]:
                    fell.append("%d (%.2f s)" % (seed, s["fall_time_s"]))
            print("| %s | %d / %d | %s |" % (sc, len(seeds) - len(fell), len(seeds), ", ".join(fell) or "-"))
    if a.slopes:
        print()
        print("Sustained slopes under the whole walk (sideways: the ground falls to the right; hill: up six "
              "rows of tiles, then down), walked or fell, with the method's ground following and without it "
              "(`controller.stabilizer.ground_follow_gain_1_s=0`):")
        print()
        print("| terrain | method | without ground following |")
        print("|---|---|---|")
        follow = [("method", []), ("no ground following", ["controller.stabilizer.ground_follow_gain_1_s=0"])]
        rows, jobs = [], []
        for kind in ("sideways", "hill"):
            for rise in (0.005, 0.01, 0.015):
                path = os.path.join(a.out, "%s_%g.yaml" % (kind, rise))
                sustained(kind, rise, path)
                rows.append((kind, rise))
                jobs += [(path, sets, os.path.join(a.out, "%s_%g" % (kind, rise), n.replace(" ", "_"))) for n, sets in follow]
        done = walk_all(a.biped, jobs)
        for i, (kind, rise) in enumerate(rows):
            cells = ["fell (%.2f s)" % s["fall_time_s"] if s["fell"] else "walked (tilt %.1f deg)" % s["max_tilt_deg"]
                     for s in done[2 * i:2 * i + 2]]
            print("| %s %.1f deg (%g cm per 0.3 m) | %s | %s |" % (kind, math.degrees(math.atan(rise / 0.3)), rise * 100,
                                                                cells[0], cells[1]))
    if a.classes > 0:
        print()
        print("By kind of terrain, walks completed without a fall (method / no phase_gains):")
        print()
        print("| terrain | method | no phase_gains |")
        print("|---|---|---|")
        base = [("method", []), ("no phase_gains", ["controller.reactive.phase_gains=false"])]

        def count(paths, tag):
            """Walks of every path with each of base's variants completed without a fall."""
            jobs, names = [], []
            for path in paths:
                stem = os.path.splitext(os.path.basename(path))[0]
                for n, sets in base:
                    jobs.append((path, sets, os.path.join(a.out, tag, stem, n.replace(" ", "_"))))
                    names.append(n)
            ok = {n: 0 for n, _ in base}
            for n, s in zip(names, walk_all(a.biped, jobs)):
                ok[n] += 0 if s["fell"] else 1
            return ok
        for rise in (0.01, 0.02):
            paths = []
            for shape in RAMPS:
                paths.append(os.path.join(a.out, "ramp_%g_%s.yaml" % (rise, shape.replace(" ", "_"))))
                ramp(rise, shape, paths[-1])
            ok = count(paths, "ramp")
            print("| one ramp of %g cm under a landing (4 directions) | %d / 4 | %d / 4 |"
                  % (rise * 100, ok["method"], ok["no phase_gains"]))
        for rise in (0.01, 0.02, 0.03):
            paths = []
            for shape in FOLDS:
                for foot in ("left", "right"):
                    paths.append(os.path.join(a.out, "fold_%g_%s_%s.yaml" % (rise, shape, foot)))
                    fold(rise, shape, foot, paths[-1])
            ok = count(paths, "fold")
            print("| one folded tile of %g cm under a landing (valley, ridge; either foot) | %d / 4 | %d / 4 |"
                  % (rise * 100, ok["method"], ok["no phase_gains"]))
        for kind in ("steps_1cm", "steps_3cm", "warped_1.5cm", "random"):
            paths = []
            for seed in range(1, a.classes + 1):
                paths.append(os.path.join(a.out, "%s_%d.yaml" % (kind, seed)))
                random_field(seed, paths[-1], kind)
            ok = count(paths, kind)
            print("| field: %s | %d / %d | %d / %d |" % (kind, ok["method"], a.classes, ok["no phase_gains"], a.classes))

if __name__ == "__main__":
    sys.exit(main())
