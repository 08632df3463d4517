#!/usr/bin/python3
"""Plots and Markdown tables of the study benchmarks from their CSV files.

  plot_studies.py accuracy_vs_time DIR   DIR/accuracy_vs_time.csv -> accuracy_vs_time.png, .md
                                         (and _discs.png, .md); DIR/accuracy_vs_time_hydrofrac.csv
                                         -> accuracy_vs_time_hydrofrac.png, .md
  plot_studies.py stability DIR          DIR/stability.csv, stability_runs.csv -> stability.png, .md
  plot_studies.py stability_coupled DIR  DIR/stability_SWEEP.csv of bench/stability.py (SWEEP:
                                         density_ratio, dem_timestep, injection_rate) -> a .png
                                         and a .md per sweep

Needs python3-matplotlib (scripts/install_deps.sh).
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FLOW_TITLES = {"taylor_green_2d": "Taylor-Green 2D (D2Q9)", "abc_3d": "ABC flow 3D (D3Q19)",
               "schaefer_turek_2d1": "Schaefer-Turek 2D-1 (D2Q9, IMB; B1/B2 weighting)"}
ERROR_LABELS = {"schaefer_turek_2d1": "relative cD error (steady state)"}
TIME_LABELS = {"schaefer_turek_2d1": "wall time of the run [s] (one thread)"}
STEPS_TIME_LABEL = "wall time of the steps [s] (best of <= 5, one thread)"
TARGETS = (0.01, 0.05)


def write_whole(path, write):
    """Writes a file whole or not at all: `write(tmp_path)` then a rename."""
    tmp = f"{path}.tmp"
    write(tmp)
    os.replace(tmp, path)


def write_text(path, text):
    def write(tmp):
        with open(tmp, "w") as f:
            f.write(text)
    write_whole(path, write)


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def setting(row):
    return f"{row['collision']} {row['variant']} tau {row['tau']}"


def pareto_front(rows):
    """Runs no other run beats in both wall time and error, by increasing wall time."""
    front, best = [], float("inf")
    rows = [r for r in rows if r["error"] != "nan"]  # runs the guard stopped
    for r in sorted(rows, key=lambda r: (float(r["wall_s"]), float(r["error"]))):
        if float(r["error"]) < best:
            front.append(r)
            best = float(r["error"])
    return front


def cheapest(rows, target):
    hits = [r for r in rows if float(r["error"]) <= target]  # nan: never
    return min(hits, key=lambda r: float(r["wall_s"])) if hits else None


def front_and_targets(ax, flow, flow_rows, choose, describe):
    """Draws the Pareto front of flow_rows and a line per target error on ax; returns the front
    and a table row per target: the sample choose(flow_rows, target) picks, named by describe."""
    front = pareto_front(flow_rows)
    ax.loglog([float(r["wall_s"]) for r in front], [float(r["error"]) for r in front],
              "k-", drawstyle="steps-post", linewidth=2.5, alpha=0.35, label="Pareto front")
    rows = []
    for target in TARGETS:
        ax.axhline(target, color="grey", linewidth=0.8, linestyle=":")
        best = choose(flow_rows, target)
        rows.append(f"| {flow} | {target:.0%} | " + (
            f"{describe(best)} | {best['n']} | {best['steps']} | {float(best['wall_s']):.3g} "
            f"| {float(best['error']):.3g} |" if best else "none reached | | | | |"))
    return front, rows


def accuracy(out):
    rows = read(f"{out}/accuracy_vs_time.csv")
    flows = [f for f in FLOW_TITLES if any(r["flow"] == f for r in rows)]
    fig, axes = plt.subplots(1, len(flows), figsize=(5.6 * len(flows), 4.6), squeeze=False)
    md = ["| flow | target error | cheapest setting | N | steps | wall s | error |",
          "|---|---|---|---|---|---|---|"]
    front_md = ["| flow | setting | N | wall s | MLUPS | error |", "|---|---|---|---|---|---|"]
    for ax, flow in zip(axes[0], flows):
        flow_rows = [r for r in rows if r["flow"] == flow]
        curves = defaultdict(list)
        for r in flow_rows:
            curves[setting(r)].append(r)
        for name, curve in sorted(curves.items()):
            curve.sort(key=lambda r: int(r["n"]))
            style = "--" if "float" in name or "B1" in name else "-"
            ax.loglog([float(r["wall_s"]) for r in curve], [float(r["error"]) for r in curve],
                      style, marker="o", markersize=3, label=name)
        front, target_rows = front_and_targets(ax, flow, flow_rows, cheapest, setting)
        md.extend(target_rows)
        for r in front:
            front_md.append(f"| {flow} | {setting(r)} | {r['n']} | {float(r['wall_s']):.3g} | "
                            f"{float(r['mlups']):.0f} | {float(r['error']):.3g} |")
        ax.set_title(FLOW_TITLES[flow])
        ax.set_xlabel(TIME_LABELS.get(flow, STEPS_TIME_LABEL))
        ax.set_ylabel(ERROR_LABELS.get(flow, "relative L2 velocity error at half decay"))
        ax.grid(True, which="both", linewidth=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    write_whole(f"{out}/accuracy_vs_time.png", lambda tmp: fig.savefig(tmp, dpi=80, format="png"))
    write_text(f"{out}/accuracy_vs_time.md",
               "\n".join(md) + "\n\nPareto front:\n\n" + "\n".join(front_md) + "\n")
    print(f"plot_studies: {out}/accuracy_vs_time.png, {out}/accuracy_vs_time.md")


DISC_TITLES = {"settling_disc_w4": "disc between walls W = 4 (Faxen; D2Q9, IMB, tau 1.1)",
               "sangani_acrivos_c0.2": "square array c = 0.2 (Sangani-Acrivos; IMB, tau 1)",
               "sangani_acrivos_c0.1": "square array c = 0.1 (Sangani-Acrivos; IMB, tau 1)"}
HYDROFRAC_SWEEPS = {"dx": "dx (tau 2, dt ~ dx^2)", "lb_step": "LB step N dt_dem (dt_dem 2.5e-6 s)",
                    "dem_step": "DEM step dt_lb / N (dt_lb 2e-5 s)"}


def cheapest_holding(rows, target):
    """The cheapest run whose error is within target at its N and at every finer N of its
    setting (an error that changes sign is small at one N by luck)."""
    def holds(r):
        return all(float(f["error"]) <= target for f in rows  # nan: never
                   if setting(f) == setting(r) and int(f["n"]) >= int(r["n"]))
    hits = [r for r in rows if holds(r)]
    return min(hits, key=lambda r: float(r["wall_s"])) if hits else None


def disc_flows(out):
    """The IMB disc cases of accuracy_vs_time.csv: accuracy_vs_time_discs.png, .md."""
    rows = read(f"{out}/accuracy_vs_time.csv")
    flows = [f for f in DISC_TITLES if any(r["flow"] == f for r in rows)]
    fig, axes = plt.subplots(1, len(flows), figsize=(5.6 * len(flows), 4.6), squeeze=False)
    md = ["| flow | target error | cheapest setting (within it at every finer N) | N | steps "
          "| wall s | error |", "|---|---|---|---|---|---|---|"]
    signed = ["| flow | setting | " + " | ".join(f"N={n}" for n in sorted(
        {int(r["n"]) for r in rows if r["flow"] in DISC_TITLES})) + " |"]
    signed.append("|---|---|" + "---|" * (signed[0].count("|") - 3))
    for ax, flow in zip(axes[0], flows):
        flow_rows = [r for r in rows if r["flow"] == flow]
        by_setting = defaultdict(dict)
        for r in flow_rows:
            by_setting[f"{r['collision']} {r['variant']}"][int(r["n"])] = float(r["signed_error"])
        ns = sorted({int(r["n"]) for r in rows if r["flow"] in DISC_TITLES})
        for name, errors in sorted(by_setting.items()):
            signed.append(f"| {flow} | {name} | " + " | ".join(
                f"{errors[n]:+.2%}" if n in errors else "" for n in ns) + " |")
        for weighting, style in (("B1", "--"), ("B2", "-")):
            for collision in ("BGK", "TRT"):
                curve = sorted((r for r in flow_rows if r["variant"] == weighting
                                and r["collision"] == collision), key=lambda r: int(r["n"]))
                ax.loglog([float(r["wall_s"]) for r in curve],
                          [float(r["error"]) for r in curve], style, marker="o", markersize=3,
                          label=f"{collision} {weighting}")
                for r in curve[::2] if collision == "TRT" else []:
                    ax.annotate(r["n"], (float(r["wall_s"]), float(r["error"])), fontsize=6)
        md.extend(front_and_targets(ax, flow, flow_rows, cheapest_holding,
                                    lambda r: f"{r['collision']} {r['variant']}")[1])
        ax.set_title(DISC_TITLES[flow], fontsize=9)
        ax.set_xlabel("wall time of the run [s] (one thread); labels: cells per diameter")
        ax.set_ylabel("relative drag error (steady state)")
        ax.grid(True, which="both", linewidth=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    write_whole(f"{out}/accuracy_vs_time_discs.png",
                lambda tmp: fig.savefig(tmp, dpi=80, format="png"))
    write_text(f"{out}/accuracy_vs_time_discs.md", "\n".join(md) + "\n\nSigned drag error "
               "(value - reference) / reference:\n\n" + "\n".join(signed) + "\n")
    print(f"plot_studies: {out}/accuracy_vs_time_discs.png, {out}/accuracy_vs_time_discs.md")


def hydrofrac(out):
    """accuracy_vs_time_hydrofrac.csv (bench/accuracy_vs_time.sh): change of the breakdown
    pressure and of the crack angle against the finest run of each sweep, against wall time."""
    rows = read(f"{out}/accuracy_vs_time_hydrofrac.csv")
    panels = [("p_error", "breakdown pressure (peak): relative change"),
              ("p_5ms_error", "peak of the 5 ms mean pressure: relative change"),
              ("angle_error_deg", "crack angle: change [deg]")]
    panels = [p for p in panels if p[0] in rows[0]]
    fig, axes = plt.subplots(1, len(panels), figsize=(5.6 * len(panels), 4.6))
    md = ["| sweep | dx [m] | cells per d_medium | dt_dem [s] | dt_lb [s] | N | tau | wall s "
          "| P_b [Pa] | P_b change | 5 ms mean peak [Pa] | its change | P_b / (rho c_s^2) "
          "| angle [deg] | angle change [deg] |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for sweep, title in HYDROFRAC_SWEEPS.items():
        curve = [r for r in rows if r["sweep"] == sweep]
        if not curve:
            continue
        runs, reference = curve[:-1], curve[-1]  # the finest run is the last of its sweep
        tags = [f"{float(r['cells_per_diameter']):.3g}" if sweep == "dx" else f"N {r['ratio']}"
                for r in runs]
        for ax, (key, _) in zip(axes, panels):
            xs = [float(r["wall_s"]) for r in runs]
            ys = [max(float(r[key]), 1e-4) for r in runs]  # an equal angle: at the floor
            ax.loglog(xs, ys, {"dx": "-", "lb_step": "--"}.get(sweep, ":"), marker="o",
                      markersize=4,
                      label=f"{title}; ref. {float(reference['wall_s']):.3g} s")
            for x, y, tag in zip(xs, ys, tags):
                ax.annotate(tag, (x, y), fontsize=7)
            front = pareto_front([dict(r, error=r[key]) for r in runs])
            ax.loglog([float(r["wall_s"]) for r in front],
                      [max(float(r[key]), 1e-4) for r in front], "k-", drawstyle="steps-post",
                      linewidth=2.5, alpha=0.3)
        for r in curve:
            md.append(f"| {sweep} | {float(r['dx']):.4g} | {float(r['cells_per_diameter']):.3g} | "
                      f"{float(r['dt_dem']):.3g} | {float(r['dt_lb']):.3g} | {r['ratio']} | "
                      f"{float(r['tau']):.4g} | {float(r['wall_s']):.3g} | "
                      f"{float(r['p_peak']):.4g} | {float(r['p_error']):.3g} | "
                      f"{float(r.get('p_peak_5ms', 'nan')):.4g} | "
                      f"{float(r.get('p_5ms_error', 'nan')):.3g} | "
                      f"{float(r['peak_density_deviation']):.3g} | {float(r['angle_deg']):.3g} | "
                      f"{float(r['angle_error_deg']):.3g} |")
    for ax, (key, _) in zip(axes, panels):
        for target in TARGETS if key != "angle_error_deg" else ():
            ax.axhline(target, color="grey", linewidth=0.8, linestyle=":")
    for ax, (_, label) in zip(axes, panels):
        ax.set_ylabel(label)
        ax.set_xlabel("wall time of the run [s] (bplbm, 1 rank, 1 thread)")
        ax.grid(True, which="both", linewidth=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("quick hydraulic-fracture case (600 grains): change from the finest run of each "
                 "sweep (ref.); labels: cells per d_medium or N; grey: Pareto fronts", fontsize=9)
    fig.tight_layout()
    write_whole(f"{out}/accuracy_vs_time_hydrofrac.png",
                lambda tmp: fig.savefig(tmp, dpi=80, format="png"))
    write_text(f"{out}/accuracy_vs_time_hydrofrac.md", "\n".join(md) + "\n")
    print(f"plot_studies: {out}/accuracy_vs_time_hydrofrac.png, "
          f"{out}/accuracy_vs_time_hydrofrac.md")


def accuracy_all(out):
    accuracy(out)
    disc_flows(out)
    if os.path.exists(f"{out}/accuracy_vs_time_hydrofrac.csv"):
        hydrofrac(out)


def stability(out):
    runs = read(f"{out}/stability_runs.csv")
    edges = read(f"{out}/stability.csv")
    models = list(dict.fromkeys(r["model"] for r in runs))
    fig, axes = plt.subplots(1, 2, figsize=(13, 0.5 * len(models) + 2.5))
    sweeps = ((axes[0], "reynolds", "reynolds", "Reynolds number (lid Ma 0.17)"),
              (axes[1], "mach", "lid_mach", "lid Mach number"))
    for ax, sweep, x_key, label in sweeps:
        for y, model in enumerate(models):
            points = [r for r in runs if r["sweep"] == sweep and r["model"] == model]
            for stable, marker, color in (("1", "o", "tab:green"), ("0", "x", "tab:red")):
                xs = [float(r[x_key]) for r in points if r["stable"] == stable]
                ax.scatter(xs, [y] * len(xs), marker=marker, color=color, s=22)
        ax.set_xscale("log")
        ax.set_yticks(range(len(models)))
        ax.set_yticklabels(models)
        ax.set_xlabel(label)
        ax.grid(True, which="both", axis="x", linewidth=0.3)
    n, steps = edges[0]["n"], edges[0]["steps"]
    re_fixed = [r for r in runs if r["sweep"] == "mach"][0]["reynolds"]
    axes[0].set_title(f"cavity {n}^2, {steps} steps: stable (o) / guard tripped (x)")
    axes[1].set_title(f"cavity {n}^2, Re {float(re_fixed):.0f}, {steps} steps")
    fig.tight_layout()
    write_whole(f"{out}/stability.png", lambda tmp: fig.savefig(tmp, dpi=80, format="png"))

    md = ["| model | largest stable Re | tau there | first failing Re | failing step "
          "| limit crossed | largest stable lid Ma | first failing lid Ma | limit crossed |",
          "|---|---|---|---|---|---|---|---|---|"]
    by = {(e["sweep"], e["model"]): e for e in edges}

    def edge_cells(e, value_key, fail_key):
        if e["bracketed"] == "1":
            return (f"{float(e[value_key]):.4g}", f"{float(e[fail_key]):.4g}", e["limit_crossed"])
        return (f">= {float(e[value_key]):.4g} (whole range stable)", "", "")

    for model in models:
        re_e, ma_e = by[("reynolds", model)], by[("mach", model)]
        re_stable, re_fail, re_limit = edge_cells(re_e, "stable_reynolds", "failing_reynolds")
        ma_stable, ma_fail, ma_limit = edge_cells(ma_e, "stable_lid_mach", "failing_lid_mach")
        tau = f"{float(re_e['stable_tau']):.5f}"
        step = re_e["failing_step"] if re_e["bracketed"] == "1" else ""
        md.append(f"| {model} | {re_stable} | {tau} | {re_fail} | {step} | {re_limit} | "
                  f"{ma_stable} | {ma_fail} | {ma_limit} |")
    write_text(f"{out}/stability.md", "\n".join(md) + "\n")
    print(f"plot_studies: {out}/stability.png, {out}/stability.md")


OUTCOME_MARKERS = {"stable": ("o", "tab:green"), "guard": ("x", "tab:red"),
                   "unphysical": ("^", "tab:orange"), "drift": ("^", "tab:orange"),
                   "blew up": ("x", "tab:red"), "rejected": ("s", "tab:purple"),
                   "compressible": ("^", "tab:orange")}


def scatter_outcomes(ax, rows, x_key, y_key):
    for outcome, (marker, color) in OUTCOME_MARKERS.items():
        points = [r for r in rows if r["outcome"] == outcome]
        if points:
            ax.scatter([float(r[x_key]) for r in points], [float(r[y_key]) for r in points],
                       marker=marker, color=color, s=28, label=outcome)


def save_figure(fig, path):
    fig.tight_layout()
    write_whole(path, lambda tmp: fig.savefig(tmp, dpi=80, format="png"))
    plt.close(fig)


def short_limit(row):
    """A table cell: 'ok', or the limit the run crossed."""
    return "ok" if row["outcome"] == "stable" else (row["limit_crossed"] or row["outcome"])


def stability_density_ratio(out):
    rows = read(f"{out}/stability_density_ratio.csv")
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.4))
    for ax, mode in zip(axes, ("settle", "collide")):
        points = [r for r in rows if r["mode"] == mode and r["tau"] == "0.7"]
        scatter_outcomes(ax, points, "ratio", "target_mach")
        ax.set_title(f"{mode} pair, tau 0.7, {points[0]['lb_steps']} LB steps")
        ax.set_ylabel("target grain speed, lattice Mach")
    taus = [r for r in rows if r["tau"] != "0.7"]
    scatter_outcomes(axes[2], taus, "ratio", "tau")
    axes[2].set_yscale("log")
    tau_values = sorted({float(r["tau"]) for r in taus})
    axes[2].set_yticks(tau_values)
    axes[2].set_yticklabels([f"{t:g}" for t in tau_values])
    axes[2].minorticks_off()
    axes[2].set_ylabel("tau")
    axes[2].set_title("collide pair, target Ma 0.1")
    for ax in axes:
        if ax is not axes[2]:
            ax.set_xscale("log")
        ax.axvline(1.0, color="grey", linewidth=0.8, linestyle=":")
        ax.set_xlabel("rho_p / rho_f")
        ax.grid(True, which="both", linewidth=0.3)
    axes[0].legend(fontsize=7)
    save_figure(fig, f"{out}/stability_density_ratio.png")
    ratios = sorted({float(r["ratio"]) for r in rows})
    md = ["| pair | tau | target Ma | " + " | ".join(f"{x:g}" for x in ratios) + " |",
          "|---|---|---|" + "---|" * len(ratios)]
    by = {(r["mode"], r["tau"], r["target_mach"], float(r["ratio"])): r for r in rows}
    for key in dict.fromkeys((r["mode"], r["tau"], r["target_mach"]) for r in rows):
        cells = [short_limit(by[key + (x,)]) if key + (x,) in by else "" for x in ratios]
        md.append(f"| {key[0]} | {key[1]} | {key[2]} | " + " | ".join(cells) + " |")
    light = [r for r in rows if float(r["ratio"]) < 1]
    warned = [r for r in rows if "rho_p/rho_f" in r["warnings"]]
    md.append(f"\nSet-up warning of fix lb/imb (rho_p/rho_f below 1): {len(warned)} runs; "
              f"runs below 1: {len(light)}.")
    write_text(f"{out}/stability_density_ratio.md", "\n".join(md) + "\n")


def stability_dem_timestep(out):
    rows = [r for r in read(f"{out}/stability_dem_timestep.csv")]
    ran = [r for r in rows if r["outcome"] != "rejected"]
    fig, ax = plt.subplots(figsize=(7, 4.4))
    for key, style, label in (("energy_drift", "o-", "|mean energy drift|"),
                              ("energy_fluctuation", "s--", "largest |E/E0 - 1|")):
        ax.semilogy([float(r["fraction"]) for r in ran],
                    [max(abs(float(r[key])), 1e-7) for r in ran], style, markersize=4, label=label)
    for r in rows:
        if r["outcome"] in ("blew up", "rejected"):
            ax.axvline(float(r["fraction"]), color=OUTCOME_MARKERS[r["outcome"]][1],
                       linewidth=0.8, linestyle=":")
    ax.axvline(0.8, color="black", linewidth=1.0, label="pair bpm/contact warns above 0.8")
    ax.set_xlabel("DEM time step / sqrt(m_min / k_max)")
    ax.set_ylabel("energy error over the run")
    ax.set_title("free bonded 2D sample (600 grains); red: blew up, purple: rejected")
    ax.grid(True, which="both", linewidth=0.3)
    ax.legend(fontsize=7)
    save_figure(fig, f"{out}/stability_dem_timestep.png")
    md = ["| dt / dt_crit | steps | outcome | energy drift | largest abs(E/E0 - 1) "
          "| bonds broken | limit crossed | warning |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        warned = "yes" if "of the critical time step" in r["warnings"] else ""
        md.append(f"| {r['fraction']} | {r['steps']} | {r['outcome']} | {r['energy_drift']} | "
                  f"{r['energy_fluctuation']} | {r['bonds_broken']} | {r['limit_crossed']} | "
                  f"{warned} |")
    write_text(f"{out}/stability_dem_timestep.md", "\n".join(md) + "\n")


def stability_injection_rate(out):
    rows = read(f"{out}/stability_injection_rate.csv")
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.4))
    rates = [r for r in rows if r["kind"] == "rate"]
    ramps = [r for r in rows if r["kind"] == "ramp"]
    scatter_outcomes(axes[0], rates, "q", "peak_density_deviation")
    axes[0].set_xlabel("injection rate q [m^2/s]")
    axes[0].set_title("source rate q, 0.01 s of injection")
    for r in ramps:
        r["target_deviation"] = float(r["p_ramp"]) / float(r["rho_cs2"])
    scatter_outcomes(axes[1], ramps, "pressure_rate", "target_deviation")
    axes[1].set_xlabel("pressure ramp rate p_ramp / t_ramp [Pa/s]")
    axes[1].set_ylabel("held pressure p_ramp / (rho c_s^2)")
    axes[1].set_title("source pressure p_ramp reached over t_ramp")
    axes[0].set_ylabel("peak borehole pressure / (rho c_s^2)")
    for ax in axes:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.axhline(0.1, color="grey", linewidth=0.8, linestyle=":")
        ax.grid(True, which="both", linewidth=0.3)
        ax.legend(fontsize=7)
    save_figure(fig, f"{out}/stability_injection_rate.png")
    md = ["| source | outcome | peak p [Pa] | peak p / rho c_s^2 | bonds broken | limit crossed | "
          "warning |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        source = (f"rate {r['q']}" if r["kind"] == "rate"
                  else f"pressure {r['p_ramp']} over {r['t_ramp']} s")
        warned = "yes" if "rho c_s^2" in r["warnings"] else ""
        md.append(f"| {source} | {r['outcome']} | {r['peak_pressure']} | "
                  f"{r['peak_density_deviation']} | {r['bonds_broken']} | {r['limit_crossed']} | "
                  f"{warned} |")
    write_text(f"{out}/stability_injection_rate.md", "\n".join(md) + "\n")


def stability_coupled(out):
    for name, plot in (("density_ratio", stability_density_ratio),
                       ("dem_timestep", stability_dem_timestep),
                       ("injection_rate", stability_injection_rate)):
        if os.path.exists(f"{out}/stability_{name}.csv"):
            plot(out)
            print(f"plot_studies: {out}/stability_{name}.png, {out}/stability_{name}.md")


if __name__ == "__main__":
    STUDIES = {"accuracy_vs_time": accuracy_all, "stability": stability,
               "stability_coupled": stability_coupled}
    if len(sys.argv) != 3 or sys.argv[1] not in STUDIES:
        sys.exit(__doc__)
    STUDIES[sys.argv[1]](sys.argv[2])
