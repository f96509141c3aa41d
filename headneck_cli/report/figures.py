"""Report figures in the seed's style (Figs 14-23), drawn from results JSON only, returned as PNG data URIs.

matplotlib is used through ``matplotlib.figure.Figure`` (Agg canvas, no pyplot state). Values are SI in the
results and converted to mm / deg here. How a reference point is drawn next to a case:
a comparison whose ``case`` is that case's id, whose ``level`` is the level and whose ``quantity`` is one of
the six components (AS, LS, TNS, LB, FLX, AR) is matched to the step whose load equals the point's ``x``.
Every comparison, matched or not, is also drawn on its own in :func:`comparison_figures`.
"""

from __future__ import annotations

import base64
import io
import math
from collections import defaultdict

from headneck_cli.report.load import COMPONENT_UNIT, display_unit
from headneck_cli.results import COMPONENTS, Case, Comparison, ProtocolResult

SMALL_MOMENT = 2.0  # N m: cases up to this load are "small-load" (seed: 1.8 and 1.5 N m, Figs 14 and 16)
SMALL_FORCE = 50.0  # N (seed: 20 N, Fig. 15)
WIDTH = 7.2  # in, fits A4 with 15 mm margins
DPI = 120
ROTATIONS = ("LB", "FLX", "AR")
MOTION_NAMES = {
    ("AS", 1): "anterior shear", ("AS", -1): "posterior shear", ("LS", 1): "left lateral shear",
    ("LS", -1): "right lateral shear", ("TNS", 1): "tension", ("TNS", -1): "compression",
    ("LB", 1): "right lateral bending", ("LB", -1): "left lateral bending", ("FLX", 1): "flexion",
    ("FLX", -1): "extension", ("AR", 1): "left axial rotation", ("AR", -1): "right axial rotation",
}
_LEVEL_ORDER = ["C0-C1", "C1-C2", "C0-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1"]
_MARKERS = ["x", "D", "^", "d", "s", "o", "v", "<", ">", "P"]
_COLOURS = ["#1f4e79", "#b5651d", "#2e7d32", "#7b1fa2", "#00838f", "#5d4037", "#455a64", "#8d6e00", "#3949ab"]
_REF = "#222222"
_OUT = "#d62728"


def _style(level: str) -> dict:
    """Fixed marker/colour per level across all figures (seed: C3-C4 x dashed, C5-C6 diamond solid)."""
    i = _LEVEL_ORDER.index(level) if level in _LEVEL_ORDER else len(_LEVEL_ORDER) + (sum(map(ord, level)) % 5)
    seed = {"C3-C4": ("x", "--"), "C5-C6": ("D", "-"), "C0-C1": ("^", "--"), "C1-C2": ("d", "-")}
    marker, ls = seed.get(level, (_MARKERS[i % len(_MARKERS)], "-"))
    return {"marker": marker, "ls": ls, "color": _COLOURS[i % len(_COLOURS)]}


_FILLED = {"x": "s", "+": "P"}  # seed: C3-C4 x, its main rotation a solid square


def _handle(st: dict):
    from matplotlib.lines import Line2D

    return Line2D([], [], marker=st["marker"], color=st["color"], mfc="none", ls="none", ms=6)


def _level_key(level: str) -> tuple:
    return (_LEVEL_ORDER.index(level) if level in _LEVEL_ORDER else 99, level)


def _figure(nplots: int, ncols: int = 3, row_height: float = 2.2):
    from matplotlib.figure import Figure

    ncols = max(1, min(ncols, nplots))
    nrows = math.ceil(nplots / ncols)
    fig = Figure(figsize=(WIDTH, 0.6 + row_height * nrows), dpi=DPI, layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False).ravel()
    for ax in axes[nplots:]:
        ax.set_visible(False)
    return fig, list(axes[:nplots])


def _uri(fig) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, metadata={"Software": None})
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def _out(fig, title: str, caption: str) -> dict:
    return {"title": title, "caption": caption, "uri": _uri(fig)}


