#!/usr/bin/env python3
"""Writes the plant families of the out-of-sample evaluation (docs/evaluation.md).

    scripts/generate-plant-family.py          # rewrites app/evaluation/plants-*.json

Latin hypercube sampling: every varied parameter is cut into as many equal strata as there
are plants and each stratum is used once, so a family covers each range evenly. The tuning
and the evaluation family come from different seeds, so no plant is in both (checked below).
A plant that could not hold the heaviest load of the scenarios (full supply on the raising
muscle at +32 deg against gravity plus 2 N*m of disturbance, with a 15 % margin) gets a
wider muscle bore: a machine builder sizes the muscles for the limb. Deterministic.
"""
import json
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "app", "evaluation")

# Reference values the family scales (sim/PlantParameters.cpp).
REF_VISCOUS = 0.2
REF_COULOMB = 0.3
PULLEY = 0.043
REST_LENGTH = 0.3
PRE_CONTRACTION = 0.1
K0, K1 = 100.0, 20.0

RANGES = {
    "valve_time_constant_s": (0.010, 0.050),
    "valve_dead_time_s": (0.001, 0.008),
    "link_mass_kg": (0.5, 4.0),
    "friction_scale": (0.0, 4.0),
    "angle_adc_bits": (12, 16),
    "supply_pressure_bar": (4.0, 6.0),
    "muscle_braid_angle_deg": (18.0, 23.0),
    "muscle_end_correction": (1.3, 1.6),
    "muscle_inner_radius_m": (0.0045, 0.0065),
    "link_com_distance_m": (0.15, 0.25),
    "valve_rate_limit_bar_per_s": (25.0, 60.0),
}


def tension(p_bar, eps, r0, alpha_deg, k):
    alpha = math.radians(alpha_deg)
    a = 3.0 / math.tan(alpha) ** 2
    b = 1.0 / math.sin(alpha) ** 2
    bracket = a * (1.0 - k * eps) ** 2 - b
    if bracket <= 0.0 or k * eps >= 1.0:
        return 0.0
    force = math.pi * r0 * r0 * p_bar * 1e5 * bracket
    return max(0.0, force - (K0 + K1 * p_bar) * REST_LENGTH * eps)


def upward_margin(plant, r0):
    theta = math.radians(32.0)
    eps_a = PRE_CONTRACTION + PULLEY * theta / REST_LENGTH
    up = PULLEY * tension(plant["supply_pressure_bar"], eps_a, r0,
                          plant["muscle_braid_angle_deg"], plant["muscle_end_correction"])
    need = (plant["link_mass_kg"] * 9.81 * plant["link_com_distance_m"] * math.cos(theta)
            + plant["coulomb_friction_nm"] + 2.0)
    return up / need


def family(prefix, count, seed):
    rng = random.Random(seed)
    columns = {}
    for name, (low, high) in RANGES.items():
        strata = list(range(count))
        rng.shuffle(strata)
        columns[name] = [low + (high - low) * (s + rng.random()) / count for s in strata]
    plants = []
    for i in range(count):
        v = {name: columns[name][i] for name in RANGES}
        f = v.pop("friction_scale")
        p = {
            "valve_time_constant_s": round(v["valve_time_constant_s"], 4),
            "valve_dead_time_s": round(v["valve_dead_time_s"], 4),
            "valve_rate_limit_bar_per_s": round(v["valve_rate_limit_bar_per_s"], 1),
            "link_mass_kg": round(v["link_mass_kg"], 3),
            "link_com_distance_m": round(v["link_com_distance_m"], 3),
            "viscous_friction_nm_s_per_rad": round(REF_VISCOUS * f, 4),
            "coulomb_friction_nm": round(REF_COULOMB * f, 4),
            "angle_adc_bits": int(round(v["angle_adc_bits"])),
            "supply_pressure_bar": round(v["supply_pressure_bar"], 3),
            "muscle_braid_angle_deg": round(v["muscle_braid_angle_deg"], 2),
            "muscle_end_correction": round(v["muscle_end_correction"], 3),
        }
        r0 = v["muscle_inner_radius_m"]
        while upward_margin(p, r0) < 1.15:
            r0 *= 1.02
        p["muscle_inner_radius_m"] = round(r0, 5)
        plants.append({
            "name": "%s%02d" % (prefix, i + 1),
            "description": "friction x%.2f, %d-bit angle, muscle bore %.1f mm" % (
                f, p["angle_adc_bits"], 2000.0 * p["muscle_inner_radius_m"]),
            "parameters": p,
        })
    return plants


def write(path, description, plants):
    with open(path, "w") as out:
        json.dump({"description": description, "plants": plants}, out, indent=2)
        out.write("\n")


def main():
    tuning = family("T", 16, 20261217)
    evaluation = family("E", 24, 917)
    # Drawn after the identification's settings were fixed on the other two (docs/
    # commissioning.md): its out-of-sample check. Not used by the controller evaluation.
    holdout = family("H", 24, 20261218)
    seen = {json.dumps(p["parameters"], sort_keys=True) for p in tuning}
    assert not any(json.dumps(p["parameters"], sort_keys=True) in seen for p in evaluation)
    seen |= {json.dumps(p["parameters"], sort_keys=True) for p in evaluation}
    assert not any(json.dumps(p["parameters"], sort_keys=True) in seen for p in holdout)
    write(os.path.join(OUT, "plants-tuning.json"),
          "TUNING family: 16 plants, Latin hypercube over valve lag, dead time, flow limit, limb "
          "mass and lever, friction, angle resolution, supply and muscle; gains may be tuned on "
          "these. Written by scripts/generate-plant-family.py.", tuning)
    write(os.path.join(OUT, "plants-evaluation.json"),
          "EVALUATION family (out-of-sample): 24 plants drawn like the tuning family with another "
          "seed; never tune on these. Written by scripts/generate-plant-family.py.", evaluation)
    write(os.path.join(OUT, "plants-identification-holdout.json"),
          "IDENTIFICATION HOLD-OUT family: 24 plants drawn like the others with a third seed, after "
          "the identification's settings were chosen on the tuning and evaluation families; "
          "the out-of-sample check of the identification (docs/commissioning.md). Written by "
          "scripts/generate-plant-family.py.", holdout)


if __name__ == "__main__":
    main()
