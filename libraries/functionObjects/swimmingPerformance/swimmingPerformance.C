/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "swimmingPerformance.H"
#include "swimmingMetrics.H"
#include "kinematicsInput.H"
#include "dimensionedScalar.H"
#include "IOdictionary.H"
#include "OStringStream.H"
#include "addToRunTimeSelectionTable.H"

#include <iterator>
#include <limits>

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
typedef functionObjects::swimmingPerformance fo;

//- A column of an output file
struct column
{
    const char* name;
    const char* unit;
    const char* description;
};

//- The signals, in the order of fo::signal
const column signalColumns[] =
{
    {"x", "m", "position of the body along e"},
    {"U", "m/s", "swimming speed along e (tethered: the free-stream speed)"},
    {"a", "m/s^2", "acceleration of the body along e"},
    {"Fp", "N", "pressure force along e, int -p n.e dS"},
    {"Fv", "N", "viscous force along e, int (tau.n).e dS"},
    {"F", "N", "net force along e, F = Fp + Fv = T - D"},
    {"T", "N", "thrust max(Fp,0) + max(Fv,0)"},
    {"D", "N", "drag max(-Fp,0) + max(-Fv,0)"},
    {"Flat", "N", "lateral force int t.l dS"},
    {"finFp", "N", "fins: pressure force along e"},
    {"finFv", "N", "fins: viscous force along e"},
    {"finT", "N", "fins: thrust"},
    {"finD", "N", "fins: drag"},
    {"bodyFp", "N", "body: pressure force along e"},
    {"bodyFv", "N", "body: viscous force along e"},
    {"bodyT", "N", "body: thrust"},
    {"bodyD", "N", "body: drag"},
    {"Pin", "W", "input power -int t.v_def dS"},
    {"Pout", "W", "output power U int_fins -p n.e dS"},
    {"Plat", "W", "lateral power -int (t.l)(v_def.l) dS"},
    {"yMonitor", "m", "lateral position l.(X + d) of the monitor point"}
};

//- The coefficients, in the order of fo::coefficient
const column coefficientColumns[] =
{
    {"CT", "-", "thrust coefficient T/(q S_ref)"},
    {"CD", "-", "drag coefficient D/(q S_ref)"},
    {"CF", "-", "net force coefficient F/(q S_ref)"}
};

//- The cycle quantities, in the order of fo::cycleQuantity
const column cycleColumns[] =
{
    {"Umin", "m/s", "minimum of U over the cycle"},
    {"Umax", "m/s", "maximum of U over the cycle"},
    {"Uresidual", "-", "residual oscillation (Umax - Umin)/2/<U>"},
    {"App", "m", "peak-to-peak lateral excursion of the monitor point"},
    {"etaFin", "-", "fin efficiency <Pout>/<Pin>"},
    {"etaFroude", "-", "Froude efficiency <T>U/(<T>U + <Plat>)"},
    {"etaQP", "-", "quasi-propulsive efficiency R(U) U/<Pin>"},
    {"St", "-", "Strouhal number f App/U"},
    {"Re", "-", "Reynolds number U L/nu"},
    {"Sw", "-", "swimming number 2 pi f (App/2) L/nu"},
    {"slip", "-", "slip U/V, V the body-wave speed"},
    {"stride", "m", "stride length U/f"},
    {"speedBL", "1/s", "speed in body lengths per second U/L"},
    {"speedBLcycle", "-", "speed in body lengths per cycle U/(f L)"},
    {"CT", "-", "thrust coefficient <T>/(q S_ref) at <U>"},
    {"CD", "-", "drag coefficient <D>/(q S_ref) at <U>"},
    {"CF", "-", "net force coefficient <F>/(q S_ref) at <U>"},
    {"steady", "-", "1: the cycle mean has settled (see steadyTolerance)"}
};

static_assert(std::size(signalColumns) == fo::nSignals, "a column per signal");
static_assert
(
    std::size(coefficientColumns) == fo::nCoefficients,
    "a column per coefficient"
);
static_assert
(
    std::size(cycleColumns) == fo::nCycleQuantities,
    "a column per cycle quantity"
);