def _small(case: Case) -> bool:
    limit = SMALL_MOMENT if case.load_kind == "moment" else SMALL_FORCE
    return bool(case.steps) and max(abs(s.load) for s in case.steps) <= limit + 1e-9


def _load_unit(kind: str) -> str:
    return "N m" if kind == "moment" else "N"


def _ref_index(res: ProtocolResult) -> dict:
    """(case, level, component) -> [(comparison, point)] for comparisons tied to a case."""
    idx = defaultdict(list)
    for c in res.comparisons:
        if c.case and c.quantity in COMPONENTS:
            for p in c.points:
                idx[(c.case, c.level, c.quantity)].append((c, p))
    return idx


def _refs_at(idx, case: str, level: str, comp: str, load: float):
    return [(c, p) for c, p in idx.get((case, level, comp), []) if abs(p.x - load) <= 1e-6 + 1e-3 * abs(load)]


def _draw_ref(ax, x, c: Comparison, p, factor: float, horizontal: bool = False):
    """Mean ± SD as an error bar, a range as a bar with caps (black, like the seed's experimental data)."""
    mean = None if p.ref_mean is None else p.ref_mean * factor
    sd = None if p.ref_sd is None else p.ref_sd * factor
    lo = None if p.ref_lower is None else p.ref_lower * factor
    hi = None if p.ref_upper is None else p.ref_upper * factor
    if mean is not None:
        kw = {"xerr": sd} if horizontal else {"yerr": sd}
        xy = (mean, x) if horizontal else (x, mean)
        ax.errorbar(*xy, **kw, fmt="_", color=_REF, capsize=3, lw=1, ms=8, zorder=2)
    if lo is not None and hi is not None:
        if horizontal:
            ax.plot([lo, hi], [x, x], color=_REF, lw=1, marker="|", ms=8, zorder=2)
        else:
            ax.plot([x, x], [lo, hi], color=_REF, lw=1, marker="_", ms=8, zorder=2)


def small_load_figures(res: ProtocolResult) -> list[dict]:
    """Seed Figs 14-16: main and coupled displacements of each small-load case at its largest load."""
    idx = _ref_index(res)
    groups: dict = defaultdict(lambda: defaultdict(list))  # (kind, |load|) -> (axis, sign) -> entries
    for case in res.cases:
        if not _small(case):
            continue
        for sign in (1, -1):
            same = [s for s in case.steps if s.load * sign > 0]
            if same:
                step = max(same, key=lambda s: abs(s.load))
                for level in sorted(step.displacements, key=_level_key):
                    groups[(case.load_kind, round(abs(step.load), 3))][(case.load_axis, sign)].append(
                        (case, level, step))
    figs = []
    for (kind, mag), panels in sorted(groups.items()):
        keys = sorted(panels, key=lambda k: (COMPONENTS.index(k[0]) if k[0] in COMPONENTS else 9, -k[1]))
        fig, axes = _figure(len(keys), ncols=3, row_height=2.3)
        seen_levels, has_ref = {}, False
        for ax, key in zip(axes, keys):
            entries = panels[key]
            ax2 = ax.twinx()
            levels = sorted({lv for _, lv, _ in entries}, key=_level_key)
            for case, level, step in entries:
                j = levels.index(level)
                dx = (j - (len(levels) - 1) / 2) * 0.18
                st = _style(level)
                for k, comp in enumerate(COMPONENTS):
                    v = step.displacements[level].get(comp)
                    if v is None:
                        continue
                    unit, f = display_unit(COMPONENT_UNIT[comp])
                    target = ax if unit == "mm" else ax2
                    main = comp == case.load_axis
                    marker = _FILLED.get(st["marker"], st["marker"]) if main else st["marker"]
                    target.plot(k + dx, v * f, marker, color=st["color"], ms=7 if main else 5,
                                mfc=st["color"] if main else "none", zorder=3)
                    seen_levels.setdefault(level, _handle(st))
                    for c, p in _refs_at(idx, case.id, level, comp, step.load):
                        _draw_ref(target, k + dx, c, p, f)
                        has_ref = True
            for a in (ax, ax2):  # symmetric limits put both zeros on one line
                lim = max([abs(v) for v in a.get_ylim()] + [1e-6]) * 1.1
                a.set_ylim(-lim, lim)
                a.axhline(0, color="#999", lw=0.5)
                a.tick_params(labelsize=7)
            ax.axvline(2.5, color="#bbb", lw=0.6, ls=":")
            ax.set_xlim(-0.6, 5.6)
            ax.set_xticks(range(6), COMPONENTS, fontsize=7)
            ax.set_ylabel("translation (mm)", fontsize=7)
            ax2.set_ylabel("rotation (deg)", fontsize=7)
            axis, sign = key
            ax.set_title(f"{'+' if sign > 0 else '-'}{axis} ({MOTION_NAMES.get(key, axis)}) {mag:g} "
                         f"{_load_unit(kind)}", fontsize=8)
        handles = list(seen_levels.values())
        labels = list(seen_levels)
        if has_ref:
            from matplotlib.lines import Line2D

            handles.append(Line2D([], [], color=_REF, marker="_", ms=8, lw=1))
            labels.append("reference (mean ± SD or range)")
        fig.legend(handles, labels, loc="outside upper center", ncol=min(6, len(labels)), fontsize=7, frameon=False)
        what = "rotational" if kind == "moment" else "translational"
        figs.append(_out(fig, f"Main and coupled displacements, {what} loads of {mag:g} {_load_unit(kind)}",
                         "Each panel is one load direction; the six displacement components of the upper vertebra "
                         "(translations left axis, mm; rotations right axis, deg) at the largest load. The main "
                         "component has a filled marker (a square for x). Reference data in black where a dataset gives them "
                         "(seed Figs 14-16)."))
    return figs


