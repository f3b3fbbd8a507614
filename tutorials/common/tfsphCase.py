"""Helpers shared by the tutorials' post-processing scripts: finding the tfsph applications and
the write times of a case's VTK/<case>.pvd."""
import os
import re
import shutil
import sys
import xml.etree.ElementTree as ET


def app(name, case):
    """Path of a tfsph application on PATH ($TFSPH_BIN once etc/tfsphSetup.sh is sourced)."""
    exe = shutil.which(name)
    if not exe:
        sys.exit(f"{name} not found on PATH: source etc/tfsphSetup.sh of the tfsph source tree, "
                 "or <prefix>/share/tfsph/etc/tfsphSetup.sh of an installed tfsph")
    return exe


def write_times(case, block):
    """Sorted write times of one block (phase or wall set) in VTK/<case>.pvd."""
    name = os.path.basename(os.path.abspath(case))
    root = ET.parse(os.path.join(case, "VTK", name + ".pvd")).getroot()
    return sorted({float(d.get("timestep")) for d in root.iter("DataSet") if d.get("name") == block})


def case_from_args(doc, default_case):
    """Parses --case (default: the script's tutorial); returns (case dir, case name,
    postProcessing dir, which is created)."""
    import argparse

    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--case", default=default_case)
    case = os.path.abspath(ap.parse_args().case)
    pp = os.path.join(case, "postProcessing")
    os.makedirs(pp, exist_ok=True)
    return case, os.path.basename(case), pp


def number(text, key):
    """The number after `key:` on a line of a dictionary's text."""
    m = re.search(rf"^\s*{key}\s*:\s*([-+0-9.eE]+)", text, re.M)
    if not m:
        sys.exit(f"plot.py: no '{key}' found")
    return float(m.group(1))


def vector(text, pattern):
    """The list of numbers after the regular expression `pattern` in a dictionary's text."""
    m = re.search(pattern + r"\s*\[([^\]]*)\]", text, re.M)
    if not m:
        sys.exit(f"plot.py: no match for '{pattern}'")
    return [float(v) for v in m.group(1).split(",")]
