#!/usr/bin/env python3
"""The work-precision diagram of docs/integrator.md from build/bin/work_precision's CSV: four
log-log panels, the track error (ft) and the event-time error (s) against derivative evaluations
and against the time of a run, one line per method (DOPRI5, BS23, DOP853) with a point per rtol.
Standard library only.

    python3 bench/work_precision_svg.py WP.csv OUT.svg
"""
import csv
import math
import sys

W, H = 420, 300          # one panel
ML, MR, MT, MB = 70, 40, 40, 50
COLOURS = {"DOPRI5": "#1f5fa8", "BS23": "#c0392b", "DOP853": "#7d3c98"}
LABEL_LEFT = {"DOP853"}  # its points lie left of DOPRI5's: labelled on the left, clear of DOPRI5's


def log_range(values):
    lo, hi = min(values), max(values)
    return math.floor(math.log10(lo)), math.ceil(math.log10(hi))


def panel(rows, x_key, y_key, x_label, y_label, ox, oy, goal=None, x_goal=None):
    xs = [float(r[x_key]) for r in rows]
    ys = [float(r[y_key]) for r in rows] + ([goal] if goal else [])
    (x0, x1), (y0, y1) = log_range(xs), log_range(ys)
    pw, ph = W - ML - MR, H - MT - MB

    def px(v):
        return ox + ML + (math.log10(v) - x0) / (x1 - x0) * pw

    def py(v):
        return oy + MT + ph - (math.log10(v) - y0) / (y1 - y0) * ph

    out = [f'<rect x="{ox + ML}" y="{oy + MT}" width="{pw}" height="{ph}" fill="none" stroke="#444"/>']
    for e in range(x0, x1 + 1):
        x = px(10 ** e)
        out.append(f'<line x1="{x:.1f}" y1="{oy + MT}" x2="{x:.1f}" y2="{oy + MT + ph}" stroke="#ddd"/>')
        out.append(f'<text x="{x:.1f}" y="{oy + MT + ph + 16}" text-anchor="middle">1e{e}</text>')
    for e in range(y0, y1 + 1):
        y = py(10 ** e)
        out.append(f'<line x1="{ox + ML}" y1="{y:.1f}" x2="{ox + ML + pw}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{ox + ML - 6}" y="{y + 4:.1f}" text-anchor="end">1e{e}</text>')
    if goal:
        y = py(goal)
        out.append(f'<line x1="{ox + ML}" y1="{y:.1f}" x2="{ox + ML + pw}" y2="{y:.1f}" stroke="#2a2" '
                   f'stroke-dasharray="6 4"/>')
        out.append(f'<text x="{ox + ML + pw - 4}" y="{y - 4:.1f}" text-anchor="end" fill="#2a2">goal</text>')
    if x_goal:
        x = px(x_goal)
        out.append(f'<line x1="{x:.1f}" y1="{oy + MT}" x2="{x:.1f}" y2="{oy + MT + ph}" stroke="#2a2" '
                   f'stroke-dasharray="6 4"/>')
        out.append(f'<text x="{x + 4:.1f}" y="{oy + MT + ph - 6}" fill="#2a2">{x_goal:g} ms</text>')
    for method, colour in COLOURS.items():
        pts = [(px(float(r[x_key])), py(float(r[y_key])), r["rtol"]) for r in rows if r["method"] == method]
        if not pts:
            continue
        path = " ".join(f"{x:.1f},{y:.1f}" for x, y, _ in pts)
        out.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2"/>')
        dx, anchor = (-5, "end") if method in LABEL_LEFT else (5, "start")
        for x, y, rtol in pts:
            out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.5" fill="{colour}"/>')
            out.append(f'<text x="{x + dx:.1f}" y="{y - 5:.1f}" font-size="10" text-anchor="{anchor}" '
                       f'fill="{colour}">{rtol}</text>')
    out.append(f'<text x="{ox + ML + pw / 2}" y="{oy + H - 12}" text-anchor="middle">{x_label}</text>')
    out.append(f'<text transform="translate({ox + 16},{oy + MT + ph / 2}) rotate(-90)" '
               f'text-anchor="middle">{y_label}</text>')
    return out


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    body = []
    body += panel(rows, "evaluations", "track_error_ft", "derivative evaluations", "track error (ft)", 0, 0, 1e-4)
    body += panel(rows, "time_ms", "track_error_ft", "time of a run (ms)", "track error (ft)", W, 0, 1e-4, 1.0)
    body += panel(rows, "evaluations", "event_error_s", "derivative evaluations", "event-time error (s)", 0, H, 1e-7)
    body += panel(rows, "time_ms", "event_error_s", "time of a run (ms)", "event-time error (s)", W, H, 1e-7, 1.0)
    legend = []
    for i, (method, colour) in enumerate(COLOURS.items()):
        legend.append(f'<rect x="{ML + i * 110}" y="8" width="14" height="4" fill="{colour}"/>')
        legend.append(f'<text x="{ML + i * 110 + 20}" y="14">{method}</text>')
    legend.append(f'<text x="{2 * W - MR}" y="14" text-anchor="end">condition 1; points labelled by rtol; '
                  f'atol = rtol / 10</text>')
    svg = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * W + 30}" height="{2 * H}" '
           f'font-family="DejaVu Sans, sans-serif" font-size="12">\n'
           f'<rect width="100%" height="100%" fill="white"/>\n' + "\n".join(legend + body) + "\n</svg>\n")
    open(sys.argv[2], "w").write(svg)


if __name__ == "__main__":
    main()