def load_curve_figures(res: ProtocolResult) -> list[dict]:
    """Seed Figs 17-20: load against main displacement for the large-load cases, with ROM lines."""
    idx = _ref_index(res)
    by_kind: dict = defaultdict(lambda: defaultdict(list))
    for case in res.cases:
        if case.steps and not _small(case):
            by_kind[case.load_kind][case.load_axis].append(case)
    figs = []
    for kind in sorted(by_kind):
        axes_keys = sorted(by_kind[kind], key=lambda a: COMPONENTS.index(a) if a in COMPONENTS else 9)
        fig, axes = _figure(len(axes_keys), ncols=3, row_height=2.3)
        handles = {}
        for ax, axis in zip(axes, axes_keys):
            unit, f = display_unit(COMPONENT_UNIT.get(axis, "1"))
            for case in by_kind[kind][axis]:
                levels = sorted({lv for s in case.steps for lv in s.displacements}, key=_level_key)
                for level in levels:
                    pts = sorted((s.load, s.displacements[level][axis]) for s in case.steps
                                 if axis in s.displacements.get(level, {}))
                    st = _style(level)
                    h = ax.plot([v * f for _, v in pts], [ld for ld, _ in pts], ls=st["ls"], color=st["color"],
                                lw=1.2)[0]
                    handles.setdefault(level, h)
                    for c, p in idx.get((case.id, level, axis), []):
                        if p.ref_lower is not None and p.ref_upper is not None and p.ref_mean is None:
                            for v in (p.ref_lower, p.ref_upper):
                                ax.axvline(v * f, color=st["color"], ls=":", lw=1)
                        elif p.ref_mean is not None:
                            _draw_ref(ax, p.x, c, p, f, horizontal=True)
            ax.axhline(0, color="#999", lw=0.5)
            ax.axvline(0, color="#999", lw=0.5)
            ax.set_xlabel(f"{axis} ({unit})", fontsize=7)
            ax.set_ylabel(f"{kind} ({_load_unit(kind)})", fontsize=7)
            ax.set_title(f"{axis}: {MOTION_NAMES.get((axis, 1), axis)} (+) / {MOTION_NAMES.get((axis, -1), '')} (-)",
                         fontsize=8)
            ax.tick_params(labelsize=7)
        fig.legend(list(handles.values()), list(handles), loc="outside upper center", ncol=min(6, len(handles)), fontsize=7,
                   frameon=False)
        what = "rotational" if kind == "moment" else "translational"
        figs.append(_out(fig, f"Load-displacement curves, large {what} loads",
                         "Applied load against the main displacement of each level. Dotted vertical lines: the "
                         "range of motion of that level where a dataset gives one (seed Figs 17-20)."))
    return figs


