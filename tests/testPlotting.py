"""bin/sphPlot's test (ctest: sphPlot).

   testPlotting.py --solver SPHFOAM --source REPO --work DIR

1. The readers of each function object's format (the header lines as libsph/functionObjects
   writes them), the joining of restarts, the sample (.xy) files and the errors, on small
   files written here.
2. tests/cases/plotting (one of each function object) run by sphFoam in DIR/case; then
   `sphPlot all` must make a PNG (its signature, over 1 kB) for every data file; a bad file,
   a missing one and a missing matplotlib must give a non-zero exit and say what and where;
   a restart's second start-time directory is joined; -follow on an ended run returns.
Run with the interpreter that has matplotlib (tests/CMakeLists.txt finds it)."""
import argparse
import importlib.machinery
import importlib.util
import os
import shutil
import subprocess
import sys

PNG = b"\x89PNG\r\n\x1a\n"
failures = []


def check(ok, what):
    print(("ok      " if ok else "FAILED  ") + what, flush=True)
    if not ok:
        failures.append(what)
    return ok


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    return path


def load_module(path):
    loader = importlib.machinery.SourceFileLoader("sphPlot", path)
    spec = importlib.util.spec_from_loader("sphPlot", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def raises(fn, *needles):
    try:
        fn()
    except Exception as e:  # DataError
        return all(n in str(e) for n in needles), str(e)
    return False, "no error"


def parsing(sp, work):
    """The formats, as the writers (libsph/functionObjects/*.cpp) put them."""
    d = os.path.join(work, "parse")
    shutil.rmtree(d, ignore_errors=True)
    probes_header = ("# Probe 0 (0.584 0.01 0)\n# Probe 1 (0 0.01 0)\n"
                     "#          Probe               0               1\n#              Time\n")
    p = sp.read_table(write(os.path.join(d, "probes/0/p"), probes_header +
                            "               0       931.74981             nan\n"
                            "   0.00031111996       931.74815           1e+03\n"))
    check(p.names == ["Time", "0", "1"] and p.widths == [1, 1, 1] and p.kind == "Probe"
          and p.quantity == "p [Pa]" and p.labels["1"] == "probe 1 (0 0.01 0)"
          and p.rows[1] == [0.00031111996, 931.74815, 1000.0] and p.rows[0][2] != p.rows[0][2],
          "probes p: columns by probe index, the location in the legend, nan read")
    u = sp.read_table(write(os.path.join(d, "probes/0/U"), probes_header +
                            "               0    (0 0 0)    (nan nan nan)\n"
                            "             0.1    (1.5 -2e-3 0)    (0.5 0.25 0)\n"))
    labels = [s.label for s in sp.choose(u, None)[0]]
    check(u.widths == [1, 3, 3] and u.rows[1][1] == [1.5, -0.002, 0.0]
          and labels == ["U_x probe 0 (0.584 0.01 0)", "U_y probe 0 (0.584 0.01 0)",
                         "U_x probe 1 (0 0.01 0)", "U_y probe 1 (0 0.01 0)"],
          "probes U: (x y z) tuples, one line per component (U_z, zero, left out): %s" % labels)
    sel = [s.label for s in sp.choose(u, ["U_z"])[0]]
    check(len(sel) == 2 and all(s.startswith("U_z") for s in sel), "-columns U_z: %s" % sel)
    h = sp.read_table(write(os.path.join(d, "gauges/0/height"),
                            "# Gauge 0 (0.02 0 0)\n# Gauge 1 (0.564 0 0)\n"
                            "#          Gauge               0               1\n"
                            "#              Time   (height above the gauge location, m)\n"
                            "               0     0.099614101               0\n"))
    check(h.names == ["Time", "0", "1"] and h.kind == "Gauge"
          and h.quantity == "height above the gauge location [m]",
          "surfaceElevation: gauges by index, the quantity from the header: %r" % h.quantity)
    f = sp.read_table(write(os.path.join(d, "surge/0/front"),
                            "# origin (0 0 0) direction (1 0 0)\n"
                            "# front: surge front from the origin along the direction [m]\n"
                            "# height: column height on the wall at the origin [m]\n"
                            "#              Time           front          height\n"
                            "               0            0.05     0.099784764\n"))
    check(f.names == ["Time", "front", "height"] and f.units == {"front": "m", "height": "m"},
          "damBreakFront: columns and units %s" % f.units)
    i = sp.read_table(write(os.path.join(d, "integrals/0/integrals"),
                            "# mass [kg], kineticEnergy [J], potentialEnergy [J] (zero at the "
                            "origin), particles, removed (left the domain, so far)\n"
                            "#              Time            mass   kineticEnergy potentialEnergy"
                            "       particles         removed\n"
                            "               0       4.9939783               0       2.4425222"
                            "             200               0\n"))
    panels = {s.unit for s in sp.choose(i, None)[0]}
    check(i.names[1:] == ["mass", "kineticEnergy", "potentialEnergy", "particles", "removed"]
          and panels == {"kg", "J", None},
          "integrals: columns, and a panel per unit %s" % panels)
    forces_header = ("# Time  total_x total_y total_z  pressure_x pressure_y pressure_z  "
                     "viscous_x viscous_y viscous_z\n")
    row = "  ".join(["0"] + ["1 2 0"] * 3) + "\n"
    fo = sp.read_table(write(os.path.join(d, "forces/0/force.dat"),
                             "# Force [N] (2D: N per m of depth) on the wall sets: walls\n"
                             + forces_header + row))
    chosen = [s.column for s in sp.choose(fo, None)[0]]
    check(len(fo.names) == 10 and fo.quantity == "Force [N]" and "total_z" not in chosen
          and len(chosen) == 6, "forces force.dat: 9 columns, zero z left out: %s" % chosen)
    check([s.column for s in sp.choose(fo, ["pressure"])[0]] ==
          ["pressure_x", "pressure_y", "pressure_z"], "-columns pressure: its three components")
    mo = sp.read_table(write(os.path.join(d, "forces/0/moment.dat"),
                             "# Moment [N m] about CofR (0.1 0 0)\n" + forces_header + row))
    check(mo.quantity == "Moment [N m]", "forces moment.dat: %r" % mo.quantity)

    # A restart: postProcessing/NAME/0 and NAME/0.2, the later start replacing 0.2 on.
    head = "# Time a\n"
    write(os.path.join(d, "restart/0/x"), head + "0 0\n0.1 1\n0.2 2\n0.3 3\n")
    write(os.path.join(d, "restart/0.2/x"), head + "0.2 20\n0.4 40\n")
    [t] = sp.resolve(os.path.join(d, "restart"), d)
    j = sp.load(t)
    check([r[0] for r in j.rows] == [0, 0.1, 0.2, 0.4] and [r[1] for r in j.rows] == [0, 1, 20, 40]
          and t.default_output(None) == os.path.join(d, "restart", "0", "x.png"),
          "restart: joined in time order, the later start wins: %s" % j.rows)
    write(os.path.join(d, "part/0/x"), head + "0 0\n0.1 1\n0.2 2\n0.3 3\n")
    write(os.path.join(d, "part/0.1/x"), head + "0.1 10\n0.2 20\n")  # -postProcess -time 0.1:0.2
    j = sp.load(sp.resolve(os.path.join(d, "part"), d)[0])
    check([r[1] for r in j.rows] == [0, 10, 20, 3],
          "a later start over part of the times: the earlier's rows after it stay: %s" % j.rows)
    write(os.path.join(d, "restart/0.4/x"), head)  # a restart that wrote its header only
    check(len(sp.load(sp.resolve(os.path.join(d, "restart"), d)[0]).rows) == 4,
          "restart: a start-time directory with a header only is left out")

    # Sample files (sets): the latest time, against the distance.
    write(os.path.join(d, "lines/0.1/lineA_p_U.xy"), "# distance p U\n0 1 (0 0 0)\n")
    write(os.path.join(d, "lines/0.2/lineA_p_U.xy"),
          "# distance p U\n0 1 (0 0 0)\n0.5 2 (1 0 0)\n")
    write(os.path.join(d, "lines/0.2/lineB_p.xy"), "0 0 0 5\n0 3 0 6\n0 3 4 7\n")  # x y z p
    write(os.path.join(d, "lines/0.2/lineC_U.xy"),  # as libsph/functionObjects/Sets.cpp
          "# sets lines: line lineC from (0 0.01 0) to (0.2 0.01 0), 3 points\n"
          "#              x             U_x             U_y             U_z\n"
          "               0             nan             nan             nan\n"
          "             0.1             0.5           -0.25               0\n"
          "             0.2             1.5               0               0\n")
    targets = sp.resolve(os.path.join(d, "lines"), d)
    c = sp.load(targets[2])
    chosen = [s.label for s in sp.choose(c, None)[0]]
    check(c.names == ["x", "U_x", "U_y", "U_z"] and chosen == ["U_x", "U_y"]
          and c.units["U_x"] == "m/s", "sets (Sets.cpp's header, axis x): %s" % chosen)
    a = sp.load(targets[0])
    b = sp.load(targets[1])
    check([t.kind for t in targets] == ["profile"] * 3 and a.time == 0.2
          and len(a.rows) == 2 and a.units == {"p": "Pa", "U": "m/s"},
          "sets: the latest time's profile, units by field")
    check(b.names == ["distance", "p"] and [r[0] for r in b.rows] == [0, 3, 7],
          "sets without a header, x y z: the distance along the points %s" % b.rows)

    # Errors name the file and the line.
    bad = write(os.path.join(d, "bad/0/p"), probes_header + "0 1 2\n0.1 1 x\n")
    ok, msg = raises(lambda: sp.read_table(bad), bad + ":6:", "'x'")
    check(ok, "a bad number: " + msg)
    ragged = write(os.path.join(d, "bad/0/q"), "# Time a b\n0 1 2\n0.1 1\n0.2 1 2\n")
    ok, msg = raises(lambda: sp.read_table(ragged), ragged + ":3:", "2 columns")
    check(ok, "a short row: " + msg)
    named = write(os.path.join(d, "bad/0/r"), "# Time a b c\n0 1 2\n")
    ok, msg = raises(lambda: sp.read_table(named), named + ":1:", "4 columns")
    check(ok, "a header that names other columns: " + msg)
    empty = write(os.path.join(d, "bad/0/s"), "")
    ok, msg = raises(lambda: sp.read_table(empty), empty, "empty")
    check(ok, "an empty file: " + msg)
    only = write(os.path.join(d, "bad/0/t"), "# Time a\n")
    ok, msg = raises(lambda: sp.read_table(only), only, "no data rows")
    check(ok, "a header only: " + msg)
    partial = write(os.path.join(d, "bad/0/u"), "# Time a\n0 1\n0.1 2\n0.2 ")
    check(len(sp.read_table(partial).rows) == 2, "a last line being written is skipped")


def png_ok(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError:
        return False
    return data[:8] == PNG and len(data) > 1024


def run(cmd, env=None, timeout=120):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=timeout)
    return r.returncode, r.stdout + r.stderr


def end_to_end(args, work):
    plot = [sys.executable, os.path.join(args.source, "bin", "sphPlot")]
    case = os.path.join(work, "case")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(args.source, "tests", "cases", "plotting"), case)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    with open(os.path.join(case, "log.sphFoam"), "w") as log:
        rc = subprocess.run([args.solver, "-case", case], stdout=log, stderr=subprocess.STDOUT,
                            env=env, timeout=120).returncode
    if not check(rc == 0, "sphFoam ran tests/cases/plotting (exit status %d)" % rc):
        return
    post = os.path.join(case, "postProcessing")
    expected = {"wallPressure/0/p", "wallPressure/0/U", "gauges/0/height", "surge/0/front",
                "integrals/0/integrals", "wallForce/0/force.dat", "wallForce/0/moment.dat"}
    data = {os.path.relpath(os.path.join(r, f), post) for r, _, fs in os.walk(post) for f in fs}
    check(data == expected, "every function object wrote its files: %s" % sorted(data))

    rc, out = run(plot + ["-case", case, "all"])
    check(rc == 0, "sphPlot all: exit status %d\n%s" % (rc, out))
    for f in sorted(data):
        png = os.path.join(post, os.path.splitext(f)[0] + ".png")
        check(png_ok(png), "a PNG for %s: %s" % (f, os.path.relpath(png, case)))

    outdir = os.path.join(work, "pictures")
    shutil.rmtree(outdir, ignore_errors=True)
    rc, out = run(plot + ["-case", case, "-d", outdir])
    check(rc == 0 and sorted(os.listdir(outdir)) ==
          ["gauges_height.png", "integrals_integrals.png", "surge_front.png",
           "wallForce_force.png", "wallForce_moment.png", "wallPressure_U.png",
           "wallPressure_p.png"], "-d OUTDIR: NAME_FILE.png, no file argument: all")
    one = os.path.join(work, "one.png")
    rc, out = run(plot + ["-case", case, "-o", one, "-columns", "U_x", "-title", "U_x",
                          "-logscale", "postProcessing/wallPressure/0/U"])
    check(rc == 0 and png_ok(one), "-o, -columns, -title, -logscale: %s" % out.strip())
    rc, out = run(plot + ["-case", case, "-columns", "nonsense", "surge"])
    check(rc != 0 and "nonsense" in out and "front" in out,
          "-columns naming no column: an error listing the columns: %s" % out.strip())

    # A bad file among good ones: the others are still plotted, the exit status says so.
    bad = os.path.join(post, "broken", "0", "p")
    write(bad, "# Time a b\n0 1 2\n0.1 1 oops\n")
    rc, out = run(plot + ["-case", case, bad])
    check(rc != 0 and bad + ":3:" in out, "a bad file: non-zero exit, file and line: %s"
          % out.strip())
    os.remove(os.path.join(post, "surge", "0", "front.png"))
    rc, out = run(plot + ["-case", case, "all"])
    check(rc != 0 and bad in out and png_ok(os.path.join(post, "surge", "0", "front.png")),
          "all with a bad file: non-zero exit naming it, the good files plotted")
    shutil.rmtree(os.path.join(post, "broken"))
    rc, out = run(plot + ["-case", case, "postProcessing/nothere/0/p"])
    check(rc != 0 and "nothere/0/p" in out, "a missing file: %s" % out.strip())
    fake = os.path.join(work, "no-matplotlib", "matplotlib")
    write(os.path.join(fake, "__init__.py"), "raise ImportError('No module named matplotlib')\n")
    rc, out = run(plot + ["-case", case], env=dict(os.environ, SPHPLOT_REEXEC="1",
                                                   PYTHONPATH=os.path.dirname(fake)))
    check(rc != 0 and "apt-get install python3-matplotlib" in out,
          "no matplotlib: what to install: %s" % out.strip())
    rc, out = run(plot + ["-h"])
    check(rc == 0 and "usage: sphPlot" in out and "-follow" in out, "-h prints the usage")

    # -follow on a run that has ended (log.sphFoam ends with End): one update, then it stops.
    rc, out = run(plot + ["-case", case, "-follow", "-interval", "0.2", "surge"],
                  env=dict(os.environ, DISPLAY="", WAYLAND_DISPLAY=""), timeout=60)
    check(rc == 0 and "End" in out, "-follow stops at the log's End: %s" % out.strip())

    # A restart to 0.3: postProcessing/NAME/0.2/ beside NAME/0, joined in one plot.
    ctrl = os.path.join(case, "system", "controlDict.yaml")
    with open(ctrl) as f:
        text = f.read()
    text = text.replace("startTime: 0\n", "startFrom: latestTime\nstartTime: 0\n")
    with open(ctrl, "w") as f:
        f.write(text.replace("endTime: 0.2\n", "endTime: 0.3\n"))
    with open(os.path.join(case, "log.sphFoam"), "w") as log:
        rc = subprocess.run([args.solver, "-case", case], stdout=log, stderr=subprocess.STDOUT,
                            env=env, timeout=120).returncode
    starts = sorted(os.listdir(os.path.join(post, "integrals")))
    check(rc == 0 and starts == ["0", "0.2"], "the restart wrote integrals/0.2: %s" % starts)
    rc, out = run(plot + ["-case", case, "integrals"])
    check(rc == 0 and "(+ 0.2)" in out and png_ok(os.path.join(post, "integrals", "0",
                                                               "integrals.png")),
          "the restart joined: %s" % out.strip())


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--solver", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    args = p.parse_args()
    work = os.path.abspath(args.work)
    os.makedirs(work, exist_ok=True)
    sp = load_module(os.path.join(args.source, "bin", "sphPlot"))
    parsing(sp, work)
    end_to_end(args, work)
    if failures:
        print("\n%d check(s) failed:\n  %s" % (len(failures), "\n  ".join(failures)))
        return 1
    print("\nevery check passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
