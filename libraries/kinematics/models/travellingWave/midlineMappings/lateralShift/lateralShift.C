/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "lateralShift.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace midlineMappings
{
    defineTypeNameAndDebug(lateralShift, 0);
    addToRunTimeSelectionTable(midlineMapping, lateralShift, wave);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::scalarField&
Foam::midlineMappings::lateralShift::envelopeAt(const pointField& Xl) const
{
    bool same = (cachedXi_.size() == Xl.size());
    for (label i = 0; same && i < Xl.size(); ++i)
    {
        same = (cachedXi_[i] == Xl[i].x());
    }
    if (!same)
    {
        const scalar L = wave_.length();
        cachedXi_.resize(Xl.size());
        cachedEnvelope_.resize(Xl.size());
        forAll(Xl, i)
        {
            cachedXi_[i] = Xl[i].x();
            const scalar x = min(max(Xl[i].x()/L, scalar(0)), scalar(1));
            cachedEnvelope_[i] = wave_.envelope(x);
        }
    }
    return cachedEnvelope_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::midlineMappings::lateralShift::lateralShift(const undulationWave& wave)
:
    midlineMapping(wave)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::midlineMappings::lateralShift::deform
(
    const pointField& Xl, const scalar t, const scalar r,
    const scalar rDot, vectorField& d, vectorField& v
) const
{
    const scalar L = wave_.length();
    const undulationWave::phase phase = wave_.phaseAt(t);
    const scalarField& a = envelopeAt(Xl);

    forAll(Xl, i)
    {
        // Clamped: rigid, continuous motion ahead of the snout and aft
        const scalar x = min(max(Xl[i].x()/L, scalar(0)), scalar(1));
        const undulationWave::offset O = wave_.offsetAt(x, a[i], phase);

        d[i] = vector(0, r*L*O.G, 0);
        v[i] = vector(0, L*(rDot*O.G + r*O.Gt), 0);
    }
}


// ************************************************************************* //