def _curve_overlays(ax, cmps: list[Comparison], colours: dict, y_factor: float):
    for c in cmps:
        col = colours[c.dataset]
        pts = sorted(c.points, key=lambda p: p.x)
        xs = [p.x * display_unit(c.x_unit)[1] for p in pts]
        band = [(x, p.ref_lower, p.ref_upper) for x, p in zip(xs, pts)
                if p.ref_lower is not None and p.ref_upper is not None]
        if len(band) >= 2:
            ax.fill_between([b[0] for b in band], [b[1] * y_factor for b in band], [b[2] * y_factor for b in band],
                            color=col, alpha=0.18, lw=0)
        means = [(x, p.ref_mean) for x, p in zip(xs, pts) if p.ref_mean is not None]
        if means:
            ax.plot([m[0] for m in means], [m[1] * y_factor for m in means], ls="--", color=col, lw=1,
                    marker="." if len(means) < 3 else None)
        for x, p in zip(xs, pts):
            if p.ref_sd is not None and p.ref_mean is not None:
                ax.errorbar(x, p.ref_mean * y_factor, yerr=p.ref_sd * y_factor, color=col, capsize=2, lw=0.8)
            elif len(band) < 2 and p.ref_lower is not None and p.ref_upper is not None:
                ax.plot([x, x], [p.ref_lower * y_factor, p.ref_upper * y_factor], color=col, lw=1, marker="_")
            if p.within is False and p.model is not None:
                ax.plot(x, p.model * y_factor, "x", color=_OUT, ms=7, mew=1.5, zorder=5)


def spine_figures(res: ProtocolResult) -> list[dict]:
    """Seed Fig. 21: per-level moment-rotation curves of the whole spine with the reference corridors."""
    by_axis: dict = defaultdict(list)
    for case in res.cases:
        by_axis[case.load_axis].append(case)
    datasets = sorted({c.dataset for c in res.comparisons})
    colours = {d: _COLOURS[(i + 3) % len(_COLOURS)] for i, d in enumerate(datasets)}
    figs = []
    for axis, cases in sorted(by_axis.items(), key=lambda kv: COMPONENTS.index(kv[0]) if kv[0] in COMPONENTS else 9):
        ids = {c.id for c in cases}
        levels = sorted({lv for c in cases for s in c.steps for lv in s.displacements}, key=_level_key)
        unit, f = display_unit(COMPONENT_UNIT.get(axis, "1"))
        kind = cases[0].load_kind
        fig, axes = _figure(len(levels), ncols=3, row_height=2.1)
        for ax, level in zip(axes, levels):
            pts = sorted({(s.load, s.displacements[level][axis]) for c in cases for s in c.steps
                          if axis in s.displacements.get(level, {})})
            ax.plot([p[0] for p in pts], [p[1] * f for p in pts], color="black", lw=1.4, label="model")
            cmps = [c for c in res.comparisons if c.level == level and (c.case in ids or c.quantity == axis)]
            _curve_overlays(ax, cmps, colours, f)
            ax.axhline(0, color="#999", lw=0.5)
            ax.axvline(0, color="#999", lw=0.5)
            ax.set_title(level, fontsize=8)
            ax.set_xlabel(f"{kind} ({_load_unit(kind)})", fontsize=7)
            ax.set_ylabel(f"{axis} ({unit})", fontsize=7)
            ax.tick_params(labelsize=7)
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch

        handles = [Line2D([], [], color="black", lw=1.4)]
        labels = ["model"]
        for d in datasets:
            handles.append(Patch(color=colours[d], alpha=0.5))
            labels.append(f"{d} (mean dashed, corridor shaded)")
        handles.append(Line2D([], [], color=_OUT, marker="x", ls="none"))
        labels.append("model point outside")
        fig.legend(handles, labels, loc="outside upper center", ncol=min(2, len(labels)), fontsize=7, frameon=False)
        figs.append(_out(fig, f"Whole spine, per-level {axis} rotation under a pure moment",
                         f"Rotation of each level ({unit}) against the moment applied at T1, positive = "
                         f"{MOTION_NAMES.get((axis, 1), axis)}; reference corridors and means of each dataset at "
                         "that level, model points outside a corridor marked x (seed Fig. 21)."))
    return figs


