#!/usr/bin/env python3
"""docs/conditions.md's table of conditions agrees with report/conditions/conditions.csv, the
machine-readable copy that generate.py reads (Python 3, standard library only).

    check_conditions_table.py SOURCE_DIR
"""
import csv
import sys
from pathlib import Path


def minus(s):
    return s.replace("-", "\u2212") if s else ""


def expected_rows(csv_path):
    rows = []
    for r in csv.DictReader(csv_path.open(encoding="utf-8")):
        if not r["V_kt"]:
            rows.append([r["cond"], "\u2014", r["description"]] + [""] * 10)
            continue
        rates = [f"{minus(r[f'WA{i}_mean_deg_s'])}/{minus(r[f'WA{i}_amp_deg_s'])}" for i in (1, 2, 3)]
        rows.append([r["cond"], r["conditions_figure"] or "\u2014", r["description"], r["V_kt"], minus(r["gamma_deg"]),
                     r["H_ft"], minus(r["THAV_deg"]), minus(r["THAR_deg"])] + rates + [r["P_s"], r["pullout_n"] or "\u2014"])
    return rows


def documented_rows(md_path):
    lines = md_path.read_text(encoding="utf-8").splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("| cond | conditions figure |"))
    rows = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.strip().strip("|").split("|")])
    return rows


def main():
    root = Path(sys.argv[1])
    want = expected_rows(root / "report" / "conditions" / "conditions.csv")
    have = documented_rows(root / "docs" / "conditions.md")
    bad = 0
    for i in range(max(len(want), len(have))):
        w = want[i] if i < len(want) else None
        h = have[i] if i < len(have) else None
        if w != h:
            print(f"docs/conditions.md: table row {i + 1}: {h} differs from conditions.csv's {w}")
            bad += 1
    print(f"check_conditions_table: {len(have)} rows of docs/conditions.md against {len(want)} of conditions.csv; {bad} differ")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
