"""Opens tfsph's output with Debian's ParaView client (run by pvbatch inside the root that
paraviewRoot.sh makes) and checks what a user sees: every time step of each case's
VTK/<case>.pvd read, points > 0 in every block, every point array the .vtp files declare
present under its name, every block named as the .pvd names it, and one rendered frame (a PNG that is not a single colour).

    pvbatch checkOutput.py RESULT CASE_DIR...

Writes RESULT (a text file: one line per check, then PASS or FAIL) and CASE_DIR/paraview.png;
the exit status of pvbatch is not relied on.
"""
import os
import re
import sys
import xml.etree.ElementTree as ET

from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, Delete, PVDReader, Render, ResetCamera,
                             SaveScreenshot, Show)
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkDataSet
from vtkmodules.vtkIOImage import vtkPNGReader

lines = []
failures = 0


def report(ok, text):
    global failures
    lines.append(f"{'ok  ' if ok else 'FAIL'} {text}")
    print(lines[-1], flush=True)
    if not ok:
        failures += 1


def declared_arrays(vtp):
    """Names of the PointData arrays in a .vtp's XML header (read as bytes: appended raw data
    follows the header)."""
    with open(vtp, "rb") as f:
        head = f.read()
    head = head.split(b"<AppendedData", 1)[0]
    m = re.search(rb"<PointData[^>]*>(.*?)</PointData>", head, re.S)
    return set(re.findall(rb'<DataArray[^>]*Name="([^"]+)"', m.group(1))) if m else set()


def datasets(obj):
    """Every vtkDataSet under a data object (itself, or the leaves of a composite one)."""
    if obj is None:
        return []
    if isinstance(obj, vtkDataSet):
        return [obj]
    out = []
    it = obj.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        if isinstance(it.GetCurrentDataObject(), vtkDataSet):
            out.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return out


def leaves(data):
    """(name, data sets) of every top-level block as ParaView shows it (the PVD reader makes one
    named block per `part`, holding the pieces)."""
    if isinstance(data, vtkDataSet):
        return [("", [data])]
    out = []
    for i in range(data.GetNumberOfBlocks()):
        meta = data.GetMetaData(i) if data.HasMetaData(i) else None
        name = meta.Get(vtkCompositeDataSet.NAME()) if meta and meta.Has(vtkCompositeDataSet.NAME()) else ""
        out.append((name, datasets(data.GetBlock(i))))
    return out


def check_case(case):
    name = os.path.basename(os.path.normpath(case))
    pvd = os.path.join(case, "VTK", name + ".pvd")
    entries = [d.attrib for d in ET.parse(pvd).getroot().iter("DataSet")]
    times = sorted({float(e["timestep"]) for e in entries})
    parts = sorted({int(e["part"]) for e in entries})
    reader = PVDReader(FileName=pvd)
    steps = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
    report(len(steps) == len(times), f"{name}: ParaView lists {len(steps)} time steps, the .pvd {len(times)}")
    for t in times:
        reader.UpdatePipeline(t)
        data = servermanager.Fetch(reader)
        blocks = leaves(data)
        report(len(blocks) == len(parts), f"{name} t = {t:g}: {len(blocks)} blocks, {len(parts)} parts in the .pvd")
        at_t = sorted((e for e in entries if float(e["timestep"]) == t), key=lambda e: int(e["part"]))
        for k, e in enumerate(at_t):
            if k >= len(blocks):
                break
            bname, sets = blocks[k]
            n = sum(ds.GetNumberOfPoints() for ds in sets)
            report(n > 0 and bname == e["name"],
                   f"{name} t = {t:g} block {k} '{bname}' (.pvd: '{e['name']}', {e['file']}): {n} points")
            want = {a.decode() for a in declared_arrays(os.path.join(case, "VTK", e["file"]))}
            have = set()
            for ds in sets:
                pd = ds.GetPointData()
                have |= {pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())}
            report(bool(want) and want <= have,
                   f"{name} t = {t:g} block '{e['name']}': arrays {sorted(have)} (declared {sorted(want)})")
    # One rendered frame at the last time, coloured by pressure.
    view = CreateView("RenderView")  # a view of its own: only this case in the frame
    view.ViewSize = [800, 600]
    view.OrientationAxesVisibility = 0  # an empty scene is then one colour
    view.ViewTime = times[-1]
    display = Show(reader, view)
    display.SetRepresentationType("Points")
    display.PointSize = 3
    ColorBy(display, ("POINTS", "pressure"))
    display.RescaleTransferFunctionToDataRange(True, False)
    ResetCamera(view)
    Render(view)
    png = os.path.join(case, "paraview.png")
    SaveScreenshot(png, view, ImageResolution=[800, 600])
    Delete(view)
    Delete(reader)
    ok = os.path.exists(png) and os.path.getsize(png) > 0
    colours = 0
    if ok:
        r = vtkPNGReader()
        r.SetFileName(png)
        r.Update()
        img = r.GetOutput()
        sc = img.GetPointData().GetScalars()
        seen = set()
        step = max(1, sc.GetNumberOfTuples() // 20000)
        for i in range(0, sc.GetNumberOfTuples(), step):
            seen.add(tuple(int(sc.GetComponent(i, c)) for c in range(min(3, sc.GetNumberOfComponents()))))
            if len(seen) > 50:
                break
        colours = len(seen)
    report(ok and colours > 2, f"{name}: rendered {png} ({colours if colours <= 50 else '> 50'} colours)")


def main():
    result, cases = sys.argv[1], sys.argv[2:]
    try:
        from paraview.simple import GetParaViewSourceVersion

        lines.append(GetParaViewSourceVersion())
    except ImportError:
        lines.append("ParaView (version unknown)")
    for case in cases:
        try:
            check_case(case)
        except Exception as exc:  # noqa: BLE001  (a failure of the client is a test failure)
            report(False, f"{case}: {type(exc).__name__}: {exc}")
    lines.append("PASS" if failures == 0 else f"FAIL ({failures} checks)")
    with open(result, "w") as f:
        f.write("\n".join(lines) + "\n")


main()
