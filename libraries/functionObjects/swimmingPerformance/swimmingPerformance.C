/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "swimmingPerformance.H"
#include "mathematicalConstants.H"
#include "profiling.H"
#include "performanceInput.H"
#include "performanceState.H"
#include "endTimeStep.H"
#include "kinematicsInput.H"
#include "OStringStream.H"
#include "addToRunTimeSelectionTable.H"
#include "rankErrorReport.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(swimmingPerformance, 0);
    addToRunTimeSelectionTable(functionObject, swimmingPerformance, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- "(a b)" of the patches' names, or "none"
string patchNames(const fvMesh& mesh, const labelUList& patchIDs)
{
    if (patchIDs.empty())
    {
        return "none";
    }
    string names;
    for (const label patchi : patchIDs)
    {
        names += names.empty() ? "(" : " ";
        names += mesh.boundaryMesh()[patchi].name();
    }
    return names + ")";
}

//- The vector with negative zeros made positive, for tidy headers
vector tidy(const vector& v)
{
    vector t(v);
    for (direction i = 0; i < vector::nComponents; ++i)
    {
        if (t[i] == 0)
        {
            t[i] = 0;
        }
    }
    return t;
}

}


//- The signals, coefficients and cycle quantities by name
using namespace Foam::performanceQuantities;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::swimmingPerformance::swimmingSpeed() const
{
    return tethered_ ? freeStreamSpeed_ : motion_.body().speed();
}


Foam::scalar
Foam::functionObjects::swimmingPerformance::monitorLateralPosition
(
    const scalar t
)
{
    motion_.kinematics().evaluate
    (
        monitorPoint0_, t, monitorDisplacement_, monitorVelocity_
    );
    return lateral_ & (monitorPoint0_[0] + monitorDisplacement_[0]);
}


Foam::performanceQuantities::signals
Foam::functionObjects::swimmingPerformance::sampleSignals(const scalar t)
{
    addProfiling(signals, "swimmingPerformance::surfaceIntegrals");
    const swimmerSurfaceIntegrals::loads loads(surface_.evaluate(t));
    const swimmerSurfaceIntegrals::axialForce all(loads.all());
    const scalar U = swimmingSpeed();

    signals s;
    s[position] = motion_.body().position();
    s[speed] = U;
    s[acceleration] = motion_.body().acceleration();
    s[pressureForce] = all.pressure;
    s[viscousForce] = all.viscous;
    s[netForce] = all.total();
    s[thrust] = all.thrust();
    s[drag] = all.drag();
    s[lateralForce] = loads.lateralForce;
    s[finPressureForce] = loads.fins.pressure;
    s[finViscousForce] = loads.fins.viscous;
    s[finThrust] = loads.fins.thrust();
    s[finDrag] = loads.fins.drag();
    s[bodyPressureForce] = loads.body.pressure;
    s[bodyViscousForce] = loads.body.viscous;
    s[bodyThrust] = loads.body.thrust();
    s[bodyDrag] = loads.body.drag();
    s[inputPower] = loads.inputPower;
    s[outputPower] = U*loads.fins.pressure;
    s[lateralPower] = loads.lateralPower;
    s[monitorLateral] = monitorLateralPosition(t);
    return s;
}


void Foam::functionObjects::swimmingPerformance::sample()
{
    const scalar t = time().value();
    const signals s(sampleSignals(t));

    if (writeToFile())
    {
        OFstream& os = file();
        writeCurrentTime(os);
        writeStepValues
        (
            os,
            s,
            derived_->coefficients(s[thrust], s[drag], s[netForce], s[speed])
        );
    }

    // A controlled gait's cycles are those of its integrated phase
    const controlledGait& gait = motion_.kinematics().gait();
    const List<cycleAverager::cycle> completed
    (
        gait.active()
      ? averager_.addAtPhase
        (
            t, gait.phase(t)/constant::mathematical::twoPi, scalarList(s)
        )
      : averager_.add(t, scalarList(s))
    );
    for (const cycleAverager::cycle& c : completed)
    {
        completeCycle(c);
    }
}


void Foam::functionObjects::swimmingPerformance::cycleBounds
(
    const cycleAverager::cycle& c,
    scalar& start,
    scalar& end
) const
{
    if (motion_.kinematics().gait().active())
    {
        // The phase's cycle boundaries, as the averager found them
        start = c.start;
        end = c.end;
    }
    else
    {
        // The nominal bounds k T, (k + 1) T (the samples carry round-off)
        start = c.index*averager_.period();
        end = (c.index + 1)*averager_.period();
    }
}


