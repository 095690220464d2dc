# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Readers of swimFoam's output files and OpenFOAM dictionaries.

    tables      one postProcessing file as columns named by its header
                (body.dat, swimmingPerformance.dat, cycles.dat, v1912
                force.dat/moment.dat, swimEstimate's and
                swimKinematicsPreview's .csv files); write_table writes
                a script's own results as such a table
    series      a postProcessing file joined over the start-time folders
                of a restarted run (postProcessing/<name>/<t>/<file>); a
                run's processor time and steps, its mean step time
                (solverIterations)
    dictionary  entries of OpenFOAM dictionaries read by foamDictionary; a
                school case's swimmers (school_swimmers)
    kinematics  a case's kinematics as the solver reads them (frequency
                given or from the Strouhal number)
    cycles      time means over full kinematic periods
    response    step responses of a controlled run: stretches of constant
                command, settling time, overshoot, steady error
    profiling   OpenFOAM's profiling file (<time>/uniform/profiling) as
                sections with their calls and clock time
    fields      lists in OpenFOAM files, ASCII or binary: vectors (points,
                a vector field's internalField), scalars (a scalar
                field's), labels (owner, cellProcAddressing), faces, and
                the patches of polyMesh/boundary and cellZones, the points
                of a cell zone (zone_points), a mesh's cells (mesh_cells),
                a file's FoamFile header (read_header)
    surfaces    STL triangles (ASCII or binary) and the volume they enclose
    sweep       a tethered swimmer's Strouhal sweep (python3 -m swimfoam.sweep)
    gci         grid convergence of three or more meshes (Celik et al.
                2008): observed order, extrapolated value, GCI
    gridstudy   a tutorial on refined meshes, one level after the other,
                resumable; the results file and the GCI table
                (python3 -m swimfoam.gridstudy)
    control     the external controller's Python end: an environment
                with reset()/step(action) over a case and the reference
                PI speed agent (import swimfoam.control; needs python3-zmq)
    errors      InputError and run_main: one-line errors naming the file,
                the line and what was expected, never a traceback
    render      rendered 3D wakes: the body and Q-criterion iso-surfaces
                coloured by vorticity, PNG (import swimfoam.render; needs
                python3-vtk9, and xvfb without a display; swimWakeRender)

The scripts in utilities/scripts and the tutorials' Python readers use it;
etc/bashrc puts utilities/python on PYTHONPATH.
"""

from .tables import (Table, read_table, write_table, read_csv,
                     read_quantities, header_vector, read_field_min_max)
from .series import (segments, join, read_series, body_history, solver_cost,
                     step_time, performance_name, performance_history)
from .dictionary import (Dictionary, foam_dictionary, value, scalar, vector, word,
                         school_swimmers)
from .kinematics import frequency
from .cycles import mean_over, period_means, step_noise, trailing_means
from .response import command_segments, settling_time, overshoot, step_response
from .fields import (read_vector_list, read_scalar_list, read_label_list,
                     read_face_list, mesh_cells, read_header)
from .surfaces import (read_stl, enclosed_volume, connected_parts,
                       consistently_oriented)
from .errors import InputError, run_main, output_directory

__all__ = [
    "Table", "read_table", "read_csv", "read_quantities", "header_vector",
    "read_field_min_max",
    "segments", "join", "read_series", "body_history", "solver_cost",
    "step_time", "performance_name", "performance_history", "write_table",
    "mesh_cells", "read_header",
    "Dictionary", "foam_dictionary", "value", "scalar", "vector", "word",
    "school_swimmers",
    "frequency",
    "mean_over", "period_means", "step_noise", "trailing_means", "read_vector_list",
    "read_scalar_list", "read_label_list", "read_face_list",
    "read_stl", "enclosed_volume", "connected_parts", "consistently_oriented",
    "InputError", "run_main", "output_directory",
]
