# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Tests of the swimfoam package against files in the writers' formats
with known values (run by ctest as "python: swimfoam")."""

import math
import os

import numpy as np
import pytest

import swimfoam

# swimmerMotion::writeBodyRow's header and row layout
BODY_HEADER = (
    "# swimmerMotion body history; forces and motion along the swimming"
    " direction (-1 0 0)\n"
    "# time [s]  position [m]  speed [m/s]  acceleration [m/s^2]  Fpressure"
    " [N]  Fviscous [N]  F [N]  couplingIterations  couplingResidual"
    " [m/s^2]\n")
BODY_NAMES = ["time", "position", "speed", "acceleration", "Fpressure",
              "Fviscous", "F", "couplingIterations", "couplingResidual"]


def body_row(t):
    """A row of known values: x = t^2, U = 2 t, a = 2, F = Fp + Fv."""
    return [t, t*t, 2*t, 2.0, 3*t, -t, 3*t + -t, 3, 1e-7]


def write_body(path, times, cut_last=False):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(BODY_HEADER)
        for t in times:
            f.write(" ".join(repr(v) for v in body_row(t)) + "\n")
        if cut_last:
            f.write("%r %r" % (times[-1] + 0.01, 1.0))  # killed mid-line


def test_body_columns_by_header(tmp_path):
    path = str(tmp_path / "body.dat")
    times = [0.01*k for k in range(1, 11)]
    write_body(path, times, cut_last=True)
    table = swimfoam.read_table(path)
    assert table.names == BODY_NAMES
    assert table.rows() == 10  # the cut line is left out
    np.testing.assert_array_equal(table["time"], times)
    np.testing.assert_array_equal(table["position"], [t*t for t in times])
    np.testing.assert_array_equal(table["F"],
                                  table["Fpressure"] + table["Fviscous"])
    assert "direction (-1 0 0)" in table.header[0]
    np.testing.assert_array_equal(swimfoam.header_vector(table, "direction"),
                                  [-1, 0, 0])
    assert swimfoam.header_vector(table, "position") is None
    np.testing.assert_array_equal(table.array("time", "speed")[:, 1],
                                  [2*t for t in times])
    assert table.array().shape == (10, 9)


def test_bad_row_inside_is_an_error(tmp_path):
    path = tmp_path / "body.dat"
    path.write_text(BODY_HEADER + "0.1 1 2\n"
                    + " ".join(repr(v) for v in body_row(0.2)) + "\n")
    with pytest.raises(ValueError, match="body.dat:3: 3 values, the header"
                                         " names 9"):
        swimfoam.read_table(str(path))


def test_swimming_performance_columns(tmp_path):
    # swimmingPerformance::writeColumns: a numbered list, then the names
    path = str(tmp_path / "swimmingPerformance.dat")
    with open(path, "w") as f:
        f.write("# swimmingPerformance swimPerf: one row per time step\n"
                "# rho = 1000 kg/m^3, nu = 1e-06 m^2/s; coefficients ...\n"
                "# Columns:\n"
                "#   1  time [s]  time\n"
                "#   2  x [m]  position of the body along e\n"
                "#   3  U [m/s]  swimming speed along e\n"
                "# time x U\n"
                "0.1\t0.5\t-0.25\n"
                "0.2\t0.75\t1e-3\n")
    table = swimfoam.read_table(path)
    assert table.names == ["time", "x", "U"]
    assert table["U"][0] == -0.25 and table["U"][1] == 1e-3
    assert table.last() == {"time": 0.2, "x": 0.75, "U": 1e-3}


def test_openfoam_force_file(tmp_path):
    # v1912 forces::writeIntegratedHeader and its vector rows
    path = str(tmp_path / "force.dat")
    with open(path, "w") as f:
        f.write("# Force\n# CofR                : (0 0 0)\n#\n"
                "# Time          \t(total_x total_y total_z)\t"
                "(pressure_x pressure_y pressure_z)\t"
                "(viscous_x viscous_y viscous_z)\n"
                "0.5\t(3 2 1)\t(2 1.5 1)\t(1 0.5 0)\n")
    table = swimfoam.read_table(path)
    assert table.names[:4] == ["Time", "total_x", "total_y", "total_z"]
    assert len(table.names) == 10
    assert table["total_x"][0] == table["pressure_x"][0] + table["viscous_x"][0]
    assert table["viscous_y"][0] == 0.5


def test_restart_segments_joined(tmp_path):
    # a run from 0 that went on to 0.08 past its last write at 0.05, restarted
    # at 0.05 (rows from 0.06): the restart supersedes 0.06..0.08
    case = str(tmp_path)
    base = os.path.join(case, "postProcessing", "swimmerMotion")
    write_body(os.path.join(base, "0", "body.dat"),
               [0.01*k for k in range(1, 9)])
    write_body(os.path.join(base, "0.05", "body.dat"),
               [0.05 + 0.01*k for k in range(1, 6)])
    # a folder that is not a time and one without the file are ignored
    os.makedirs(os.path.join(base, "notATime"))
    os.makedirs(os.path.join(base, "1"))
    history = swimfoam.body_history(case)
    np.testing.assert_allclose(history["time"],
                               [0.01*k for k in range(1, 11)], rtol=1e-12)
    assert np.all(np.diff(history["time"]) > 0)
    np.testing.assert_allclose(history["speed"], 2*history["time"])
    assert [s for s, _ in swimfoam.segments(case, "swimmerMotion",
                                            "body.dat")] == [0, 0.05]


def test_school_body_history_per_swimmer(tmp_path):
    # each swimmer of a school has its own folder; the unnamed history is
    # not among them
    case = str(tmp_path)
    base = os.path.join(case, "postProcessing", "swimmerMotion")
    write_body(os.path.join(base, "leader", "0", "body.dat"), [0.01, 0.02])
    write_body(os.path.join(base, "follower", "0", "body.dat"),
               [0.01, 0.02, 0.03])
    assert swimfoam.body_history(case, "leader").rows() == 2
    assert swimfoam.body_history(case, "follower").rows() == 3
    with pytest.raises(FileNotFoundError, match="swimmerMotion/<time>"):
        swimfoam.body_history(case)


def test_cycles_joined_by_their_end(tmp_path):
    # cycles.dat: the restart at 1 supersedes the cycle [1, 1.5] that the
    # first segment completed after its last write
    case = str(tmp_path)
    for start, cycles in (("0", [(0, 0, 0.5), (1, 0.5, 1), (2, 1, 1.5)]),
                          ("1", [(2, 1, 1.5), (3, 1.5, 2)])):
        d = os.path.join(case, "postProcessing", "swimPerf", start)
        os.makedirs(d)
        with open(os.path.join(d, "cycles.dat"), "w") as f:
            f.write("# cycle tStart tEnd U\n")
            for k, t0, t1 in cycles:
                f.write("%d %g %g %g\n" % (k, t0, t1, 10*k + float(start)))
    cycles = swimfoam.read_series(case, "swimPerf", "cycles.dat")
    assert list(cycles["cycle"]) == [0, 1, 2, 3]
    assert list(cycles["U"]) == [0, 10, 21, 31]


def test_unflushed_restart_segment_is_skipped(tmp_path):
    # a restarted run whose cycles.dat is still empty (nothing flushed yet:
    # no cycle completed since the restart) adds no rows and is no error
    case = str(tmp_path)
    d0 = os.path.join(case, "postProcessing", "swimPerf", "0")
    d2 = os.path.join(case, "postProcessing", "swimPerf", "2")
    os.makedirs(d0)
    os.makedirs(d2)
    with open(os.path.join(d0, "cycles.dat"), "w") as f:
        f.write("# cycle tStart tEnd U\n0 0 1 0.1\n1 1 2 0.2\n")
    open(os.path.join(d2, "cycles.dat"), "w").close()
    cycles = swimfoam.read_series(case, "swimPerf", "cycles.dat")
    assert list(cycles["cycle"]) == [0, 1]
    assert [s for s, _ in swimfoam.segments(case, "swimPerf", "cycles.dat")] == [0]


def test_missing_series_names_the_file(tmp_path):
    with pytest.raises(FileNotFoundError, match="swimmerMotion/<time>/body"):
        swimfoam.body_history(str(tmp_path))


def test_csv_and_summary(tmp_path):
    curve = tmp_path / "ribbonFin.csv"
    curve.write_text("slip,speed,efficiency\n0.25,0.075,0.5\n0.5,0.15,0.25\n")
    table = swimfoam.read_csv(str(curve))
    assert table.names == ["slip", "speed", "efficiency"]
    np.testing.assert_array_equal(table["speed"], [0.075, 0.15])
    summary = tmp_path / "ribbonFinSummary.csv"
    summary.write_text("quantity,value,unit\nwaveSpeed,0.3,m/s\nslip,0.4,-\n")
    assert swimfoam.read_quantities(str(summary)) == {"waveSpeed": 0.3,
                                                      "slip": 0.4}


def test_volFieldValue_operation_is_one_column(tmp_path):
    path = tmp_path / "volFieldValue.dat"
    path.write_text("# Volume field value\n# Time        \tvolAverage(magU) \tmax(p)\n"
                    "0.01\t0.5\t2\n0.02\t0.25\t3\n")
    table = swimfoam.read_table(str(path))
    assert table.names == ["Time", "volAverage(magU)", "max(p)"]
    assert table.last() == {"Time": 0.02, "volAverage(magU)": 0.25, "max(p)": 3}


def test_header_of_ascii_and_binary_files(tmp_path):
    path = tmp_path / "swimmerBodyState"
    path.write_bytes(b"/* banner */\nFoamFile\n{\n    version     2.0;\n"
                     b"    format      binary;\n    class       dictionary;\n"
                     b"    location    \"0.05/uniform\";\n    object      swimmerBodyState;\n}\n"
                     b"position\n\x00\x01\xff;\n")
    header = swimfoam.read_header(str(path))
    assert header["format"] == "binary" and header["class"] == "dictionary"
    assert header["object"] == "swimmerBodyState"
    assert header["location"] == '"0.05/uniform"'
    (tmp_path / "U").write_text("FoamFile { version 2.0; class volVectorField; object U; }\n")
    assert swimfoam.read_header(str(tmp_path / "U"))["format"] == "ascii"


def test_written_table_read_back(tmp_path):
    path = str(tmp_path / "speed.dat")
    third = 1/3
    swimfoam.write_table(path, {"tStart [s]": [0, 0.5], "U [m/s]": [third, 2],
                                "Re": [1e5, 2e5]}, ["periods of a run"])
    table = swimfoam.read_table(path)
    assert table.names == ["tStart", "U", "Re"]
    assert table.header[0] == "periods of a run"
    assert table["U"][0] == third   # every digit
    np.testing.assert_array_equal(table["Re"], [1e5, 2e5])
    swimfoam.write_table(path, {"St": 0.25, "f": 2})
    assert swimfoam.read_table(path).last() == {"St": 0.25, "f": 2}
    with pytest.raises(ValueError, match="different lengths"):
        swimfoam.write_table(path, {"a": [1, 2], "b": [1]})
    with pytest.raises(ValueError, match="not one word"):
        swimfoam.write_table(path, {"a b": [1]})


def test_step_time_leaves_out_the_first_step(tmp_path):
    d = tmp_path / "postProcessing" / "solverCost" / "0"
    d.mkdir(parents=True)
    (d / "solverIterations.dat").write_text(
        "# Time p_solves p_iters p_min p_max p_final cpuTime clockTime\n"
        "0.1 2 10 4 6 1e-7 5.0 5.5\n0.2 2 10 4 6 1e-7 0.25 0.3\n"
        "0.3 2 10 4 6 1e-7 0.75 0.8\n")
    assert swimfoam.step_time(str(tmp_path)) == 0.5
    assert swimfoam.solver_cost(str(tmp_path)) == (6.0, 3)


DICT = """FoamFile
{
    version 2.0; format ascii; class dictionary; object dynamicMeshDict;
}
#include "caseSettings"
L 0.2;    // variables: a regex reader would not see their values
swimmerMotionCoeffs
{
    kinematics
    {
        type        travellingWave;
        length      $L;
        /* wavelength 7; (a comment) */
        wavelength  $lambda;   // lambda [m]
        frequency   2;
        amplitudeOfHeave 0.7957747155;
        direction   (-1 0 0.3333333333333333);
        inletValue  uniform (0.05 0 -2e-3);
    }
}
"""


@pytest.fixture
def dictionary(tmp_path):
    path = tmp_path / "dynamicMeshDict"
    path.write_text(DICT)
    (tmp_path / "caseSettings").write_text("lambda 0.19;\n")
    return str(path)


def test_dictionary_through_foamDictionary(dictionary):
    k = swimfoam.Dictionary(dictionary, "swimmerMotionCoeffs/kinematics")
    assert k.word("type") == "travellingWave"
    assert k.scalar("length") == 0.2
    assert math.isclose(k.scalar("wavelength"), 0.19, rel_tol=1e-12)
    assert k.scalar("frequency") == 2
    # every digit, not foamDictionary's default 6
    assert k.scalar("amplitudeOfHeave") == 0.7957747155
    assert k.vector("direction") == (-1, 0, 0.3333333333333333)
    assert k.vector("inletValue") == (0.05, 0, -2e-3)
    assert k.found("frequency") and not k.found("amplitude")
    assert k.scalar("amplitude", default=0.1) == 0.1
    assert set(k.keywords()) == {"type", "length", "wavelength", "frequency",
                                 "amplitudeOfHeave", "direction", "inletValue"}


def test_scalar_lists_through_foamDictionary(tmp_path):
    path = tmp_path / "mechanisms"
    path.write_text("FoamFile { version 2.0; format ascii; class dictionary;"
                    " object mechanisms; }\n"
                    "back { lengths 1(0.29); } front { lengths (0.1 0.19); }\n"
                    "three { lengths 3(0.1 0.09 0.1); } bad { lengths (a b); }\n")
    d = swimfoam.Dictionary(str(path))
    assert d.keywords() == ["back", "front", "three", "bad"]   # no FoamFile
    assert d.sub("back").scalar_list("lengths") == [0.29]
    assert d.scalar_list("front/lengths") == [0.1, 0.19]
    assert d.scalar_list("three/lengths") == [0.1, 0.09, 0.1]
    with pytest.raises(swimfoam.dictionary.DictionaryError,
                       match="bad/lengths.*not a list of numbers"):
        d.scalar_list("bad/lengths")


def test_dictionary_errors_name_the_entry(dictionary):
    k = swimfoam.Dictionary(dictionary, "swimmerMotionCoeffs/kinematics")
    with pytest.raises(swimfoam.dictionary.DictionaryError, match="amplitude"):
        k.scalar("amplitude")
    with pytest.raises(swimfoam.dictionary.DictionaryError,
                       match="type is 'travellingWave', not a number"):
        k.scalar("type")
    with pytest.raises(swimfoam.dictionary.DictionaryError,
                       match="type is 'travellingWave', not a vector"):
        k.vector("type")


def test_step_noise_closed_form():
    # a line plus +-a on alternate samples: the 11-sample centred average
    # keeps the line and -+a/11 of the alternation (six of the eleven
    # samples have the centre's opposite sign), so the residual is +-12a/11
    # wherever the window fits; a line alone has none
    ts = np.arange(100)*0.01
    a = 0.3
    line = 2 + 5*ts
    alternating = line + a*(-1.0)**np.arange(100)
    assert math.isclose(swimfoam.step_noise(ts, alternating, 0.2, 0.8), 12*a/11, rel_tol=1e-12)
    assert swimfoam.step_noise(ts, line, 0, 1) < 1e-13
    assert math.isnan(swimfoam.step_noise(ts, line, 0, 0.05))
    with pytest.raises(ValueError, match="window 10"):
        swimfoam.step_noise(ts, line, 0, 1, window=10)


def test_period_means_closed_form():
    # U = 1 + sin(2 pi t/T) sampled from one step after 0: every full
    # period's mean is 1 (trapezoidal rule exact for a full sine period)
    T, dt = 0.5, 0.5/200
    ts = [dt*k for k in range(1, 601)]
    us = [1 + math.sin(2*math.pi*t/T) for t in ts]
    means = swimfoam.period_means(ts, us, T)
    assert [(a, b) for a, b, _ in means] == [(0, 0.5), (0.5, 1.0), (1.0, 1.5)]
    for _, _, m in means[1:]:
        assert math.isclose(m, 1, rel_tol=1e-12)
    # the first period lacks the sample at t = 0 only
    assert abs(means[0][2] - 1) < 2*dt


PROFILE = """FoamFile {{ version 2.0; format ascii; class dictionary; object profiling; }}
profiling
{{
    trigger0 {{ id 0; description "application::main"; calls 1; totalTime {main}; childTime 0; active true; }}
    trigger1 {{ id 1; parentId 0; description "time.run() case"; calls {steps}; totalTime {loop}; childTime 0; active true; }}
    trigger2 {{ id 2; parentId 1; description "fvMatrix::solve.p"; calls {solves}; totalTime {p}; childTime 0; active false; }}
    trigger3 {{ id 3; parentId 1; description "fvMatrix::solve.U"; calls {steps}; totalTime {u}; childTime 0; active false; }}
}}
"""


def test_profiling_window(tmp_path):
    from swimfoam.profiling import read_profiling, difference, children
    a, b = tmp_path / "a", tmp_path / "b"
    a.write_text(PROFILE.format(main=2.0, loop=1.5, steps=3, solves=12, p=0.75, u=0.25))
    b.write_text(PROFILE.format(main=5.0, loop=4.5, steps=6, solves=24, p=2.25, u=0.5))
    early, late = read_profiling(str(a)), read_profiling(str(b))
    assert late[("application::main", "time.run() case", "fvMatrix::solve.p")].calls == 24
    window = difference(late, early)
    # the running application keeps its calls, its time is the window's
    main = window[("application::main",)]
    assert main.calls == 1 and main.total == pytest.approx(3.0)
    loop = ("application::main", "time.run() case")
    assert window[loop].calls == 3 and window[loop].total == pytest.approx(3.0)
    kids = children(window, loop)
    assert [k.description for k in kids] == ["fvMatrix::solve.p", "fvMatrix::solve.U"]
    assert kids[0].calls == 12 and kids[0].total == pytest.approx(1.5)
    assert kids[1].total == pytest.approx(0.25) and kids[1].depth == 2
FOAM_HEADER = """/* a comment */
FoamFile
{
    version     2.0;
    format      %s;
    class       %s;
    location    "constant/polyMesh";
    object      points;
}
// another comment