void Foam::functionObjects::swimmingPerformance::completeCycle
(
    const cycleAverager::cycle& c
)
{
    const bool steady = steady_.steady(c, history_);
    const cycleQuantities q(derived_->derive(c, steady));

    scalar start, end;
    cycleBounds(c, start, end);

    if (cyclesFile_)
    {
        writeCycleRow(*cyclesFile_, c, start, end, q);
    }

    OStringStream line;
    line.precision(6);
    line
        << type() << ' ' << name() << ": cycle " << c.index << " [" << start
        << ", " << end << "] s: <U> = " << c.mean[speed] << " m/s, <F> = "
        << c.mean[netForce] << " N, <P_in> = " << c.mean[inputPower]
        << " W, St = " << q[strouhal] << (steady ? ", steady" : "");
    Log << line.str().c_str() << endl;

    history_.record(c, end, c.mean[speed], steady);
}


void Foam::functionObjects::swimmingPerformance::writeCaseHeader
(
    Ostream& os,
    const string& title
) const
{
    // Composed apart: the file's stream writes numbers at full precision
    const swimmerKinematics& k = motion_.kinematics();
    OStringStream header;
    header.precision(8);
    header
        << "# " << type() << ' ' << name() << ": " << title.c_str() << nl
        << "# kinematics " << k.type() << ": f = " << k.frequency()
        << " Hz, T = " << k.period() << " s, L = " << k.length() << " m;"
        << " body " << motion_.body().type();
    if (tethered_)
    {
        header << ", tethered at U = " << freeStreamSpeed_ << " m/s";
    }
    header
        << nl
        << "# swimming direction e = " << tidy(direction_)
        << ", lateral direction l = " << tidy(lateral_) << nl
        << "# fin patches " << patchNames(mesh_, surface_.finPatches()).c_str()
        << ", body patches "
        << patchNames(mesh_, surface_.bodyPatches()).c_str()
        << ", monitor point " << monitorName_ << ' ' << monitorPoint0_[0]
        << nl
        << "# rho = " << rhoInf_ << " kg/m^3, nu = " << derived_->nu()
        << " m^2/s; coefficients C = F/(q S_ref), q S_ref = "
        << derived_->reference().description().c_str() << nl;

    // The stream's initial field width would pad the first line
    os.width(0);
    os  << header.str().c_str();
}


void Foam::functionObjects::swimmingPerformance::writeHeaders()
{
    if (writeToFile())
    {
        OFstream& os = file();
        writeCaseHeader(os, "one row per time step");
        stepColumns().writeHeader(os);
    }

    if (cyclesFile_)
    {
        OFstream& os = *cyclesFile_;
        writeCaseHeader(os, "one row per completed kinematic period");
        cycleColumns().writeHeader(os);
    }
}


void Foam::functionObjects::swimmingPerformance::restoreState
(
    const checkedDict& state
)
{
    averager_ =
        performanceState::averager
        (
            state, motion_.kinematics().period(), nSignals
        );
    history_ = performanceState::history(state);

    Info<< type() << ' ' << name() << ": continuing the cycle averaging of "
        << state.name() << " (" << history_.size()
        << " complete cycles so far)" << endl;
}


