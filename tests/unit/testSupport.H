/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    Helpers shared by the unit tests: dictionaries from text, model and
    body construction, a central finite-difference velocity, a time database.
\*---------------------------------------------------------------------------*/

#ifndef swimTestSupport_H
#define swimTestSupport_H

#include "swimmerKinematics.H"
#include "bodyMotion.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "Time.H"

namespace swimTest
{

//- Dictionary parsed from OpenFOAM dictionary syntax
inline Foam::dictionary dict(const std::string& text)
{
    Foam::IStringStream is(text);
    Foam::dictionary d(is);
    d.name() = "testDict";
    return d;
}

inline Foam::autoPtr<Foam::swimmerKinematics> model(const std::string& text)
{
    return Foam::swimmerKinematics::New(dict(text));
}

//- Central difference (d(t+h) - d(t-h))/2h of the displacement
inline Foam::vectorField fdVelocity
(
    const Foam::swimmerKinematics& k,
    const Foam::pointField& X,
    const Foam::scalar t,
    const Foam::scalar h
)
{
    return (k.displacement(X, t + h) - k.displacement(X, t - h))/(2*h);
}

//- A time database without a case on disk (for objects that need one)
inline Foam::Time& runTime()
{
    static Foam::Time* time = nullptr;
    if (!time)
    {
        Foam::dictionary controlDict;
        controlDict.add("deltaT", 1.0);
        controlDict.add("writeControl", "timeStep");
        controlDict.add("writeInterval", 1);
        time = new Foam::Time(controlDict, "/tmp", "swimUnitTests");
    }
    return *time;
}

//- Rigid-body motion from the text of a dictionary holding 'body {...}',
//- swimming along (-1 0 0)
inline Foam::autoPtr<Foam::bodyMotion> body(const std::string& text)
{
    return Foam::bodyMotion::New(dict(text), Foam::vector(-1, 0, 0), runTime());
}

//- Largest |a - b| over a field
inline Foam::scalar maxDiff(const Foam::vectorField& a, const Foam::vectorField& b)
{
    return Foam::max(Foam::mag(a - b));
}

//- Message of the FatalIOError thrown by f (empty if none)
template<class F>
std::string fatalMessage(F f)
{
    try
    {
        f();
    }
    catch (const Foam::error& err)
    {
        return err.message();
    }
    return "";
}

} // End namespace swimTest

#endif