"""


def test_vector_list_ascii_binary_and_field(tmp_path):
    pts = np.array([[0, 0, 0], [1.5, -2, 3e-7], [0.1, 0.2, 0.3]])
    ascii = tmp_path / "points"
    ascii.write_text(FOAM_HEADER % ("ascii", "vectorField") + "3\n(\n"
                     + "".join("(%r %r %r)\n" % tuple(p) for p in pts)
                     + ")\n")
    assert np.array_equal(swimfoam.read_vector_list(str(ascii)), pts)

    binary = tmp_path / "pointsBinary"
    binary.write_bytes((FOAM_HEADER % ("binary", "vectorField")).encode()
                       + b"3\n(" + pts.astype("<f8").tobytes() + b")\n")
    assert np.array_equal(swimfoam.read_vector_list(str(binary)), pts)

    field = tmp_path / "C"
    field.write_text(FOAM_HEADER % ("ascii", "volVectorField")
                     + "dimensions [0 1 0 0 0 0 0];\n\n"
                     + "internalField   nonuniform List<vector> \n3\n(\n"
                     + "".join("(%r %r %r)\n" % tuple(p) for p in pts)
                     + ")\n;\n\nboundaryField\n{\n}\n")
    assert np.array_equal(swimfoam.read_vector_list(str(field)), pts)

    short = tmp_path / "short"
    short.write_text(FOAM_HEADER % ("ascii", "vectorField")
                     + "3\n(\n(0 0 0)\n(1 1 1)\n)\n")
    with pytest.raises(swimfoam.fields.FieldError, match="vector 2 of 3"):
        swimfoam.read_vector_list(str(short))


def test_scalar_label_and_face_lists_ascii_and_binary(tmp_path):
    v = np.array([0.25, -1.5e-9, 3.0])
    field = tmp_path / "V"
    field.write_text(FOAM_HEADER % ("ascii", "volScalarField")
                     + "dimensions [0 3 0 0 0 0 0];\n\n"
                     + "internalField   nonuniform List<scalar> \n3\n(\n"
                     + "".join("%r\n" % x for x in v)
                     + ")\n;\n\nboundaryField\n{\n}\n")
    assert np.array_equal(swimfoam.read_scalar_list(str(field)), v)
    binary = tmp_path / "Vbinary"
    binary.write_bytes((FOAM_HEADER % ("binary", "volScalarField")).encode()
                       + b"dimensions [0 3 0 0 0 0 0];\n"
                       + b"internalField nonuniform List<scalar> 3("
                       + v.astype("<f8").tobytes() + b");\n"
                       + b"boundaryField\n{\n}\n")
    assert np.array_equal(swimfoam.read_scalar_list(str(binary)), v)
    uniform = tmp_path / "uniform"
    uniform.write_text(FOAM_HEADER % ("ascii", "volScalarField")
                       + "internalField uniform 1;\n")
    with pytest.raises(swimfoam.fields.FieldError,
                       match="not a nonuniform List<scalar>"):
        swimfoam.read_scalar_list(str(uniform))

    owner = np.array([0, 0, 1, 7], dtype=np.int32)
    ascii = tmp_path / "owner"
    ascii.write_text(FOAM_HEADER % ("ascii", "labelList")
                     + "4\n(\n0\n0\n1\n7\n)\n")
    assert np.array_equal(swimfoam.read_label_list(str(ascii)), owner)
    binary = tmp_path / "ownerBinary"
    binary.write_bytes((FOAM_HEADER % ("binary", "labelList")).encode()
                       + b"4(" + owner.astype("<i4").tobytes() + b")\n")
    assert np.array_equal(swimfoam.read_label_list(str(binary)), owner)
    bad = tmp_path / "bad"
    bad.write_text(FOAM_HEADER % ("ascii", "labelList") + "2\n(\n0 x\n)\n")
    with pytest.raises(swimfoam.fields.FieldError, match="label 1 of 2"):
        swimfoam.read_label_list(str(bad))

    faces = [[0, 1, 2, 3], [4, 5, 6], [1, 2, 6, 5]]
    ascii = tmp_path / "faces"
    ascii.write_text(FOAM_HEADER % ("ascii", "faceList") + "3\n(\n"
                     + "".join("%d(%s)\n" % (len(f), " ".join(map(str, f)))
                               for f in faces) + ")\n")
    assert swimfoam.read_face_list(str(ascii)) == faces
    offsets = np.array([0, 4, 7, 11], dtype="<i4")
    labels = np.array(sum(faces, []), dtype="<i4")
    binary = tmp_path / "facesBinary"
    binary.write_bytes((FOAM_HEADER % ("binary", "faceCompactList")).encode()
                       + b"4(" + offsets.tobytes() + b")\n11("
                       + labels.tobytes() + b")\n")
    assert swimfoam.read_face_list(str(binary)) == faces


def test_boundary_patches(tmp_path):
    boundary = tmp_path / "boundary"
    boundary.write_text(FOAM_HEADER % ("ascii", "polyBoundaryMesh")
                        + "2\n(\n    foil\n    {\n        type wall;\n"
                        "        inGroups 1(wall); // a comment\n"
                        "        nFaces 12;\n        startFace 340;\n    }\n"
                        "    frontAndBack { type empty; nFaces 400;"
                        " startFace 352; }\n)\n")
    patches = swimfoam.fields.read_boundary(str(boundary))
    assert list(patches) == ["foil", "frontAndBack"]
    assert patches["foil"] == {"type": "wall", "inGroups": "1 ( wall )",
                               "nFaces": "12", "startFace": "340"}
    assert patches["frontAndBack"]["startFace"] == "352"
    short = tmp_path / "short"
    short.write_text(FOAM_HEADER % ("ascii", "polyBoundaryMesh")
                     + "2\n(\n foil { type wall; }\n)\n")
    with pytest.raises(swimfoam.fields.FieldError, match="entry 1 of 2"):
        swimfoam.fields.read_boundary(str(short))


def test_cell_zones_ascii_and_binary(tmp_path):
    ascii = tmp_path / "cellZones"
    ascii.write_text(FOAM_HEADER % ("ascii", "regIOobject")
                     + "2\n(\nblock\n{\n    type cellZone;\n"
                     "cellLabels List<label> 3(4 5 9);\n}\n\n"
                     "empty { type cellZone; cellLabels List<label> 0(); }\n)\n")
    zones = swimfoam.fields.read_cell_zones(str(ascii))
    assert list(zones) == ["block", "empty"]
    assert zones["block"].tolist() == [4, 5, 9] and zones["empty"].size == 0
    binary = tmp_path / "cellZonesBinary"
    binary.write_bytes((FOAM_HEADER % ("binary", "regIOobject")).encode()
                       + b"1\n(\nblock\n{\n    type cellZone;\n"
                       + b"cellLabels List<label> 3("
                       + np.array([4, 5, 9], dtype="<i4").tobytes()
                       + b");\n}\n)\n")
    assert swimfoam.fields.read_cell_zones(str(binary))["block"].tolist() \
        == [4, 5, 9]


def _block_mesh(tmp_path, vertices, blocks):
    """blockMesh of the given vertices and blocks (blockMeshDict text) in
    tmp_path, points written in binary; the polyMesh directory"""
    import shutil
    import subprocess
    if shutil.which("blockMesh") is None:
        pytest.skip("no blockMesh (source swimFoam's etc/bashrc)")
    (tmp_path / "system").mkdir()
    (tmp_path / "system" / "controlDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; "
        "object controlDict; }\napplication none; startTime 0; endTime 1; "
        "deltaT 1; writeControl timeStep; writeInterval 1; writeFormat binary;\n")
    (tmp_path / "system" / "blockMeshDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; "
        "object blockMeshDict; }\nvertices (%s);\nblocks (%s);\n"
        "boundary ();\n" % (vertices, blocks))
    subprocess.run(["blockMesh", "-case", str(tmp_path)], check=True,
                   capture_output=True)
    return str(tmp_path / "constant/polyMesh")


_CUBE = "(0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1)"


def test_vector_list_of_a_blockMesh(tmp_path):
    # The points blockMesh writes for a unit cube of 2 x 1 x 1 cells: the
    # 12 corners at x in {0, 0.5, 1}, y and z in {0, 1}
    mesh = _block_mesh(tmp_path, _CUBE,
                       "hex (0 1 2 3 4 5 6 7) (2 1 1) simpleGrading (1 1 1)")
    p = swimfoam.read_vector_list(mesh + "/points")
    expected = {(x, y, z) for x in (0, 0.5, 1) for y in (0, 1) for z in (0, 1)}
    assert p.shape == (12, 3)
    assert {tuple(v) for v in p} == expected


def test_zone_points_of_two_disjoint_blocks(tmp_path):
    # blockMesh of two blocks that share no vertex, the second a cell zone:
    # 2 x 1 x 1 cells (12 points) at x in [0, 1], 1 x 1 x 1 (8 points) at
    # x in [2, 3]; the zone's points are those with x >= 2
    mesh = _block_mesh(
        tmp_path,
        _CUBE + " (2 0 0) (3 0 0) (3 1 0) (2 1 0)"
        " (2 0 1) (3 0 1) (3 1 1) (2 1 1)",
        "hex (0 1 2 3 4 5 6 7) (2 1 1) simpleGrading (1 1 1)"
        " hex (8 9 10 11 12 13 14 15) block (1 1 1) simpleGrading (1 1 1)")
    p = swimfoam.read_vector_list(mesh + "/points")
    inZone = swimfoam.fields.zone_points(mesh, "block")
    assert p.shape == (20, 3) and inZone.sum() == 8
    np.testing.assert_array_equal(inZone, p[:, 0] >= 2)


def _tetrahedron():
    # the unit corner tetrahedron, outward normals, moved off the origin
    # (a closed surface's volume does not depend on where the origin is)
    o, x, y, z = np.zeros(3), *np.eye(3)
    tris = np.array([[o, y, x], [o, x, z], [o, z, y], [x, y, z]])
    return tris + [2.0, 3.0, 4.0]


def test_stl_ascii_binary_and_volume(tmp_path):
    tris = _tetrahedron()
    ascii = tmp_path / "tet.stl"
    ascii.write_text("solid tet\n" + "".join(
        "  facet normal 0 0 0\n    outer loop\n"
        + "".join("      vertex %r %r %r\n" % tuple(v) for v in t)
        + "    endloop\n  endfacet\n" for t in tris) + "endsolid tet\n")
    assert np.array_equal(swimfoam.read_stl(str(ascii)), tris)
    assert swimfoam.enclosed_volume(swimfoam.read_stl(str(ascii))) \
        == pytest.approx(1/6, rel=1e-12)

    record = np.dtype([("normal", "<f4", 3), ("vertices", "<f4", (3, 3)),
                       ("attribute", "<u2")])
    data = np.zeros(len(tris), dtype=record)
    data["vertices"] = tris
    binary = tmp_path / "tet.stlb"
    binary.write_bytes(b"solid but binary".ljust(80) + np.uint32(4).tobytes()
                       + data.tobytes())
    assert np.array_equal(swimfoam.read_stl(str(binary)), tris)
    # the other orientation: a negative volume
    assert swimfoam.enclosed_volume(tris[:, ::-1]) \
        == pytest.approx(-1/6, rel=1e-12)

    broken = tmp_path / "broken.stl"
    broken.write_text("solid b\n facet normal 0 0 1\n outer loop\n"
                      " vertex 0 0 0\n vertex 1 0 0\n endloop\n endfacet\n"
                      "endsolid b\n")
    with pytest.raises(swimfoam.surfaces.SurfaceError,
                       match="facet 0 has 2 vertices"):
        swimfoam.read_stl(str(broken))


# fieldMinMax.dat of OpenFOAM v1912 as it writes it (tab-separated, names
# padded to 16 characters): serial, on 2 ranks and with 'location false'
FIELD_MIN_MAX = (
    "# Field minima and maxima\n"
    "# Time          \tfield           \tmin             \tlocation(min)   "
    "\tmax             \tlocation(max)   \n"
    "0.0011976048    \tnut             \t-5.72965602e-06\t(1.55192308e-01 "
    "-1.00000000e-02 -2.00000000e-02)\t1.54247707e-04\t(2.55749079e-01 "
    "4.69971147e-03 1.33206906e-02)\n"
    "0.0011976048    \tCo              \t0.00000000e+00\t(5.71153846e-02 "
    "-1.00000000e-02 -2.00000000e-02)\t1.37399296e-01\t(2.37456284e-01 "
    "-1.96475779e-03 -1.41481687e-02)\n"
    "0.0026382019    \tnut             \t-3.72604255e-06\t(1.55192318e-01 "
    "-1.00000000e-02 -2.00000000e-02)\t2.15408895e-04\t(2.36673416e-01 "
    "1.25585515e-03 -1.71110654e-02)\n"
    "0.0026382019    \tCo              \t0.00000000e+00\t(5.71153953e-02 "
    "-1.00000000e-02 -2.00000000e-02)\t1.58284885e-01\t(2.37456324e-01 "
    "-2.17783809e-03 -1.41481808e-02)\n")


def test_field_min_max_serial(tmp_path):
    path = tmp_path / "fieldMinMax.dat"
    path.write_text(FIELD_MIN_MAX)
    ranges = swimfoam.read_field_min_max(str(path))
    assert sorted(ranges) == ["Co", "nut"]
    nut, co = ranges["nut"], ranges["Co"]
    assert nut.names == ["Time", "min", "location(min)", "max", "location(max)"]
    assert np.array_equal(nut["Time"], [0.0011976048, 0.0026382019])
    assert np.array_equal(nut["min"], [-5.72965602e-06, -3.72604255e-06])
    assert np.array_equal(nut["max"], [1.54247707e-04, 2.15408895e-04])
    assert np.array_equal(co["max"], [1.37399296e-01, 1.58284885e-01])
    assert np.array_equal(nut["location(max)"][1],
                          [2.36673416e-01, 1.25585515e-03, -1.71110654e-02])
    assert co["location(min)"].shape == (2, 3)


def test_field_min_max_parallel_and_without_location(tmp_path):
    parallel = tmp_path / "parallel.dat"
    parallel.write_text(
        "# Field minima and maxima\n"
        "# Time\tfield\tmin\tlocation(min)\tprocessor\tmax\tlocation(max)"
        "\tprocessor\n"
        "0.5\tCo\t0\t(1 2 3)\t1\t0.75\t(-4 5e-1 6)\t0\n")
    co = swimfoam.read_field_min_max(str(parallel))["Co"]
    assert co.names == ["Time", "min", "location(min)", "processor(min)",
                        "max", "location(max)", "processor(max)"]
    assert co["processor(min)"][0] == 1 and co["processor(max)"][0] == 0
    assert np.array_equal(co["location(max)"], [[-4, 0.5, 6]])
    assert co["max"][0] == 0.75
    plain = tmp_path / "plain.dat"
    plain.write_text("# Field minima and maxima\n"
                     "# Time\tmin(nut)\tmax(nut)\tmin(Co)\tmax(Co)\n"
                     "0.1\t1e-6\t2e-4\t0\t0.5\n"
                     "0.2\t2e-6\t3e-4\t0\t0.7\n")
    ranges = swimfoam.read_field_min_max(str(plain))
    assert np.array_equal(ranges["nut"]["max"], [2e-4, 3e-4])
    assert np.array_equal(ranges["Co"]["Time"], [0.1, 0.2])
    assert np.array_equal(ranges["Co"]["max"], [0.5, 0.7])


def test_field_min_max_bad_rows(tmp_path):
    path = tmp_path / "fieldMinMax.dat"
    head = "\n".join(FIELD_MIN_MAX.splitlines()[:2]) + "\n"
    for row in ("0.1\tnut\t0\t(1 2 3)\t1\n",            # short
                "0.1\tnut\t0\t(1 2 3\t1\t(1 2 3)\t2\t3\n",  # unclosed (
                "0.1\tnut\t0\t(1 2)\t1\t(1 2 3)\n",       # 2 components
                "0.1\tnut\tx\t(1 2 3)\t1\t(1 2 3)\n"):    # not a number
        path.write_text(head + row)
        with pytest.raises(swimfoam.InputError, match=r"fieldMinMax.dat:3: "):
            swimfoam.read_field_min_max(str(path))
    path.write_text("0.1\tnut\t0\t(1 2 3)\t1\t(1 2 3)\n")
    with pytest.raises(swimfoam.InputError, match="header"):
        swimfoam.read_field_min_max(str(path))


def test_stl_parts_and_orientation():
    tet = _tetrahedron()
    assert swimfoam.connected_parts(tet) == 1
    assert swimfoam.consistently_oriented(tet)
    # two disjoint tetrahedra: two parts, each oriented
    two = np.concatenate([tet, tet + [5.0, 0, 0]])
    assert swimfoam.connected_parts(two) == 2
    assert swimfoam.consistently_oriented(two)
    # one triangle flipped: its edges walked twice the same way
    flipped = tet.copy()
    flipped[3] = flipped[3][::-1]
    assert swimfoam.connected_parts(flipped) == 1
    assert not swimfoam.consistently_oriented(flipped)
    # open (a face missing): its boundary edges walked one way only
    assert not swimfoam.consistently_oriented(tet[:3])


def test_school_performance_history_per_swimmer(tmp_path):
    # a school's swimPerf<Swimmer> per step and per period, joined over a
    # restart; a case's one swimmer's is swimPerf
    case = str(tmp_path)
    assert swimfoam.performance_name() == "swimPerf"
    assert swimfoam.performance_name("follower") == "swimPerfFollower"
    base = os.path.join(case, "postProcessing", "swimPerfFollower")
    for start, times in (("0", [0.0, 0.5, 1.0, 1.5]), ("1", [1.5, 2.0])):
        os.makedirs(os.path.join(base, start))
        with open(os.path.join(base, start, "swimmingPerformance.dat"), "w") as f:
            f.write("# time U Pin\n" + "".join(f"{t} {2*t} {3*t}\n" for t in times))
        with open(os.path.join(base, start, "cycles.dat"), "w") as f:
            f.write("# cycle tStart tEnd U\n"
                    + "".join(f"{int(t) - 1} {t - 1} {t} {t}\n"
                              for t in times if t == int(t) and t > 0))
    steps, cycles = swimfoam.performance_history(case, "follower")
    np.testing.assert_allclose(steps["time"], [0, 0.5, 1, 1.5, 2])
    np.testing.assert_allclose(steps["Pin"], 3*steps["time"])
    np.testing.assert_allclose(cycles["tEnd"], [1, 2])
    with pytest.raises(FileNotFoundError, match="swimPerfLeader"):
        swimfoam.performance_history(case, "leader")
