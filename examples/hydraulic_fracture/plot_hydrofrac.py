#!/usr/bin/python3
"""Plots of an in.hydrofrac run, made in its directory (Debian: python3-matplotlib).

  pressure.png   borehole pressure and injected volume vs injection time
  bonds.png      bonds broken in tension and in shear vs injection time
  crack_map.png  the grains of the last dump with the broken bonds coloured by break time

Also writes post/grains.pvd, a ParaView time series of the grain dumps (post/grains_*.vtp), so
that grains, fluid (post/fluid.pvd) and cracks (post/cracks.pvd) open together.
Run: /usr/bin/python3 plot_hydrofrac.py [run directory] [DEM time step, default 2e-5]
"""
import glob
import os
import re
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
except ImportError:
    sys.exit("plot_hydrofrac.py: needs matplotlib for /usr/bin/python3: "
             "apt-get install python3-matplotlib (scripts/install_deps.sh)")


def vtk_arrays(path):
    """The ASCII DataArrays of a VTK XML file by name (the numbers before any child element):
    the grain dumps of LIGGGHTS's dump custom/vtk."""
    text = open(path).read()
    arrays = {}
    for attrs, body in re.findall(r"<DataArray([^>]*)>([^<]*)", text):
        name = re.search(r'Name="([^"]*)"', attrs)
        key = name.group(1) if name else "Points"  # fix bpm/bond leaves the points unnamed
        if key not in arrays:
            arrays[key] = [float(v) for v in body.split()]
    return arrays


def read_cracks(run):
    """The broken bonds of the newest file of post/cracks.pvd, the crack series of fix bpm/bond
    (binary VTK, read with VTK's own reader): a list of (contact point, break time, contact
    width, contact normal), the point being the segment's midpoint."""
    pvd = os.path.join(run, "post", "cracks.pvd")
    files = re.findall(r'file="([^"]+)"', open(pvd).read()) if os.path.exists(pvd) else []
    if not files:
        return []
    try:
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    except ImportError:
        print("plot_hydrofrac.py: no VTK for Python (python3-vtk9): crack map without cracks")
        return []
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(run, "post", files[-1]))
    reader.Update()
    data = reader.GetOutput()
    cells = data.GetCellData()
    times, widths, normals = (cells.GetArray(name) for name in ("time", "width", "normal"))
    cracks = []
    for k in range(data.GetNumberOfCells()):
        a, b = data.GetPoint(2 * k), data.GetPoint(2 * k + 1)
        point = tuple(0.5 * (a[d] + b[d]) for d in range(3))
        normal = normals.GetTuple3(k) if normals else (0.0, 0.0, 0.0)
        cracks.append((point, times.GetTuple1(k), widths.GetTuple1(k), normal))
    return cracks


def read_breaks(run):
    """The rows of breaks.txt (columns: t, pressure, injected volume, intact, tensile, shear,
    fluid mass, density deviation, peak pressure, drained volume)."""
    return [list(map(float, line.split())) for line in open(os.path.join(run, "breaks.txt"))
            if line.strip() and not line.startswith("#")]


def plot_pressure(run, rows, pressure_label, volume_label, volume_scale):
    """pressure.png: the injection pressure and the injected volume (times volume_scale) against
    the injection time, the peak marked; returns the peak's row index."""
    t = [r[0] for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, [r[1] for r in rows], color="tab:blue")
    ax.set_xlabel("injection time [s]")
    ax.set_ylabel(pressure_label, color="tab:blue")
    vol = ax.twinx()
    vol.plot(t, [r[2] * volume_scale for r in rows], color="tab:orange")
    vol.set_ylabel(volume_label, color="tab:orange")
    peak = max(range(len(rows)), key=lambda k: rows[k][1])
    ax.axvline(t[peak], color="grey", lw=0.8, ls="--")
    ax.set_title("breakdown: %.0f Pa at t = %.4f s" % (rows[peak][1], t[peak]))
    fig.tight_layout()
    fig.savefig(os.path.join(run, "pressure.png"), dpi=120)
    plt.close(fig)
    return peak


def plot_bonds(run, rows, peak):
    """bonds.png: bonds broken in tension and in shear against the injection time."""
    t = [r[0] for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, [r[4] for r in rows], label="tension")
    ax.plot(t, [r[5] for r in rows], label="shear")
    ax.axvline(t[peak], color="grey", lw=0.8, ls="--", label="pressure peak")
    ax.set_xlabel("injection time [s]")
    ax.set_ylabel("broken bonds")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(run, "bonds.png"), dpi=120)
    plt.close(fig)


def grain_dumps(run, dt):
    """The grain dumps post/grains_<step>.vtp in step order; writes post/grains.pvd, their
    ParaView time series (time = step times the DEM time step dt)."""
    dumps = sorted(glob.glob(os.path.join(run, "post", "grains_[0-9]*.vtp")),
                   key=lambda p: int(re.search(r"_(\d+)\.vtp$", p).group(1)))
    if dumps:
        entries = "".join('    <DataSet timestep="%g" file="%s"/>\n'
                          % (int(re.search(r"_(\d+)\.vtp$", p).group(1)) * dt,
                             os.path.basename(p)) for p in dumps)
        write_atomically(os.path.join(run, "post", "grains.pvd"),
                         '<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                         "  <Collection>\n" + entries + "  </Collection>\n</VTKFile>\n")
    return dumps


def write_atomically(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def main():
    run = sys.argv[1] if len(sys.argv) > 1 else "."
    dt = float(sys.argv[2]) if len(sys.argv) > 2 else 2.0e-5
    rows = read_breaks(run)
    peak = plot_pressure(run, rows, "borehole pressure [Pa]",
                         "injected volume [cm^3 per m thickness]", 1e6)
    plot_bonds(run, rows, peak)
    dumps = grain_dumps(run, dt)
    if dumps:
        grains = vtk_arrays(dumps[-1])
        fig, ax = plt.subplots(figsize=(7, 6))
        xs, ys, rs = grains["Points"][0::3], grains["Points"][1::3], grains["radius"]
        ax.add_collection(PatchCollection([Circle((x, y), r) for x, y, r in zip(xs, ys, rs)],
                                          facecolor="0.85", edgecolor="0.6", linewidth=0.3))
        cracks = read_cracks(run)
        if cracks:
            sc = ax.scatter([c[0][0] for c in cracks], [c[0][1] for c in cracks],
                            c=[c[1] for c in cracks], s=8, cmap="plasma", zorder=3)
            fig.colorbar(sc, ax=ax, label="break time [s] (LIGGGHTS time of the run)")
        ax.set_aspect("equal")
        ax.autoscale_view()
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title("broken bonds over the grains (last dump)")
        fig.tight_layout()
        fig.savefig(os.path.join(run, "crack_map.png"), dpi=120)
    print("plot_hydrofrac.py: wrote pressure.png, bonds.png%s in %s"
          % (", crack_map.png, post/grains.pvd" if dumps else "", os.path.abspath(run)))


if __name__ == "__main__":
    main()
