#!/usr/bin/env python3
"""The results table of the reactive swing-foot control (README): every paper scenario with the
method and each ablation, plus the robustness counts over seeded random tile fields.

Usage: python3 scripts/reactive_results.py [--biped build/app/biped] [--fields 20] [--out runs/results]
Prints a Markdown table. Each run is a real closed-loop `biped walk` (no plots, no log).
"""
import argparse, json, math, os, random, subprocess, sys

VARIANTS = [
    ("method", []),
    ("no swing_replan", ["controller.reactive.swing_replan=false"]),
    ("no phase_gains", ["controller.reactive.phase_gains=false"]),
    ("no update_timing", ["controller.reactive.update_timing=false"]),
]
SCENARIOS = ["paper_2cm", "paper_3cm", "early_contact", "late_contact", "rough"]


def walk(biped, scenario, sets, out):
    cmd = [biped, "walk", "--scenario", scenario, "--out", out, "--no-record", "--no-plots"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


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


def random_field(seed, path):
    rng = random.Random(seed)
    lines = ["name: random_%d" % seed, "duration_s: 16.0", "seed: %d" % seed, "terrain:", "  tiles:"]
    for i in range(10):
        for cy in (-0.15, 0.15):
            c = [round(rng.uniform(0.0, 0.03), 4) for _ in range(4)]
            lines.append("    - center_xy_m: [%.2f, %.2f]\n      size_m: 0.30\n      corner_heights_m: [%s]"
                         % (0.55 + 0.3 * i, cy, ", ".join(str(v) for v in c)))
    lines += ["walk:", "  steps: 12", "  step_lengths_m: [0.25, 0.25, 0.30]"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--biped", default="build/app/biped")
    ap.add_argument("--fields", type=int, default=20)
    ap.add_argument("--out", default="runs/results")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    print("| scenario | variant | first horizontal contact (s) | released | landing error (m) | note | fell |")
    print("|---|---|---|---|---|---|---|")
    for sc in SCENARIOS:
        for name, sets in VARIANTS:
            s = walk(a.biped, "data/scenarios/%s.yaml" % sc, sets, os.path.join(a.out, sc, name.replace(" ", "_")))
            t, rel, err, note = collision_row(s)
            fell = "yes (%.2f s)" % s["fall_time_s"] if s["fell"] else "no"
            print("| %s | %s | %s | %s | %s | %s | %s |" % (sc, name, t, rel, err, note, fell))
    if a.fields > 0:
        counts = {name: 0 for name, _ in VARIANTS}
        for seed in range(1, a.fields + 1):
            path = os.path.join(a.out, "random_%d.yaml" % seed)
            random_field(seed, path)
            for name, sets in VARIANTS:
                s = walk(a.biped, path, sets, os.path.join(a.out, "random_%d" % seed, name.replace(" ", "_")))
                counts[name] += 0 if s["fell"] else 1
        print()
        print("Robustness: %d seeded random tile fields (corner heights 0-3 cm along the whole path), "
              "walks completed without a fall:" % a.fields)
        print()
        print("| variant | no fall |")
        print("|---|---|")
        for name, _ in VARIANTS:
            print("| %s | %d / %d |" % (name, counts[name], a.fields))


if __name__ == "__main__":
    sys.exit(main())
