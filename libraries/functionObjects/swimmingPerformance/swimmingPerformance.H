/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::functionObjects::swimmingPerformance

Group
    grpForcesFunctionObjects

Description
    Swimming performance of a swimmer moved by the swimmerMotion solver,
    per time step and per kinematic period, as defined in doc/metrics.md.

    Each time step, with e the body's swimming direction, l the lateral
    direction and U the swimming speed along e:
      - the force along e split into pressure and viscous parts, thrust
        T = max(Fp,0) + max(Fv,0) and drag D = max(-Fp,0) + max(-Fv,0),
        in total and per patch group (fins; body: the rigid parts), and the
        lateral force;
      - the powers P_in = -int t.v_def dS, P_out = U int_fins -p n.e dS and
        P_lat = -int (t.l)(v_def.l) dS, t the traction, v_def the analytic
        deformation velocity of the kinematics (swimmerSurfaceIntegrals);
      - position, speed and acceleration of the body;
      - the lateral position of the monitor point, X + d(X, t);
      - the coefficients C = F/(q S_ref) of T, D and F (coefficientReference)
        at the instantaneous U.

    Each completed kinematic period [k T, (k + 1) T] (k from t = 0; under
    a controller that changes the frequency, the cycles of the gait's
    integrated phase, phi in [2 pi k, 2 pi (k + 1)], see cycleAverager):
    the cycle means of all of these (cycleAverager), the extremes and
    residual oscillation (max - min)/2/mean of U, the measured peak-to-peak
    lateral excursion A_pp of the monitor point, the fin, Froude and
    quasi-propulsive efficiencies, St = f A_pp/U, Re = U L/nu,
    Sw = omega (A_pp/2) L/nu, slip U/V, stride length U/f, the speed in body
    lengths per second and per cycle, the coefficients of the cycle-mean
    forces at the cycle-mean U, and a steady flag (swimmingMetrics).

    Steady: the cycle-mean speed changed by less than steadyTolerance
    relative to it since the previous cycle; tethered, the cycle-mean net
    force changed by less than steadyTolerance times <T> + <D>
    (steadyStateRule).

    A tethered swimmer (body type fixed) swims at the free-stream speed
    freeStreamSpeed, which is then required.

    Files (master), in postProcessing/<name>/<startTime>/, each with a
    commented header naming every column and its unit (the columns and rows
    of both are defined in performanceQuantities):
      - swimmingPerformance.dat: one row per time step;
      - cycles.dat: one row per completed period.
    A restart writes a new <startTime> folder whose rows continue those of
    the previous segment without gap or repeat; the cycle averaging state
    (the partial cycle) is written with every time directory
    (uniform/swimmingPerformance/<name>, performanceState: in the case's
    writeFormat and compression) and read back on restart, so the cycle
    across a restart is complete and equals the uninterrupted run's.
    A start without that state (a fresh start, or the function object
    added later) samples the start time; a cycle it does not begin is not
    reported.

    With adjustable time steps (adjustTimeStep yes) the last one or two
    steps are shortened to land exactly on endTime (endTimeStep): v1912
    stops a run within half a step of its end time and lands steps only on
    write times, which after a restart from a time off the write grid lie
    off the grid too, so the period ending at endTime would be left
    incomplete. A fixed step should divide the run's length.

    At the end of the run, a summary in the log: acceleration time (the end
    of the first cycle from which on every cycle-mean speed lies within
    steadyTolerance of the final one), steady speed, forces, powers,
    efficiencies, St, Re, Sw of the last complete cycle.

    Undefined values (an efficiency without input power, St at rest, slip
    without a wave speed) are written as nan.

    In a school each swimmer has its own swimmingPerformance ('swimmer'):
    its speed, kinematics and monitor point are that swimmer's, and so is
    the quasi-propulsive efficiency from its towedResistance (the towed
    rigid body's resistance at its own speed).

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        swimPerf
        {
            type            swimmingPerformance;
            libs            (swimFunctionObjects);

            swimmer         leader;         // the swimmer of a school it
                                            // reports (swimmerMotion's
                                            // 'swimmers'): required then,
                                            // not allowed for one swimmer;
                                            // the patches must be its own
            finPatches      (fin);          // propulsive surfaces; optional
            bodyPatches     (body);         // rigid parts; optional (at
                                            // least one group non-empty)
            rhoInf          1000;           // [kg/m^3] > 0, required
            rho             rhoInf;         // optional: density field name
            p               p;              // optional field names
            U               U;

            monitorPoint    tailTip;        // one of the kinematics'
                                            // monitorPoints, required
            lateralDirection (0 1 0);       // optional, default the
                                            // kinematics' lateral axis
            freeStreamSpeed 0.5;            // [m/s] > 0, tethered (fixed
                                            // body) only, required then
            nu              1e-6;           // [m^2/s] > 0, optional, default
                                            // nu of transportProperties
            waveSpeed       0.6;            // V [m/s] > 0, optional, default
                                            // f lambda of travellingWave /
                                            // ribbonFin; else no slip
            towedResistance table ((0 0) (0.5 0.08) (1 0.3));
                                            // R(U) [N], Function1, optional
            steadyTolerance 0.01;           // in (0, 1), default 0.01
            coefficients                    // optional, coefficientReference
            {
                q           halfRhoU2L2;    // halfRhoU2L2 | rhoU2L2 |
                                            // halfRhoU2Area
                area        0.01;           // [m^2], halfRhoU2Area only
            }
            writePrecision  10;             // optional, writeFile
        }
    }
    \endverbatim