void Foam::functionObjects::swimmingPerformance::writeSummary() const
{
    // Composed apart, at a readable precision
    OStringStream os;
    os.precision(6);
    os  << nl << type() << ' ' << name() << ": summary" << nl;
    const cycleAverager::cycle* last = history_.last();
    if (!last)
    {
        os  << "    no complete kinematic period (T = "
            << motion_.kinematics().period() << " s) yet" << nl;
        Info<< os.str().c_str() << endl;
        return;
    }

    const cycleAverager::cycle& c = *last;
    const bool lastSteady = history_.lastSteady();
    const scalarField& m = c.mean;
    const cycleQuantities q(derived_->derive(c, lastSteady));
    const scalar percent = 100*steady_.tolerance();

    scalar start, end;
    cycleBounds(c, start, end);
    os  << "    " << history_.size() << " complete cycles; the last, "
        << c.index << ", over [" << start << ", " << end << "] s, is "
        << (lastSteady ? "steady" : "not steady") << " (" << percent
        << " % tolerance)" << nl;
    if (tethered_)
    {
        os  << "    tethered at U = " << freeStreamSpeed_ << " m/s:"
            << " cycle-mean net force <F> = " << m[netForce] << " N" << nl;
    }
    else
    {
        os  << "    acceleration time "
            << steady_.accelerationTime(history_) << " s (from rest to cycle means within " << percent
            << " % of the final)" << nl
            << "    " << (lastSteady ? "steady speed" : "speed (not steady)")
            << " <U> = " << m[speed] << " m/s = "
            << q[bodyLengthsPerSecond] << " BL/s = "
            << q[bodyLengthsPerCycle] << " BL/cycle, residual oscillation "
            << 100*q[speedResidual] << " %" << nl;
    }
    os  << "    <T> = " << m[thrust] << " N, <D> = " << m[drag]
        << " N, <F> = " << m[netForce] << " N (fins <T> = " << m[finThrust]
        << " N, body <D> = " << m[bodyDrag] << " N)" << nl
        << "    <P_in> = " << m[inputPower] << " W, <P_out> = "
        << m[outputPower] << " W, <P_lat> = " << m[lateralPower] << " W"
        << nl
        << "    efficiencies: fin " << q[finEfficiency] << ", Froude "
        << q[froudeEfficiency] << ", quasi-propulsive "
        << q[quasiPropulsiveEfficiency] << nl
        << "    St = " << q[strouhal] << " (A_pp = " << q[excursion]
        << " m), Re = " << q[reynolds] << ", Sw = " << q[swimmingNumber]
        << ", slip U/V = " << q[slip] << nl;
    Info<< os.str().c_str() << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::swimmingPerformance::swimmingPerformance
(
    const word& name,
    const Time& runTime,
    const checkedDict& dict
)
try
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    motion_(swimmerMotion::lookupSwimmer(mesh_, dict, typeName)),
    direction_(motion_.body().direction()),
    lateral_(performanceInput::lateralDirection(dict, motion_.kinematics())),
    rhoInf_(kinematicsInput::read(dict, "rhoInf", kinematicsInput::positive())),
    tethered_(motion_.body().tethered()),
    monitorName_(dict.get<word>("monitorPoint")),
    monitorPoint0_
    (
        performanceInput::monitorReference
        (
            dict, motion_.kinematics(), monitorName_
        )
    ),
    surface_(mesh_, motion_, dict, direction_, lateral_, rhoInf_),
    freeStreamSpeed_(0),
    derived_(),
    steady_(dict, tethered_),
    averager_(motion_.kinematics().period(), nSignals),
    history_(),
    cyclesFile_(createFile("cycles")),
    monitorDisplacement_(1),
    monitorVelocity_(1)
{
    read(dict);

    motion_.checkDensity(dict, rhoInf_);

    // Every entry is read here or by OpenFOAM's function object classes
    dict.acceptFunctionObjectControls();
    dict.check();

    writeHeaders();

    const autoPtr<IOdictionary> state(performanceState::read(name, mesh_));
    if (state)
    {
        restoreState(*state);
    }
    else
    {
        // Fresh start (or no state): the start time is the first sample
        Info<< type() << ' ' << name << ": no averaging state at t = "
            << time().timeName() << "; cycles are counted from t = 0 in"
            << " periods of " << motion_.kinematics().period() << " s,"
            << " starting with the first one that begins at or after t"
            << endl;
        sample();
    }
}
catch (const Foam::error& err)
{
    // Another rank's error would show nowhere (v1912 prints it on the
    // master only); it is rethrown at the end of this handler
    rankErrorReport::report(err);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::swimmingPerformance::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    freeStreamSpeed_ = performanceInput::freeStreamSpeed(dict, motion_);
    derived_.reset
    (
        new derivedPerformance(dict, mesh_, motion_.kinematics(), rhoInf_)
    );
    steady_ = steadyStateRule(dict, tethered_);
    return true;
}


bool Foam::functionObjects::swimmingPerformance::execute()
{
    sample();
    return true;
}


bool Foam::functionObjects::swimmingPerformance::write()
{
    if (time().writeTime())
    {
        performanceState(name(), mesh_, averager_, history_).write();
    }
    return true;
}


bool Foam::functionObjects::swimmingPerformance::adjustTimeStep()
{
    const scalar deltaT = time().deltaTValue();
    const scalar landing = endTimeStep::step
    (
        time().endTime().value() - time().value(),
        deltaT
    );
    if (landing != deltaT)
    {
        // The write times are Time's own adjustment, already made
        const_cast<Time&>(time()).setDeltaT(landing, false);
    }
    return true;
}


bool Foam::functionObjects::swimmingPerformance::end()
{
    writeSummary();
    return true;
}


// ************************************************************************* //
