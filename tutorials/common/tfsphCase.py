"""Helpers shared by the tutorials' post-processing scripts: finding the tfsph applications and
the write times of a case's VTK/<case>.pvd."""
import os
import shutil
import sys
import xml.etree.ElementTree as ET


def app(name, case):
    """Path of a tfsph application: on PATH, else in the build tree beside the tutorials."""
    exe = shutil.which(name) or os.path.join(case, "../../build/applications", name)
    if not os.path.exists(exe):
        sys.exit(f"{name} not found on PATH or in ../../build/applications")
    return exe


def write_times(case, block):
    """Sorted write times of one block (phase or wall set) in VTK/<case>.pvd."""
    name = os.path.basename(os.path.abspath(case))
    root = ET.parse(os.path.join(case, "VTK", name + ".pvd")).getroot()
    return sorted({float(d.get("timestep")) for d in root.iter("DataSet") if d.get("name") == block})