//- Append the columns of a table
template<std::size_t N>
void append(DynamicList<column>& columns, const column (&table)[N])
{
    for (const column& c : table)
    {
        columns.append(c);
    }
}

//- One numbered line per column, then a line of the column names
void writeColumns(Ostream& os, const UList<column>& columns)
{
    os  << "# Columns:" << nl;
    forAll(columns, i)
    {
        os  << "# " << setw(3) << i + 1 << "  " << columns[i].name << " ["
            << columns[i].unit << "]  " << columns[i].description << nl;
    }
    os  << '#';
    for (const column& c : columns)
    {
        os  << ' ' << c.name;
    }
    os  << nl;
}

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


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::functionObjects::swimmingPerformance::readLateral
(
    const dictionary& dict
) const
{
    const vector l
    (
        dict.getOrDefault<vector>
        (
            "lateralDirection", motion_.kinematics().frame().lateral()
        )
    );
    if (mag(l) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'lateralDirection' in dictionary " << dict.name()
            << " is the zero vector" << exit(FatalIOError);
    }
    return l/mag(l);
}


Foam::scalar Foam::functionObjects::swimmingPerformance::readViscosity
(
    const dictionary& dict
) const
{
    if (dict.found("nu"))
    {
        return kinematicsInput::read(dict, "nu", kinematicsInput::positive());
    }

    IOobject io
    (
        "transportProperties",
        time().constant(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary transport(io);
        if (transport.found("nu"))
        {
            return dimensionedScalar("nu", dimViscosity, transport).value();
        }
    }
    FatalIOErrorInFunction(dict)
        << "Keyword 'nu' in dictionary " << dict.name() << ": not given,"
        << " and " << io.objectPath() << " has no 'nu'; give the kinematic"
        << " viscosity [m^2/s] > 0" << exit(FatalIOError);
    return 0;
}


Foam::scalar Foam::functionObjects::swimmingPerformance::readWaveSpeed
(
    const dictionary& dict
) const
{
    if (dict.found("waveSpeed"))
    {
        return kinematicsInput::read
        (
            dict, "waveSpeed", kinematicsInput::positive()
        );
    }

    return motion_.kinematics().waveSpeed();
}


Foam::scalar Foam::functionObjects::swimmingPerformance::readFreeStreamSpeed
(
    const dictionary& dict
) const
{
    if (tethered_)
    {
        if (!dict.found("freeStreamSpeed"))
        {
            FatalIOErrorInFunction(dict)
                << "Keyword 'freeStreamSpeed' in dictionary " << dict.name()
                << ": required for a tethered (fixed) body, whose swimming"
                << " speed is the free-stream speed [m/s] > 0"
                << exit(FatalIOError);
        }
        return kinematicsInput::read
        (
            dict, "freeStreamSpeed", kinematicsInput::positive()
        );
    }
    if (dict.found("freeStreamSpeed"))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'freeStreamSpeed' in dictionary " << dict.name()
            << ": only for a tethered (fixed) body; this body is "
            << motion_.body().type() << " and swims at its own speed"
            << exit(FatalIOError);
    }
    return 0;
}


Foam::pointField Foam::functionObjects::swimmingPerformance::monitorReference
(
    const dictionary& dict
) const
{
    const List<swimmerKinematics::namedPoint>& points =
        motion_.kinematics().monitorPoints();

    wordList names(points.size());
    forAll(points, i)
    {
        if (points[i].first() == monitorName_)
        {
            return pointField(1, points[i].second());
        }
        names[i] = points[i].first();
    }
    FatalIOErrorInFunction(dict)
        << "Keyword 'monitorPoint' in dictionary " << dict.name() << ": the"
        << " kinematics has no monitor point '" << monitorName_ << "'."
        << " Valid names (kinematics monitorPoints): " << names
        << exit(FatalIOError);
    return pointField();
}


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


