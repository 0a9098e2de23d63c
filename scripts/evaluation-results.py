#!/usr/bin/env python3
"""Regenerates docs/results.md from `softcpm-cli evaluate` runs (docs/evaluation.md).

    scripts/evaluation-results.py [--cli build/default/app/softcpm-cli] [--work /tmp/softcpm-eval]

Runs, with the shipped default gains:
  in-sample:      tuning plants x tuning scenarios
  out-of-sample:  evaluation plants x evaluation scenarios
with the ablations of the ASTFC (Fourier term off, fuzzy term off, the paper's mode 0, the
integral surface and learning lead on) beside the PID and both FSMC forms; then the
reference plant with the paper-like disturbance. Rewrites docs/results.md from its
"## Tables" line on; the text above that line is written by hand from the tables. Deterministic: the same
build gives the same file.
"""
import argparse
import json
import os
import subprocess

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

CONTROLLERS = [
    ("ASTFC", "ASTFC (extended, defaults)"),
    ("ASTFC:fa_gain_per_s=0", "ASTFC, Fourier term off"),
    ("ASTFC:fuzzy_gain_per_s2=0", "ASTFC, fuzzy term off"),
    ("ASTFC:mode=0", "ASTFC, paper mode (mode 0)"),
    ("ASTFC:integral_gain_per_s2=300", "ASTFC + integral surface (sigma_i = 300)"),
    ("ASTFC:integral_gain_per_s2=300:fa_phase_lead_s=0.03",
     "ASTFC + integral surface + learning lead 30 ms"),
    ("PID", "PID"),
    ("FSMC", "FSMC, positional (paper eq. 16)"),
    ("FSMC:incremental_gain_per_s=INCREMENTAL", "FSMC, incremental"),
]


MARKER = "## Tables\n"


def run(cli, work, name, plants, scenarios, controllers, scale):
    out = os.path.join(work, name)
    cmd = [cli, "evaluate", "--plants", plants, "--scenarios", scenarios, "--out", out,
           "--controllers", ",".join(controllers)]
    subprocess.run(cmd, check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "evaluation.json")) as f:
        return " ".join(cmd[1:]).replace(out, "OUT").replace(work, "WORK"), json.load(f)


def pct(count, total):
    return "%d/%d (%.0f %%)" % (count, total, 100.0 * count / total) if total else "-"


def num(v, digits):
    return "-" if v is None else ("%." + str(digits) + "f") % v


def table(summary, labels):
    rows = ["| controller | p-p <= 0.5 % | abs(lag) <= 0.1 deg | both | RMS <= PID's | diverged | "
            "limit cycles | median p-p (%) | median lag (deg) | median RMS (deg) | "
            "median RMS from t = 0 (deg) | median max (deg) | worst max (deg) |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in summary:
        n = s["cases"]
        rows.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            labels.get(s["controller"], s["controller"]), pct(s["peak_to_peak_within_0_5_pct"], n),
            pct(s["lag_within_0_1_deg"], n), pct(s["both_within"], n),
            pct(s["rms_at_or_below_pid"], s["pid_compared"]), pct(s["diverged"], n),
            pct(s["limit_cycles"], n), num(s["median_peak_to_peak_error_pct"], 3),
            num(s["median_phase_lag_deg"], 4), num(s["median_rms_error_deg"], 3),
            num(s["median_rms_error_from_start_deg"], 3), num(s["median_max_abs_error_deg"], 3),
            num(s["worst_max_abs_error_deg"], 2)))
    return "\n".join(rows)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", default=os.path.join(ROOT, "build/default/app/softcpm-cli"))
    parser.add_argument("--work", default="/tmp/softcpm-eval")
    parser.add_argument("--incremental-gain", default="5")
    args = parser.parse_args()
    controllers = [c.replace("INCREMENTAL", args.incremental_gain) for c, _ in CONTROLLERS]
    labels = {c.replace("INCREMENTAL", args.incremental_gain): l for c, l in CONTROLLERS}
    ev = "app/evaluation/"
    sets = [
        ("in-sample", ev + "plants-tuning.json", ev + "scenarios-tuning"),
        ("out-of-sample", ev + "plants-evaluation.json", ev + "scenarios-evaluation"),
    ]
    sections = []
    for scale, title in (("no", "shipped default gains"),):
        for name, plants, scenarios in sets:
            command, result = run(args.cli, args.work, name + "-" + scale, plants, scenarios,
                                  controllers, scale)
            sections.append("### %s, %s\n\n%d plants x %d scenarios per controller.\n\n"
                             "```sh\nsoftcpm-cli %s\n```\n\n%s\n" % (
                                 name.capitalize(), title, len(result["plants"]),
                                 len(result["scenarios"]), command,
                                 table(result["summary"], labels)))
    # The reference plant with the paper-like disturbance (tuning scenario t1).
    reference = os.path.join(args.work, "reference-plant.json")
    os.makedirs(args.work, exist_ok=True)
    with open(reference, "w") as f:
        json.dump({"plants": [{"name": "reference", "parameters": {}}]}, f)
    scenario_dir = os.path.join(args.work, "paper-scenario")
    os.makedirs(scenario_dir, exist_ok=True)
    with open(os.path.join(ROOT, "app/scenarios/paper-disturbance-astfc.json")) as f:
        paper = json.load(f)
    with open(os.path.join(scenario_dir, "paper-disturbance.json"), "w") as f:
        json.dump(paper, f)
    command, result = run(args.cli, args.work, "reference", reference, scenario_dir,
                          controllers, "no")
    rows = ["| controller | p-p (%) | lag (deg) | RMS (deg) | max (deg) | ripple (bar) |",
            "|---|---|---|---|---|---|"]
    for c in result["cases"]:
        a = c["after_learning"]
        rows.append("| %s | %s | %s | %s | %s | %s |" % (
            labels.get(c["controller"], c["controller"]), num(a["peak_to_peak_error_pct"], 3),
            num(a["phase_lag_deg"], 4), num(a["rms_error_deg"], 3),
            num(a["max_abs_error_deg"], 3), num(c["command_ripple_bar"], 3)))
    # Everything above the marker is written by hand from the tables and kept.
    path = os.path.join(ROOT, "docs/results.md")
    with open(path) as f:
        head = f.read().split(MARKER)[0]
    with open(path, "w") as f:
        f.write(head + MARKER + "\n")
        f.write("\n".join(sections))
        f.write("\n### Reference plant, paper-like disturbance (app/scenarios/"
                "paper-disturbance-astfc.json, cycles from 30 s on)\n\n```sh\nsoftcpm-cli %s\n"
                "```\n\n%s\n" % (command, "\n".join(rows)))


if __name__ == "__main__":
    main()
