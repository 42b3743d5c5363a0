# Pictures of a sphFoam run's particles, as ParaView opens it: load <case>.pvd, colour the fluid
# sets by velocity magnitude and the wall sets grey, and save a PNG per chosen time. Any case:
# 2D runs are seen from +z, 3D runs from a corner above; the view fits the particles at the
# first time. Run it with any ParaView's pvbatch (xvfb-run without a display):
#   pvbatch bin/renderParticles.py CASE OUTDIR [t ...]
# or in Debian 12's ParaView in its own root (bin/paraviewCheck; the build's libvtk9-dev
# conflicts with the paraview package):
#   bin/paraviewCheck --pvbatch bin/renderParticles.py tutorials/damBreak docs/images 0 0.2
# Without times: four, evenly spread over the run. Pictures: OUTDIR/<case>_t<100 t>.png.
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

from paraview.simple import *


def set_kinds(case):
    """{set name: 'fluid' | 'wall'} from 0/particles.yaml (top-level names and their type)."""
    kinds, current = {}, None
    with open(os.path.join(case, "0", "particles.yaml")) as f:
        for line in f:
            top = re.match(r"^([A-Za-z0-9_.-]+)\s*:(.*)$", line)
            if top:
                current = top.group(1)
                inline = re.search(r"\btype\s*:\s*(fluid|wall)\b", top.group(2))
                if inline:
                    kinds[current] = inline.group(1)
                continue
            typed = re.match(r"^\s+type\s*:\s*(fluid|wall)\b", line)
            if typed and current and current not in kinds:
                kinds[current] = typed.group(1)
    return kinds


def series_names(pvd):
    """The particle sets the series holds, in its order."""
    names = []
    for d in ElementTree.parse(pvd).getroot().iter("DataSet"):
        if d.get("name") not in names:
            names.append(d.get("name"))
    return names


case = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
outdir = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else os.path.join(case, "images"))
name = os.path.basename(case)
pvd = os.path.join(case, name + ".pvd")
if not os.path.isfile(pvd):
    sys.exit("renderParticles.py: no %s: run the case first" % pvd)
os.makedirs(outdir, exist_ok=True)
kinds = set_kinds(case)

reader = PVDReader(FileName=pvd)
steps = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
if len(sys.argv) > 3:
    times = [float(t) for t in sys.argv[3:]]
else:  # first, last and two between, snapped to written times
    times = sorted({min(steps, key=lambda s: abs(s - (steps[0] + k * (steps[-1] - steps[0]) / 3)))
                    for k in range(4)})

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1000, 800]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

# 2D or 3D: whether every particle lies in the plane z = 0 at the first time.
reader.UpdatePipeline(steps[0])
x0, x1, y0, y1, z0, z1 = reader.GetDataInformation().GetBounds()
size = max(x1 - x0, y1 - y0, z1 - z0)
flat = z1 - z0 < 1e-12 * max(size, 1e-300)

fluids = []
for s in series_names(pvd):
    block = ExtractBlock(Input=reader)
    block.Selectors = ["/Root/" + s]
    shown = Show(block, view)
    shown.SetRepresentationType("Points")
    shown.PointSize = 3
    if kinds.get(s) == "wall":
        ColorBy(shown, None)
        shown.AmbientColor = shown.DiffuseColor = [0.45, 0.45, 0.45]
        if not flat:  # in 3D the walls would hide the water: faint, small points
            shown.Opacity = 0.15
            shown.PointSize = 2
    else:
        ColorBy(shown, ("POINTS", "velocity", "Magnitude"))
        fluids.append((block, shown))

# One colour scale for every picture: 0 to the fastest fluid particle at the chosen times.
fastest = 0.0
for t in times:
    for block, _ in fluids:
        block.UpdatePipeline(t)
        info = block.GetDataInformation().GetPointDataInformation().GetArrayInformation("velocity")
        if info:
            fastest = max(fastest, info.GetComponentRange(-1)[1])
lut = GetColorTransferFunction("velocity")
lut.ApplyPreset("Cool to Warm", True)
lut.RescaleTransferFunction(0.0, fastest if fastest > 0 else 1.0)
bar = GetScalarBar(lut, view)
bar.Title = "|U| [m/s]"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
for _, shown in fluids:
    shown.SetScalarBarVisibility(view, True)

text = Text()
label = Show(text, view)
label.Color = [0, 0, 0]
label.WindowLocation = "Upper Center"

# The camera: fitted to every particle at the first time; 2D from +z, 3D from a corner.
centre = [(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2]
if flat:
    view.CameraPosition = [centre[0], centre[1], centre[2] + 2 * size]
    view.CameraFocalPoint = centre
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.55 * max(y1 - y0, (x1 - x0) * 0.8)
else:
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] + 0.9 * size, centre[1] - 1.6 * size, centre[2] + 1.1 * size]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera(False)

for t in times:
    view.ViewTime = t
    text.Text = "%s  t = %g s" % (name, t)
    Render(view)
    picture = os.path.join(outdir, "%s_t%03d.png" % (name, round(100 * t)))
    SaveScreenshot(picture, view, ImageResolution=[1000, 800])
    print("wrote", picture)