Foam::functionObjects::swimmingPerformance::signals
Foam::functionObjects::swimmingPerformance::sampleSignals(const scalar t)
{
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


Foam::functionObjects::swimmingPerformance::coefficientValues
Foam::functionObjects::swimmingPerformance::coefficients
(
    const scalar T,
    const scalar D,
    const scalar F,
    const scalar U
) const
{
    const scalar qS =
        coefficients_.force(rhoInf_, U, motion_.kinematics().length());

    coefficientValues C;
    C[thrustCoeff] = swimmingMetrics::ratio(T, qS);
    C[dragCoeff] = swimmingMetrics::ratio(D, qS);
    C[netForceCoeff] = swimmingMetrics::ratio(F, qS);
    return C;
}


bool Foam::functionObjects::swimmingPerformance::isSteady
(
    const cycleAverager::cycle& c
) const
{
    if (!lastCycle_ || lastCycle_->index != c.index - 1)
    {
        return false;
    }

    const scalarField& now = c.mean;
    const scalarField& before = lastCycle_->mean;
    if (tethered_)
    {
        return swimmingMetrics::settled
        (
            now[netForce], before[netForce], now[thrust] + now[drag],
            steadyTolerance_
        );
    }
    return swimmingMetrics::settled
    (
        now[speed], before[speed], now[speed], steadyTolerance_
    );
}


Foam::functionObjects::swimmingPerformance::cycleQuantities
Foam::functionObjects::swimmingPerformance::derive
(
    const cycleAverager::cycle& c,
    const bool steady
) const
{
    using namespace swimmingMetrics;

    const scalarField& m = c.mean;
    const scalar U = m[speed];
    const scalar f = motion_.kinematics().frequency();
    const scalar L = motion_.kinematics().length();
    const scalar App = c.max[monitorLateral] - c.min[monitorLateral];

    cycleQuantities q;
    q[speedMin] = c.min[speed];
    q[speedMax] = c.max[speed];
    q[speedResidual] = residualOscillation(c.min[speed], c.max[speed], U);
    q[excursion] = App;
    q[finEfficiency] = swimmingMetrics::finEfficiency
    (
        m[outputPower], m[inputPower]
    );
    q[froudeEfficiency] = swimmingMetrics::froudeEfficiency
    (
        m[thrust], U, m[lateralPower]
    );
    q[quasiPropulsiveEfficiency] =
        towedResistance_
      ? swimmingMetrics::quasiPropulsiveEfficiency
        (
            towedResistance_->value(U), U, m[inputPower]
        )
      : undefined();
    q[strouhal] = swimmingMetrics::strouhal(f, App, U);
    q[reynolds] = swimmingMetrics::reynolds(U, L, nu_);
    q[swimmingNumber] = swimmingMetrics::swimmingNumber(f, App, L, nu_);
    q[slip] = waveSpeed_ > 0 ? U/waveSpeed_ : undefined();
    q[strideLength] = U/f;
    q[bodyLengthsPerSecond] = U/L;
    q[bodyLengthsPerCycle] = U/(f*L);

    const coefficientValues C
    (
        coefficients(m[thrust], m[drag], m[netForce], U)
    );
    q[cycleThrustCoeff] = C[thrustCoeff];
    q[cycleDragCoeff] = C[dragCoeff];
    q[cycleNetForceCoeff] = C[netForceCoeff];
    q[cycleQuantity::steady] = steady ? 1 : 0;
    return q;
}


void Foam::functionObjects::swimmingPerformance::sample()
{
    const scalar t = time().value();
    const signals s(sampleSignals(t));

    if (writeToFile())
    {
        OFstream& os = file();
        writeCurrentTime(os);
        for (const scalar value : s)
        {
            os  << ' ' << value;
        }
        for
        (
            const scalar C
          : coefficients(s[thrust], s[drag], s[netForce], s[speed])
        )
        {
            os  << ' ' << C;
        }
        os  << endl;
    }

    for (const cycleAverager::cycle& c : averager_.add(t, scalarList(s)))
    {
        completeCycle(c);
    }
}


void Foam::functionObjects::swimmingPerformance::completeCycle
(
    const cycleAverager::cycle& c
)
{
    const bool steady = isSteady(c);
    const cycleQuantities q(derive(c, steady));

    // The nominal bounds k T, (k + 1) T (the samples carry round-off)
    const scalar start = c.index*averager_.period();
    const scalar end = (c.index + 1)*averager_.period();

    if (cyclesFile_)
    {
        OFstream& os = *cyclesFile_;
        os  << c.index << ' ' << Time::timeName(start) << ' '
            << Time::timeName(end);
        for (label i = 0; i < monitorLateral; ++i)
        {
            os  << ' ' << c.mean[i];
        }
        for (const scalar value : q)
        {
            os  << ' ' << value;
        }
        os  << endl;
    }

    OStringStream line;
    line.precision(6);
    line
        << type() << ' ' << name() << ": cycle " << c.index << " [" << start
        << ", " << end << "] s: <U> = " << c.mean[speed] << " m/s, <F> = "
        << c.mean[netForce] << " N, <P_in> = " << c.mean[inputPower]
        << " W, St = " << q[strouhal] << (steady ? ", steady" : "");
    Log << line.str().c_str() << endl;

    cycleEnds_.append(end);
    cycleSpeeds_.append(c.mean[speed]);
    lastCycle_.reset(new cycleAverager::cycle(c));
    lastSteady_ = steady;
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
        << "# rho = " << rhoInf_ << " kg/m^3, nu = " << nu_ << " m^2/s;"
        << " coefficients C = F/(q S_ref), q S_ref = "
        << coefficients_.description().c_str() << nl;

    // The stream's initial field width would pad the first line
    os.width(0);
    os  << header.str().c_str();
}


void Foam::functionObjects::swimmingPerformance::writeHeaders()
{
    if (writeToFile())
    {
        DynamicList<column> columns;
        columns.append({"time", "s", "time"});
        append(columns, signalColumns);
        append(columns, coefficientColumns);
        OFstream& os = file();
        writeCaseHeader(os, "one row per time step");
        writeColumns(os, columns);
    }

    if (cyclesFile_)
    {
        DynamicList<column> columns;
        columns.append({"cycle", "-", "index k of the period [k T, (k+1) T]"});
        columns.append({"tStart", "s", "start of the cycle"});
        columns.append({"tEnd", "s", "end of the cycle"});
        for (label i = 0; i < monitorLateral; ++i)
        {
            columns.append
            (
                {signalColumns[i].name, signalColumns[i].unit, "cycle mean"}
            );
        }
        append(columns, cycleColumns);
        OFstream& os = *cyclesFile_;
        writeCaseHeader(os, "one row per completed kinematic period");
        writeColumns(os, columns);
    }
}


Foam::autoPtr<Foam::IOdictionary>
Foam::functionObjects::swimmingPerformance::readState() const
{
    IOobject io
    (
        name(),
        time().timeName(),
        fileName("uniform")/typeName,
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return nullptr;
    }
    return autoPtr<IOdictionary>::New(io);
}


void Foam::functionObjects::swimmingPerformance::restoreState
(
    const dictionary& state
)
{
    averager_ = cycleAverager
    (
        motion_.kinematics().period(), nSignals, state.subDict("averager")
    );
    if (state.found("lastCycle"))
    {
        lastCycle_.reset
        (
            new cycleAverager::cycle
            (
                cycleAverager::cycle::read(state.subDict("lastCycle"))
            )
        );
        lastSteady_ = state.get<bool>("lastSteady");
    }
    cycleEnds_ = state.get<scalarList>("cycleEnds");
    cycleSpeeds_ = state.get<scalarList>("cycleSpeeds");

    Info<< type() << ' ' << name() << ": continuing the cycle averaging of "
        << state.name() << " (" << cycleEnds_.size()
        << " complete cycles so far)" << endl;
}


void Foam::functionObjects::swimmingPerformance::writeState() const
{
    const IOobject io
    (
        name(),
        time().timeName(),
        fileName("uniform")/typeName,
        mesh_,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );
    mkDir(io.path());

    OFstream os(io.objectPath());
    os.precision(std::numeric_limits<scalar>::max_digits10);
    io.writeHeader(os, IOdictionary::typeName);

    os.beginBlock("averager");
    averager_.write(os);
    os.endBlock();
    if (lastCycle_)
    {
        os.beginBlock("lastCycle");
        lastCycle_->write(os);
        os.endBlock();
        os.writeEntry("lastSteady", lastSteady_);
    }
    os.writeEntry("cycleEnds", cycleEnds_);
    os.writeEntry("cycleSpeeds", cycleSpeeds_);
    IOobject::writeEndDivider(os);
}


void Foam::functionObjects::swimmingPerformance::writeSummary() const
{
    // Composed apart, at a readable precision
    OStringStream os;
    os.precision(6);
    os  << nl << type() << ' ' << name() << ": summary" << nl;
    if (!lastCycle_)
    {
        os  << "    no complete kinematic period (T = "
            << motion_.kinematics().period() << " s) yet" << nl;
        Info<< os.str().c_str() << endl;
        return;
    }

    const cycleAverager::cycle& c = *lastCycle_;
    const scalarField& m = c.mean;
    const cycleQuantities q(derive(c, lastSteady_));
    const scalar percent = 100*steadyTolerance_;

    os  << "    " << cycleEnds_.size() << " complete cycles; the last, "
        << c.index << ", over [" << c.index*averager_.period() << ", "
        << (c.index + 1)*averager_.period() << "] s, is "
        << (lastSteady_ ? "steady" : "not steady") << " (" << percent
        << " % tolerance)" << nl;
    if (tethered_)
    {
        os  << "    tethered at U = " << freeStreamSpeed_ << " m/s:"
            << " cycle-mean net force <F> = " << m[netForce] << " N" << nl;
    }
    else
    {
        os  << "    acceleration time "
            << swimmingMetrics::accelerationTime
               (
                   cycleEnds_, cycleSpeeds_, steadyTolerance_
               )
            << " s (from rest to cycle means within " << percent
            << " % of the final)" << nl
            << "    " << (lastSteady_ ? "steady speed" : "speed (not steady)")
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
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    motion_(swimmerMotion::lookup(mesh_, typeName)),
    direction_(motion_.body().direction()),
    lateral_(readLateral(dict)),
    rhoInf_(kinematicsInput::read(dict, "rhoInf", kinematicsInput::positive())),
    tethered_(motion_.body().tethered()),
    monitorName_(dict.get<word>("monitorPoint")),
    monitorPoint0_(monitorReference(dict)),
    surface_(mesh_, motion_, dict, direction_, lateral_, rhoInf_),
    freeStreamSpeed_(0),
    nu_(0),
    waveSpeed_(0),
    towedResistance_(),
    steadyTolerance_(0),
    coefficients_(dict.subOrEmptyDict("coefficients")),
    averager_(motion_.kinematics().period(), nSignals),
    lastCycle_(),
    lastSteady_(false),
    cycleEnds_(),
    cycleSpeeds_(),
    cyclesFile_(createFile("cycles")),
    monitorDisplacement_(1),
    monitorVelocity_(1)
{
    read(dict);
    writeHeaders();

    const autoPtr<IOdictionary> state(readState());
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::swimmingPerformance::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    freeStreamSpeed_ = readFreeStreamSpeed(dict);
    nu_ = readViscosity(dict);
    waveSpeed_ = readWaveSpeed(dict);
    towedResistance_.reset
    (
        dict.found("towedResistance")
      ? Function1<scalar>::New("towedResistance", dict).ptr()
      : nullptr
    );
    steadyTolerance_ = kinematicsInput::readOrDefault
    (
        dict, "steadyTolerance", 0.01, {0, 1, true, true}
    );
    coefficients_ = coefficientReference(dict.subOrEmptyDict("coefficients"));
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
        writeState();
    }
    return true;
}


bool Foam::functionObjects::swimmingPerformance::end()
{
    writeSummary();
    return true;
}


// ************************************************************************* //
