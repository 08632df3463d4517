#!/usr/bin/python3
"""Stability envelope of the coupled runs through build/bplbm (BENCHMARKS.md, "Stability envelope").

  stability.py [--quick] [--out DIR] [--bplbm BIN] [--only SWEEP]

Three sweeps (bench/stability.sh runs them after the cavity), each run for a fixed number of
steps, one CSV row per run and one JSON line (stdout and $BPLBM_JSONL) per sweep:
  density_ratio   bench/stability/in.grain_pair: a settling and a colliding pair of IMB discs
                  (D2Q9), rho_p/rho_f 0.5..10, target grain speeds up to lattice Ma 0.3, and at
                  Ma 0.1 the relaxation time tau (the edge moves with it);
  dem_timestep    bench/stability/in.dem_timestep: the bonded hydraulic-fracture sample without
                  damping or friction, the DEM step as a fraction of pair bpm/contact's
                  critical step, for the same physical time;
  injection_rate  examples/hydraulic_fracture/in.hydrofrac (the quick case of
                  bench/hydrofrac_quick.sh): the injection rate q and the pressure p_ramp
                  reached over t_ramp raised.
A run fails when LIGGGHTS stops with an ERROR (the message's limit is recorded) or when its
result breaks the sweep's own criterion (the constants below). Writes DIR/stability_SWEEP.csv.
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INPUTS = os.path.join(ROOT, "bench", "stability")
HYDROFRAC = os.path.join(ROOT, "examples", "hydraulic_fracture")
COLLIDE_GROWTH = 1.05   # nothing feeds a launched pair energy: a grain faster than 1.05 U is wrong
REST_FACTOR = 5.0       # see density_ratio: a light launched pair that does not come to rest
SETTLE_RUNAWAY = 3.0    # a settling grain faster than 3x its estimated terminal speed runs away
ENERGY_DRIFT = 0.05     # a free elastic packing: a mean energy drifting by more is not conserved
ENERGY_BLOWUP = 10.0    # E > 10 E0: the integration blew up
DENSITY_DEVIATION = 0.1  # borehole pressure / (rho c_s^2) above it: not weakly compressible


def emit(line):
    text = json.dumps(line, separators=(",", ":"))
    print(text, flush=True)
    if os.environ.get("BPLBM_JSONL"):
        with open(os.environ["BPLBM_JSONL"], "a") as f:
            f.write(text + "\n")


def bplbm(binary, script, variables, cwd):
    """Runs `binary -in script -var ...` in cwd (one thread); returns (exit status, screen text)."""
    args = [binary, "-in", script, "-log", "none"]
    for key, value in variables.items():
        args += ["-var", key, str(value)]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    done = subprocess.run(args, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, errors="replace", timeout=900)
    return done.returncode, done.stdout


def error_of(screen):
    """The LIGGGHTS ERROR line without its source location, or ''."""
    for line in screen.splitlines():
        if line.startswith("ERROR"):
            text = line[len("ERROR: "):] if line.startswith("ERROR: ") else line
            return re.sub(r" \([^()]*\.cpp:\d+\)$", "", text)
    return ""


def warnings_of(screen):
    return [line[len("WARNING: "):] for line in screen.splitlines() if line.startswith("WARNING: ")]


def limit_of(error):
    """Which limit an ERROR names, in a few words."""
    for pattern, name in ((r"speed exceeds ([\d.]+)", "lattice speed > {}"),
                          (r"density change [\d.e+-]+ exceeds ([\d.]+)", "density change > {}"),
                          (r"Mach number [\d.e+-]+ exceeds ([\d.]+)", "Mach > {}"),
                          (r"(NaN|nan|inf)", "non-finite value"),
                          (r"exceeds the critical time step", "dt > dt_crit"),
                          (r"lighter than the fluid", "rho_p/rho_f < 1 (setup)"),
                          (r"of the critical time step", "dt vs dt_crit (setup)"),
                          (r"rho c_s\^2", "source pressure vs rho c_s^2 (setup)")):
        m = re.search(pattern, error)
        if m:
            return name.format(*m.groups())
    return error[:60]


def thermo_rows(screen, columns):
    """Numeric rows of `columns` fields printed after a thermo header."""
    rows = []
    for line in screen.splitlines():
        fields = line.split()
        if len(fields) != columns:
            continue
        try:
            rows.append([float(x) for x in fields])
        except ValueError:
            pass
    return rows


# ------------------------------------------------------------------ density ratio

def density_ratio(args, work):
    quick = args.quick
    ratios = [0.5, 0.8, 0.9, 1.0, 2.0, 10.0] if quick else \
        [0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 1.0, 1.5, 2.0, 5.0, 10.0]
    machs = [0.05, 0.2, 0.3] if quick else [0.05, 0.1, 0.2, 0.3]
    taus = [0.55, 1.0, 2.5] if quick else [0.55, 1.0, 1.5, 2.5, 10.0]
    tau_ratios = [0.85, 0.9, 0.95, 1.0] if quick else [0.85, 0.9, 0.95, 1.0, 1.1]
    lb_steps = 1000 if quick else 3000
    # (a neutrally buoyant pair does not settle)
    runs = [("settle" if settle else "collide", r, ma, 0.7) for settle in (1, 0)
            for r in ratios for ma in machs if not (settle and r == 1.0)]
    runs += [("collide", r, 0.1, tau) for tau in taus for r in tau_ratios]
    rows = []
    for mode, ratio, ma, tau in runs:
        _, screen = bplbm(args.bplbm, os.path.join(INPUTS, "in.grain_pair"),
                               {"settle": int(mode == "settle"), "ratio": ratio, "ma": ma,
                                "tau": tau, "lb_steps": lb_steps}, work)
        speeds = thermo_rows(screen, 4)  # step, Ma of disc 1 and 2, largest fluid Ma
        after_start = [max(r[1], r[2]) for r in speeds[1:]]
        peak = max(after_start, default=float("nan")) / ma
        final = after_start[-1] / ma if after_start else float("nan")
        error = error_of(screen)
        limit = growth = ""
        if error:
            limit = limit_of(error)
        elif mode == "collide" and peak > COLLIDE_GROWTH:
            growth = f"grain speed {peak:.3g} U > {COLLIDE_GROWTH} U"
        elif mode == "settle" and peak > SETTLE_RUNAWAY:
            growth = f"grain speed {peak:.3g} U > {SETTLE_RUNAWAY} U"
        failed_at = ""
        m = re.search(r"LB step (\d+)", error)
        if m:
            failed_at = m.group(1)
        outcome = "stable" if not (error or growth) else ("guard" if error else "unphysical")
        rows.append({"mode": mode, "ratio": ratio, "target_mach": ma, "tau": tau,
                     "lb_steps": lb_steps, "outcome": outcome, "failed_at_lb_step": failed_at,
                     "limit_crossed": limit or growth, "peak_speed_over_U": f"{peak:.4g}",
                     "final_speed_over_U": f"{final:.4g}",
                     "peak_grain_mach": f"{max(after_start, default=float('nan')):.4g}",
                     "peak_fluid_mach": f"{max((r[3] for r in speeds), default=float('nan')):.4g}",
                     "message": error or growth,
                     "warnings": " | ".join(warnings_of(screen))})
        print(f"density_ratio {mode:7s} rho_p/rho_f {ratio:5g} Ma {ma:4g} tau {tau:5g}: "
              f"{outcome}{(' (' + (limit or growth) + ')') if outcome != 'stable' else ''}",
              flush=True)
    # A launched pair lighter than the fluid has less momentum than the pair of rho_p/rho_f = 1 at
    # the same tau and speed and comes to rest no later: one still moving at the end, faster than
    # REST_FACTOR times that pair, oscillates (energy from the coupling).
    rest = {(r["tau"], r["target_mach"]): float(r["final_speed_over_U"]) for r in rows
            if r["mode"] == "collide" and r["ratio"] == 1.0 and r["outcome"] == "stable"}
    for r in rows:
        reference = rest.get((r["tau"], r["target_mach"]))
        final = float(r["final_speed_over_U"])
        if r["mode"] == "collide" and r["ratio"] < 1.0 and r["outcome"] == "stable" and \
                reference is not None and final > REST_FACTOR * reference and final > 1e-3:
            r["outcome"] = "unphysical"
            r["limit_crossed"] = r["message"] = \
                f"not at rest: {final:.3g} U at the end, {final / reference:.3g}x the " \
                "rho_p/rho_f 1 pair"
            print(f"density_ratio collide rho_p/rho_f {r['ratio']:5g} Ma {r['target_mach']:4g} "
                  f"tau {r['tau']:5g}: unphysical ({r['limit_crossed']})", flush=True)
    # At target speeds up to Ma 0.1 the imposed speed itself cannot trip the fluid's Mach guard:
    # a failure there is the coupling's.
    slow = [r for r in rows if r["target_mach"] <= 0.1]
    failed = [r["ratio"] for r in slow if r["outcome"] != "stable"]
    stable_everywhere = [x for x in sorted({r["ratio"] for r in slow})
                         if all(r["outcome"] == "stable" for r in slow if r["ratio"] >= x)]
    return rows, {"case": "stability_density_ratio",
                  "quantity": "largest_failing_density_ratio_at_ma_le_0_1",
                  "value": max(failed, default=None),
                  "smallest_ratio_stable_above": min(stable_everywhere, default=None),
                  "taus": sorted({r["tau"] for r in rows}), "runs": len(rows),
                  "stable_runs": sum(r["outcome"] == "stable" for r in rows),
                  "failed_runs_at_ratio_ge_1": sum(r["outcome"] != "stable" and r["ratio"] >= 1
                                                   for r in rows),
                  "lb_steps": lb_steps}


# ------------------------------------------------------------------ DEM time step

def prepare_sample(args, work):
    path = os.path.join(work, "sample.restart")
    if not os.path.exists(path):
        status, screen = bplbm(args.bplbm, os.path.join(HYDROFRAC, "in.prepare"),
                               {"n_grains": 600}, work)
        if status != 0:
            sys.exit("stability.py: in.prepare failed:\n" + screen[-2000:])
    return path


def dem_timestep(args, work):
    sample = prepare_sample(args, work)
    fractions = [0.1, 0.3, 0.5, 0.7, 0.8, 0.85, 0.9, 0.99, 1.01] if args.quick else \
        [0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.82, 0.84, 0.86, 0.87, 0.88, 0.89,
         0.9, 0.95, 0.99, 1.01]
    duration = 1000 if args.quick else 4000  # in critical steps: the same physical time per run
    rows = []
    for fraction in fractions:
        steps = round(duration / fraction)
        _, screen = bplbm(args.bplbm, os.path.join(INPUTS, "in.dem_timestep"),
                               {"sample": sample, "fraction": fraction, "steps": steps,
                                "thermo_every": steps // 50}, work)
        m = re.search(r"critical time step sqrt\(m_min/k_max\) = ([\d.e+-]+)", screen)
        printed = float(m.group(1)) if m else float("nan")
        m = re.search(r"dem_timestep_setup dt_crit ([\d.e+-]+) dt ([\d.e+-]+)", screen)
        dt_crit, dt = (float(m.group(1)), float(m.group(2))) if m else (float("nan"),) * 2
        if m and abs(printed / dt_crit - 1) > 1e-4:
            sys.exit(f"stability.py: in.dem_timestep's dt_crit {dt_crit} differs from the "
                     f"pair's {printed}")
        rows9 = thermo_rows(screen, 9)  # step atoms ke erot pe E intact tensile shear
        energy = [r[5] for r in rows9]
        e0 = energy[0] if energy else float("nan")
        # fluctuation: the bounded O(dt^2) error of velocity Verlet; drift: the mean energy of the
        # last fifth of the run against the first fifth
        fluctuation = max((abs(e / e0 - 1) for e in energy), default=float("nan"))
        fifth = max(1, len(energy) // 5)
        drift = (sum(energy[-fifth:]) / sum(energy[:fifth]) - 1) if energy else float("nan")
        broken = rows9[-1][7] + rows9[-1][8] if rows9 else float("nan")
        lost = rows9[0][1] - rows9[-1][1] if rows9 else float("nan")
        error = error_of(screen)
        bad = ""
        if error:
            outcome, bad = "rejected" if not rows9 else "guard", limit_of(error)
        elif not all(math.isfinite(e) for e in energy) or max(energy) > ENERGY_BLOWUP * e0 or lost:
            outcome, bad = "blew up", f"E_max/E0 {max(energy) / e0:.3g}, {lost:g} grains lost"
        elif abs(drift) > ENERGY_DRIFT:
            outcome, bad = "drift", f"energy drift {drift:.3g}, beyond {ENERGY_DRIFT}"
        else:
            outcome = "stable"
        rows.append({"fraction": fraction, "dt": dt, "dt_crit": dt_crit, "steps": steps,
                     "outcome": outcome, "energy_fluctuation": f"{fluctuation:.4g}",
                     "energy_drift": f"{drift:.4g}", "bonds_broken": broken,
                     "grains_lost": lost, "limit_crossed": bad, "message": error,
                     "warnings": " | ".join(warnings_of(screen))})
        print(f"dem_timestep dt/dt_crit {fraction:5g}: {outcome} "
              f"(energy fluctuation {fluctuation:.3g}, "
              f"drift {drift:.3g}, "
              f"{broken:g} bonds broken){(' ' + bad) if bad else ''}", flush=True)
    good = [r["fraction"] for r in rows if r["outcome"] == "stable"]
    first_bad = [r["fraction"] for r in rows if r["outcome"] in ("drift", "blew up")]
    return rows, {"case": "stability_dem_timestep",
                  "quantity": "largest_stable_fraction_of_dt_crit",
                  "value": max(good, default=None),
                  "smallest_failing_fraction": min(first_bad, default=None),
                  "dt_crit": rows[0]["dt_crit"], "duration_in_dt_crit": duration,
                  "energy_drift_limit": ENERGY_DRIFT,
                  "grains": 600}


# ------------------------------------------------------------------ injection rate

def injection_rate(args, work):
    sample = prepare_sample(args, work)
    if args.quick:
        cases = [("rate", q, "", "") for q in (1e-3, 1e-2, 1e-1)]
        cases += [("ramp", "", p, t) for p, t in ((3000, 0.01), (3000, 1e-4), (20000, 0.01))]
    else:
        cases = [("rate", q, "", "") for q in (5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 1e-1)]
        cases += [("ramp", "", p, t) for p in (3000, 10000, 20000) for t in (0.01, 1e-3, 1e-4)]
    rows = []
    for kind, q, p_ramp, t_ramp in cases:
        run_dir = tempfile.mkdtemp(dir=work)
        variables = {"sample": sample, "t_confine": 0.04, "t_inject": 0.01, "out_every": 100000}
        variables.update({"q": q} if kind == "rate" else {"p_ramp": p_ramp, "t_ramp": t_ramp})
        started = time.time()
        _, screen = bplbm(args.bplbm, os.path.join(HYDROFRAC, "in.hydrofrac"), variables,
                          run_dir)
        m = re.search(r"rho_cs2 ([\d.e+-]+)", screen)
        rho_cs2 = float(m.group(1)) if m else float("nan")
        log = []
        breaks = os.path.join(run_dir, "breaks.txt")
        if os.path.exists(breaks):
            with open(breaks) as f:
                log = [[float(x) for x in line.split()] for line in f if line[0] != "#"]
        deviation = max((abs(r[7]) for r in log), default=float("nan"))
        p_peak = max((r[1] for r in log), default=float("nan"))
        broken = log[-1][4] + log[-1][5] if log else float("nan")
        error = error_of(screen)
        if error:
            outcome, bad = "guard" if log else "rejected", limit_of(error)
        elif deviation > DENSITY_DEVIATION:
            outcome, bad = "compressible", f"p/(rho c_s^2) {deviation:.3g} > {DENSITY_DEVIATION}"
        else:
            outcome, bad = "stable", ""
        pressure_rate = p_ramp / t_ramp if kind == "ramp" else float("nan")
        rows.append({"kind": kind, "q": q, "p_ramp": p_ramp, "t_ramp": t_ramp,
                     "pressure_rate": pressure_rate, "rho_cs2": rho_cs2,
                     "outcome": outcome, "peak_pressure": f"{p_peak:.5g}",
                     "peak_density_deviation": f"{deviation:.4g}", "bonds_broken": broken,
                     "limit_crossed": bad, "message": error,
                     "warnings": " | ".join(warnings_of(screen)),
                     "wall_s": f"{time.time() - started:.1f}"})
        label = f"q {q:g}" if kind == "rate" else f"p_ramp {p_ramp:g} over {t_ramp:g} s"
        print(f"injection_rate {label}: {outcome} "
              f"(peak p {p_peak:.4g} Pa = {deviation:.3g} rho c_s^2, "
              f"{broken:g} bonds broken){(' ' + bad) if bad else ''}", flush=True)
    rates = [r for r in rows if r["kind"] == "rate"]
    good = [r["q"] for r in rates if r["outcome"] == "stable"]
    bad_q = [r["q"] for r in rates if r["outcome"] != "stable"]
    return rows, {"case": "stability_injection_rate",
                  "quantity": "largest_weakly_compressible_rate", "value": max(good, default=None),
                  "smallest_failing_rate": min(bad_q, default=None),
                  "density_deviation_limit": DENSITY_DEVIATION, "rho_cs2": rows[0]["rho_cs2"],
                  "grains": 600, "t_inject": 0.01}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--out", default=os.path.join(ROOT, "build", "studies"))
    parser.add_argument("--bplbm", default=os.path.join(ROOT, "build", "bplbm"))
    parser.add_argument("--only", choices=("density_ratio", "dem_timestep", "injection_rate"))
    args = parser.parse_args()
    if not os.access(args.bplbm, os.X_OK):
        sys.exit(f"stability.py: {args.bplbm} not built (cmake --build build --target bplbm)")
    args.bplbm = os.path.abspath(args.bplbm)
    os.makedirs(args.out, exist_ok=True)
    command = "bench/stability.sh" + (" --quick" if args.quick else "")
    with tempfile.TemporaryDirectory() as work:
        for name, sweep in (("density_ratio", density_ratio), ("dem_timestep", dem_timestep),
                            ("injection_rate", injection_rate)):
            if args.only and args.only != name:
                continue
            started = time.time()
            rows, headline = sweep(args, work)
            with open(os.path.join(args.out, f"stability_{name}.csv.tmp"), "w", newline="") as f:
                writer = csv.DictWriter(f, fieldnames=list(rows[0]))
                writer.writeheader()
                writer.writerows(rows)
            os.replace(os.path.join(args.out, f"stability_{name}.csv.tmp"),
                       os.path.join(args.out, f"stability_{name}.csv"))
            headline.update({"wall_s": round(time.time() - started, 1), "command": command,
                             "quick": args.quick})
            emit(headline)
    print(f"stability.py: {args.out}/stability_{{density_ratio,dem_timestep,injection_rate}}.csv")


if __name__ == "__main__":
    main()
