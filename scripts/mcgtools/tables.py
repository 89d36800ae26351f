"""Reading what LIGGGHTS writes: text tables (fix print, fix ave/time) and dump custom files;
and the project's committed result CSVs (one row per variant)."""
import csv
import os


def read_variants(path):
    """the rows of a result CSV (lines starting with # skipped) keyed by their 'variant'
    column; {} when the file is not there"""
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {r["variant"]: r for r in csv.DictReader(line for line in f if not line.startswith("#"))}


def read_table(path):
    """rows of floats from a text table (fix print, fix ave/time): blank lines, lines starting
    with # and lines that are not all numbers are skipped"""
    rows = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            try:
                rows.append([float(x) for x in s.split()])
            except ValueError:
                continue
    return rows


def read_dump(path):
    """(columns, rows) of the first snapshot of a LIGGGHTS dump custom file: the column names
    of its 'ITEM: ATOMS' line and one list of floats per atom"""
    with open(path) as f:
        lines = f.read().splitlines()
    try:
        k = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    except StopIteration:
        raise ValueError("%s: no 'ITEM: ATOMS' line (not a dump custom file)" % path)
    n = None
    for i in range(k):
        if lines[i].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[i + 1])
    cols = lines[k].split()[2:]
    body = lines[k + 1:] if n is None else lines[k + 1:k + 1 + n]
    rows = []
    for line in body:
        v = line.split()
        if len(v) != len(cols):
            break
        rows.append([float(x) for x in v])
    return cols, rows


def dump_columns(path):
    """{column name: list of values} of the first snapshot of a dump custom file"""
    cols, rows = read_dump(path)
    return {c: [r[k] for r in rows] for k, c in enumerate(cols)}
