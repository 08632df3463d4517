#!/usr/bin/python3
"""Plots of an in.hydrofrac3d run, made in its directory (Debian: python3-matplotlib); shares the
readers and the history plots of ../hydraulic_fracture/plot_hydrofrac.py.

  pressure.png   cavity pressure and injected volume vs injection time
  bonds.png      bonds broken in tension and in shear vs injection time
  crack_map.png  the broken bonds in three projections (xy, xz, yz): each a disc of its contact
                 width in its contact plane (an ellipse in projection), coloured by break time;
                 the crack-plane normal and planarity of compute bpm/cracks (cracks.txt) in the
                 title; the outline of the sample and its cavity (first grain dump) as circles

Also writes post/grains.pvd, the ParaView time series of the grain dumps (post/grains_*.vtp).
Run: /usr/bin/python3 plot_hydrofrac3d.py [run directory] [DEM time step, default 2e-5]
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                                "hydraulic_fracture"))
import plot_hydrofrac as shared  # noqa: E402 (matplotlib check and Agg backend there)
from matplotlib.collections import EllipseCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

plt = shared.plt
# the projections: (horizontal axis, vertical axis, viewing axis)
PROJECTIONS = ((0, 1, 2), (0, 2, 1), (1, 2, 0))
AXIS = "xyz"
MM = 1e3  # the maps in mm


def projected_disc(normal, width, a, b, view):
    """A disc of diameter width with unit normal n seen along axis `view` onto the (a, b) plane:
    an ellipse of major axis width (perpendicular to the projected normal) and minor axis
    width |n_view|; returns (major, minor, angle of the major axis in degrees)."""
    na, nb = normal[a], normal[b]
    in_plane = math.hypot(na, nb)
    angle = math.degrees(math.atan2(nb, na)) + 90.0 if in_plane > 1e-12 else 0.0
    return width, width * abs(normal[view]), angle


def last_crack_summary(run):
    """The last row of cracks.txt: t, broken, normal x y z, planarity, anisotropy (None if
    missing)."""
    path = os.path.join(run, "cracks.txt")
    if not os.path.exists(path):
        return None
    rows = [list(map(float, line.split())) for line in open(path)
            if line.strip() and not line.startswith("#")]
    return rows[-1] if rows else None


def crack_map(run, dumps):
    """crack_map.png: the three projections of the broken bonds."""
    grains = shared.vtk_arrays(dumps[0]) if dumps else None  # the sample before injection
    cracks = shared.read_cracks(run)
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.2), layout="constrained")
    extent = 0.0
    if grains:
        p, r = grains["Points"], grains["radius"]
        extent = max(math.sqrt(p[3 * k] ** 2 + p[3 * k + 1] ** 2 + p[3 * k + 2] ** 2) + r[k]
                     for k in range(len(r)))
        cavity = min(math.sqrt(p[3 * k] ** 2 + p[3 * k + 1] ** 2 + p[3 * k + 2] ** 2) - r[k]
                     for k in range(len(r)))
    times = [c[1] for c in cracks]
    t_lo, t_hi = (min(times), max(times)) if times else (0.0, 1.0)
    norm = plt.Normalize(t_lo, t_hi if t_hi > t_lo else t_lo + 1.0)
    collection = None
    for ax, (a, b, view) in zip(axes, PROJECTIONS):
        if grains:
            ax.add_patch(Circle((0, 0), MM * extent, fill=False, color="0.3", lw=0.8, zorder=3))
            if cavity > 0:
                ax.add_patch(Circle((0, 0), MM * cavity, fill=False, color="0.3", lw=1.0,
                                    ls="--", zorder=3))
        if cracks:
            discs = [projected_disc(c[3], MM * c[2], a, b, view) for c in cracks]
            collection = EllipseCollection(
                [d[0] for d in discs], [max(d[1], 0.02 * d[0]) for d in discs],
                [d[2] for d in discs], units="xy",
                offsets=[(MM * c[0][a], MM * c[0][b]) for c in cracks],
                offset_transform=ax.transData, cmap="plasma", norm=norm, alpha=0.6,
                edgecolors="none")
            collection.set_array(times)
            ax.add_collection(collection)
            extent = max(extent, max(max(abs(c[0][a]), abs(c[0][b])) + c[2] for c in cracks))
        lim = 1.05 * MM * extent if extent > 0 else 1.0
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.set_xlabel("%s [mm]" % AXIS[a])
        ax.set_ylabel("%s [mm]" % AXIS[b])
        ax.set_title("%s%s projection (seen along %s)" % (AXIS[a], AXIS[b], AXIS[view]))
    if collection is not None:
        fig.colorbar(collection, ax=axes, label="break time [s] (LIGGGHTS time of the run)",
                     shrink=0.8)
    summary = last_crack_summary(run)
    title = "%d broken bonds" % len(cracks)
    if summary and summary[1] > 0:
        title += ("; crack-plane normal (%.2f, %.2f, %.2f), planarity %.3f (1: one plane), "
                  "anisotropy %.3f" % tuple(summary[2:7]))
    fig.suptitle(title)
    fig.savefig(os.path.join(run, "crack_map.png"), dpi=120)
    plt.close(fig)


def main():
    run = sys.argv[1] if len(sys.argv) > 1 else "."
    dt = float(sys.argv[2]) if len(sys.argv) > 2 else 2.0e-5
    rows = shared.read_breaks(run)
    peak = shared.plot_pressure(run, rows, "cavity pressure [Pa]", "injected volume [mm^3]",
                                1e9)
    shared.plot_bonds(run, rows, peak)
    dumps = shared.grain_dumps(run, dt)
    crack_map(run, dumps)
    print("plot_hydrofrac3d.py: wrote pressure.png, bonds.png, crack_map.png%s in %s"
          % (", post/grains.pvd" if dumps else "", os.path.abspath(run)))


if __name__ == "__main__":
    main()