See also
    Foam::swimmerMotion
    Foam::swimmerSurfaceIntegrals
    Foam::cycleAverager
    Foam::endTimeStep
    Foam::coefficientReference
    Foam::swimmingMetrics
    Foam::performanceQuantities
    Foam::performanceInput
    Foam::derivedPerformance
    Foam::steadyStateRule
    Foam::cycleHistory
    Foam::performanceState

SourceFiles
    swimmingPerformance.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_swimmingPerformance_H
#define functionObjects_swimmingPerformance_H

#include "checkedDict.H"
#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "swimmerMotion.H"
#include "swimmerSurfaceIntegrals.H"
#include "performanceQuantities.H"
#include "derivedPerformance.H"
#include "steadyStateRule.H"
#include "cycleHistory.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class swimmingPerformance
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private data

        //- The motion solver: kinematics and body
        const swimmer& motion_;

        //- Unit swimming direction e and lateral direction l
        const vector direction_;
        const vector lateral_;

        //- Fluid density for the forces and the coefficients [kg/m^3]
        const scalar rhoInf_;

        //- Is the body fixed (tethered)
        const bool tethered_;

        //- The monitor point: its name and reference position
        const word monitorName_;
        const pointField monitorPoint0_;

        //- Traction integrals over the patch groups
        swimmerSurfaceIntegrals surface_;

        //- Free-stream speed of a tethered swimmer [m/s]
        scalar freeStreamSpeed_;

        //- The coefficients and cycle quantities
        autoPtr<derivedPerformance> derived_;

        //- When a cycle is steady
        steadyStateRule steady_;

        cycleAverager averager_;

        //- The completed cycles, across restarts
        cycleHistory history_;

        //- Per-cycle file (master)
        autoPtr<OFstream> cyclesFile_;

        //- Monitor point scratch
        vectorField monitorDisplacement_;
        vectorField monitorVelocity_;


    // Private Member Functions

        //- The swimming speed U: the body's, or the free stream tethered
        scalar swimmingSpeed() const;

        //- Lateral position of the monitor point at time t
        scalar monitorLateralPosition(const scalar t);

        //- The signals of the current fields at time t
        performanceQuantities::signals sampleSignals(const scalar t);

        //- Sample the current time: accumulate, write its row and the rows
        //  of the cycles it completes
        void sample();

        //- Record a completed cycle: its row, log line and history
        void completeCycle(const cycleAverager::cycle& c);

        //- The start and end times of a completed cycle: k T and (k + 1) T
        //  for the fixed gait, the phase's boundaries for a controlled one
        void cycleBounds
        (
            const cycleAverager::cycle& c,
            scalar& start,
            scalar& end
        ) const;

        //- The header lines common to both files
        void writeCaseHeader(Ostream& os, const string& title) const;

        //- File headers
        void writeHeaders();

        //- Continue from the state of a restart
        void restoreState(const checkedDict& state);

        //- Log the summary of the run
        void writeSummary() const;

        //- No copy construct
        swimmingPerformance(const swimmingPerformance&) = delete;

        //- No copy assignment
        void operator=(const swimmingPerformance&) = delete;


public:

    //- Runtime type information
    TypeName("swimmingPerformance");


    // Constructors

        swimmingPerformance
        (
            const word& name,
            const Time& runTime,
            const checkedDict& dict
        );


    //- Destructor
    virtual ~swimmingPerformance() = default;


    // Member Functions

        //- Read the settings that may change in a running case (the
        //  patches, directions and the monitor point are fixed at start)
        virtual bool read(const dictionary& dict);

        //- Sample the time step
        virtual bool execute();

        //- Write the averaging state with every time directory
        virtual bool write();

        //- Land an adjustable-step run exactly on its end time
        //  (endTimeStep), so that the period ending there is completed
        virtual bool adjustTimeStep();

        //- Log the summary
        virtual bool end();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