def coupling_figures(res: ProtocolResult) -> list[dict]:
    """Seed Fig. 22: main (filled triangle) and coupled (open) rotations of each level at the largest load."""
    idx = _ref_index(res)
    figs = []
    cases = [c for c in res.cases if c.steps]
    if not cases:
        return figs
    fig, axes = _figure(len(cases), ncols=2, row_height=2.6)
    for ax, case in zip(axes, cases):
        step = max(case.steps, key=lambda s: abs(s.load))
        levels = sorted(step.displacements, key=_level_key)
        _, f = display_unit("rad")
        for k, comp in enumerate(ROTATIONS):
            vals = [step.displacements[lv].get(comp, 0.0) for lv in levels]
            main = comp == case.load_axis
            if not main and max(abs(v) for v in vals) < 1e-9:
                continue
            ax.plot(range(len(levels)), [v * f for v in vals], "^", ms=7 if main else 6,
                    color=_COLOURS[k], mfc=_COLOURS[k] if main else "none", label=("" if main else "coupled ") + comp)
            for i, lv in enumerate(levels):
                for c, p in _refs_at(idx, case.id, lv, comp, step.load):
                    _draw_ref(ax, i + 0.12, c, p, f)
        ax.axhline(0, color="#999", lw=0.5)
        ax.set_xticks(range(len(levels)), levels, fontsize=7, rotation=30)
        ax.set_ylabel("rotation (deg)", fontsize=7)
        ax.set_title(f"{case.id}: {step.load:g} {_load_unit(case.load_kind)} {case.load_axis}", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=7, frameon=False)
    figs.append(_out(fig, "Coupled rotations per level",
                     "Main rotation (filled) and coupled rotations (open) of every level at the largest load of "
                     "each coupling case; reference means ± SD in black where a dataset gives them (seed Fig. 22)."))
    return figs


def strength_figures(res) -> list[dict]:
    """Seed Fig. 23: share of each muscle group in the maximal moment about T1, per direction."""
    shares = getattr(res, "group_shares", None) or {}
    if not shares:
        return []
    dirs = list(shares)
    fig, axes = _figure(len(dirs), ncols=2, row_height=2.4)
    moments = getattr(res, "moments_Nm", {})
    for ax, d in zip(axes, dirs):
        items = sorted(shares[d].items(), key=lambda kv: kv[1])
        ax.barh(range(len(items)), [v * 100 for _, v in items], color="#4a6fa5")
        ax.set_yticks(range(len(items)), [g for g, _ in items], fontsize=7)
        for i, (_, v) in enumerate(items):
            ax.text(v * 100 + 0.5, i, f"{v * 100:.0f}%", va="center", fontsize=6)
        ax.set_xlim(0, max(v for _, v in items) * 100 * 1.25 + 1)
        total = moments.get(d)
        ax.set_title(d.replace("_", " ") + (f": {total:.3g} N m" if total is not None else ""), fontsize=8)
        ax.set_xlabel("share of the moment (%)", fontsize=7)
        ax.tick_params(labelsize=7)
    return [_out(fig, "Muscle moment shares about T1",
                 f"Share of each muscle group in the total maximal moment about T1 per direction, specific tension "
                 f"{getattr(res, 'specific_tension_N_per_cm2', float('nan')):g} N/cm² (seed Fig. 23).")]


