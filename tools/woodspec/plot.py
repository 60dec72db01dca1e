"""Picture of a specimen: walls as line segments coloured by thickness."""
import numpy as np


def plot_specimen(spec, path, fmt=None, dpi=200):
    # matplotlib only when a picture is drawn: its import (~1 s) is not paid by every build
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    n = spec.n_walls
    w = spec.bonds[:n]
    a = spec.pos[w[:, 0]]
    d = spec.pos[w[:, 1]] - a
    if spec.periodic:
        (xlo, xhi), (ylo, yhi) = spec.box
        d[:, 0] -= (xhi - xlo) * np.round(d[:, 0] / (xhi - xlo))
        d[:, 1] -= (yhi - ylo) * np.round(d[:, 1] / (yhi - ylo))
    seg = np.stack([a, a + d], axis=1) * 1e-3          # mm
    (xlo, xhi), (ylo, yhi) = spec.box
    span = max(xhi - xlo, yhi - ylo) * 1e-3
    fig_w = 10.0
    fig_h = max(3.0, min(12.0, fig_w * (yhi - ylo) / (xhi - xlo) + 1.0))
    fig, ax = plt.subplots(figsize=(fig_w, fig_h))
    lw = max(0.05, min(1.5, 0.04 * 2.4 / span * 10))
    lc = LineCollection(seg, array=spec.wall_wq, cmap="viridis", linewidths=lw, rasterized=n > 20000)
    ax.add_collection(lc)
    cb = fig.colorbar(lc, ax=ax, fraction=0.04, pad=0.02)
    cb.set_label("wall thickness w (µm)")
    if spec.lp_ids is not None:
        ties = spec.bonds[n:]
        tseg = np.stack([spec.pos[ties[:, 0]], spec.pos[ties[:, 1]]], axis=1) * 1e-3
        ax.add_collection(LineCollection(tseg, colors="0.6", linewidths=0.3, zorder=0))
        lp = spec.pos[spec.n_nodes:] * 1e-3
        ax.plot(lp[:, 0], lp[:, 1], "o", color="crimson", ms=6, zorder=5)
        for (x, y), name, ha in zip(lp, ("fixed (type 2)", "pulled (type 3)"), ("left", "right")):
            ax.annotate(name, (x, y), textcoords="offset points", xytext=(0, 8), ha=ha,
                        fontsize=8, color="crimson")
    if spec.params.preset == "nail":
        c = spec.outline.center * 1e-3
        ax.plot([c[0]], [c[1]], "x", color="crimson", ms=8)
    p = spec.params
    ax.set_xlim(xlo * 1e-3, xhi * 1e-3)
    ax.set_ylim(ylo * 1e-3, yhi * 1e-3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)  [loading axis]")
    ax.set_ylabel("y (mm)")
    ax.set_title(f"{p.preset}: beta = {p.beta_deg:g}°, ring width {p.ring_width_mm:g} mm, "
                 f"tilt {p.ring_tilt_deg:g}°, {spec.n_nodes} nodes, {spec.n_walls} walls", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, format=fmt, dpi=dpi)
    plt.close(fig)
