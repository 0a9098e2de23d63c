#!/usr/bin/env python3
"""Regenerates docs/results.md from `softcpm-cli evaluate` runs (docs/evaluation.md).

    scripts/evaluation-results.py [--cli build/default/app/softcpm-cli] [--work /tmp/softcpm-eval]

Runs, with the shipped default gains and again after identification and tuning on each
plant (`--commission`):
  in-sample:      tuning plants x tuning scenarios
  out-of-sample:  evaluation plants x evaluation scenarios
with the ablations of the ASTFC (Fourier term, fuzzy term, integral surface, learning
low-pass off; the paper's law with the robust and with the former reference-plant gains)
beside the PID and both FSMC forms; then the reference plant with the paper-like
disturbance, and the identification figures of every plant. Rewrites docs/results.md from its
"## Tables" line on; the text above that line is written by hand from the tables. Deterministic: the same
build gives the same file.
"""
import argparse
import json
import os
import subprocess

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

CONTROLLERS = [
    ("ASTFC", "ASTFC (robust defaults)"),
    ("ASTFC:fa_gain_per_s=0", "ASTFC, Fourier term off"),
    ("ASTFC:fuzzy_gain_per_s2=0", "ASTFC, fuzzy term off"),
    ("ASTFC:integral_gain_per_s2=0", "ASTFC, integral surface off"),
    ("ASTFC:fa_max_frequency_hz=0", "ASTFC, learning low-pass off"),
    ("ASTFC:mode=0", "ASTFC, paper's law (mode 0), robust gains"),
    ("ASTFC:mode=0:nominal_gain_deg_per_s2_per_bar=3327:fuzzy_gain_per_s2=20",
     "ASTFC, paper's law, reference-plant gains (the former defaults)"),
    ("PID", "PID"),
    ("FSMC", "FSMC, positional (paper eq. 16)"),
    ("FSMC:incremental_gain_per_s=INCREMENTAL", "FSMC, incremental"),
]

# After identification and tuning on each plant (--commission): every controller runs the
# gains tuned for its plant.
COMMISSIONED = [
    ("ASTFC", "ASTFC, tuned"),
    ("ASTFC:fa_gain_per_s=0", "ASTFC, tuned, Fourier term off"),
    ("ASTFC:fuzzy_gain_per_s2=0", "ASTFC, tuned, fuzzy term off"),
    ("ASTFC:valve_lead_time_s=0", "ASTFC, tuned, valve lead off"),
    ("PID", "PID, tuned"),
    ("FSMC", "FSMC positional, tuned"),
    ("FSMC:incremental_gain_per_s=INCREMENTAL", "FSMC incremental, tuned"),
]


MARKER = "## Tables\n"


def run(cli, work, name, plants, scenarios, controllers, commission):
    out = os.path.join(work, name)
    cmd = [cli, "evaluate", "--plants", plants, "--scenarios", scenarios, "--out", out,
           "--controllers", ",".join(controllers), "--threads", "2"]
    if commission:
        cmd.append("--commission")
    subprocess.run(cmd, check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "evaluation.json")) as f:
        shown = ["OUT" if a == out else a.replace(work, "WORK") for a in cmd[1:]]
        return " ".join(shown), json.load(f)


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
    commissioned = [c.replace("INCREMENTAL", args.incremental_gain) for c, _ in COMMISSIONED]
    tuned_labels = {c.replace("INCREMENTAL", args.incremental_gain): l for c, l in COMMISSIONED}
    ev = "app/evaluation/"
    sets = [
        ("in-sample", ev + "plants-tuning.json", ev + "scenarios-tuning"),
        ("out-of-sample", ev + "plants-evaluation.json", ev + "scenarios-evaluation"),
    ]
    sections = []
    commissioning = []
    for commission, title, chosen, names in (
            (False, "shipped default gains", controllers, labels),
            (True, "after identification and tuning on each plant", commissioned,
             tuned_labels)):
        for name, plants, scenarios in sets:
            command, result = run(args.cli, args.work,
                                  name + ("-commissioned" if commission else "-defaults"),
                                  plants, scenarios, chosen, commission)
            sections.append("### %s, %s\n\n%d plants x %d scenarios per controller.\n\n"
                            "```sh\nsoftcpm-cli %s\n```\n\n%s\n" % (
                                name.capitalize(), title, len(result["plants"]),
                                len(result["scenarios"]), command,
                                table(result["summary"], names)))
            if commission:
                commissioning.append((name, result["commissioning"]))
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
    rows = ["| controller | p-p (%) | lag (deg) | RMS (deg) | max (deg) | ripple (bar) |",
            "|---|---|---|---|---|---|"]
    commands = []
    for commission, chosen, names in ((False, controllers, labels),
                                      (True, commissioned, tuned_labels)):
        command, result = run(args.cli, args.work,
                              "reference" + ("-commissioned" if commission else ""), reference,
                              scenario_dir, chosen, commission)
        commands.append(command)
        for c in result["cases"]:
            a = c["after_learning"]
            rows.append("| %s | %s | %s | %s | %s | %s |" % (
                names.get(c["controller"], c["controller"]), num(a["peak_to_peak_error_pct"], 3),
                num(a["phase_lag_deg"], 4), num(a["rms_error_deg"], 3),
                num(a["max_abs_error_deg"], 3), num(c["command_ripple_bar"], 3)))
    ident = ["| set | plant | identified | tau (ms) | true | D (ms) | true | b | true | b error % |"
             " ASTFC PM (deg) | ASTFC crossover (Hz) | note |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, plants in commissioning:
        for c in plants:
            t, d, b = (c["valve_time_constant_s"], c["valve_dead_time_s"],
                       c["b_deg_per_s2_per_bar"])
            astfc = c["tuned"].get("ASTFC", {})
            err = (100.0 * (b["identified"] - b["true"]) / b["true"]
                   if c["identified"] and b["identified"] is not None else None)
            ident.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                name, c["plant"], "yes" if c["identified"] else "no",
                num(None if t["identified"] is None or not c["identified"] else 1e3 * t["identified"], 1),
                num(1e3 * t["true"], 1),
                num(None if d["identified"] is None or not c["identified"] else 1e3 * d["identified"], 2),
                num(1e3 * d["true"], 2),
                num(b["identified"] if c["identified"] else None, 0), num(b["true"], 0),
                num(err, 1), num(astfc.get("phase_margin_deg"), 1),
                num(astfc.get("crossover_hz"), 2), c["message"].replace("|", "/")))
    # Everything above the marker is written by hand from the tables and kept.
    path = os.path.join(ROOT, "docs/results.md")
    with open(path) as f:
        head = f.read().split(MARKER)[0]
    with open(path, "w") as f:
        f.write(head + MARKER + "\n")
        f.write("\n".join(sections))
        f.write("\n### Reference plant, paper-like disturbance (app/scenarios/"
                "paper-disturbance-astfc.json, cycles from 30 s on)\n\n```sh\nsoftcpm-cli %s\n"
                "softcpm-cli %s\n```\n\n%s\n" % (commands[0], commands[1], "\n".join(rows)))
        f.write("\n### Identification on each plant (`--commission`)\n\n"
                "The identification run of `softcpm-cli identify --device sim` on every plant, "
                "against the simulator's truth, and the ASTFC's predicted margins after "
                "tuning. A plant that is not identified runs the default gains.\n\n%s\n"
                % "\n".join(ident))


if __name__ == "__main__":
    main()