def _point_panel(ax, cmps: list[Comparison], colour: str):
    """Single-point comparisons of one unit side by side: model (black dot) against reference (mean ± SD / range)."""
    yu, yf = display_unit(cmps[0].y_unit)
    labels = []
    for i, c in enumerate(cmps):
        p = c.points[0]
        if p.model is not None:
            ax.plot(i, p.model * yf, "x" if p.within is False else "o", color=_OUT if p.within is False else "black",
                    ms=6, mew=1.5, zorder=4)
        _draw_ref(ax, i + 0.12, c, p, yf)
        xu, xf = display_unit(c.x_unit)
        at = p.label or (f"{p.x * xf:g} {xu}" if xu not in ("1", "") else f"{p.x:g}")
        labels.append(f"{c.level} {c.mode}\n{c.quantity} @ {at}")
    ax.axhline(0, color="#999", lw=0.5)
    ax.set_xlim(-0.6, len(cmps) - 0.4)
    ax.set_xticks(range(len(cmps)), labels, fontsize=6, rotation=25 if len(cmps) > 3 else 0, ha="right"
                  if len(cmps) > 3 else "center")
    ax.set_ylabel(yu if yu not in ("1", "") else "value", fontsize=7)
    ax.tick_params(labelsize=7)


def comparison_figures(res: ProtocolResult, per_figure: int = 12) -> list[dict]:
    """Every comparison of the protocol, model against reference, one figure per dataset (split when large).

    Curves (several points) get a panel each; single-point comparisons share one panel per unit.
    """
    by_ds: dict = defaultdict(list)
    for c in res.comparisons:
        by_ds[c.dataset].append(c)
    figs = []
    for ds, cmps in by_ds.items():
        singles: dict = defaultdict(list)
        curves = []
        for c in cmps:
            if len(c.points) == 1:
                singles[display_unit(c.y_unit)[0]].append(c)
            else:
                curves.append(c)
        panels = [("curve", c) for c in curves] + [("points", g) for g in singles.values()]
        c0 = cmps[0]
        for start in range(0, len(panels), per_figure):
            chunk = panels[start:start + per_figure]
            only_points = all(kind == "points" for kind, _ in chunk)
            fig, axes = _figure(len(chunk), ncols=1 if only_points else 3, row_height=2.4 if only_points else 2.1)
            for ax, (kind, c) in zip(axes, chunk):
                if kind == "points":
                    _point_panel(ax, c, "#1f77b4")
                    continue
                xu, xf = display_unit(c.x_unit)
                yu, yf = display_unit(c.y_unit)
                pts = sorted(c.points, key=lambda p: p.x)
                mod = [(p.x * xf, p.model * yf) for p in pts if p.model is not None]
                ax.plot([m[0] for m in mod], [m[1] for m in mod], "o-", color="black", ms=3.5, lw=1.2)
                _curve_overlays(ax, [c], {ds: "#1f77b4"}, yf)
                if any(p.label for p in pts):
                    ax.set_xticks([p.x * xf for p in pts], [p.label or "" for p in pts], fontsize=6, rotation=20)
                ax.set_xlabel(f"{c.x_label} ({xu})" if xu not in ("1", "") else c.x_label, fontsize=7)
                ax.set_ylabel(f"{c.quantity} ({yu})" if yu not in ("1", "") else c.quantity, fontsize=7)
                ax.set_title(f"{c.level} · {c.mode}", fontsize=8)
                ax.tick_params(labelsize=7)
            n = math.ceil(len(panels) / per_figure)
            part = f" ({start // per_figure + 1}/{n})" if n > 1 else ""
            figs.append(_out(fig, f"{ds}: model against reference{part}",
                             f"Dataset {ds} ({c0.role}, {c0.gate} gate). Model in black (x in red: outside the "
                             "reference); reference mean dashed or as a bar, ± SD as error bars, corridor or range "
                             "shaded or as a capped bar."))
    return figs


def protocol_figures(name: str, res: ProtocolResult) -> list[dict]:
    """All figures of one protocol's section, in the seed's order, then the per-dataset comparisons."""
    if name == "segments":
        figs = small_load_figures(res) + load_curve_figures(res)
    elif name == "spine":
        figs = spine_figures(res)
    elif name == "coupling":
        figs = coupling_figures(res)
    elif name == "strength":
        figs = strength_figures(res)
    else:
        figs = small_load_figures(res) + load_curve_figures(res)
    return figs + comparison_figures(res)
