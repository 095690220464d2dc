/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "inextensible.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace midlineMappings
{
    defineTypeNameAndDebug(inextensible, 0);
    addToRunTimeSelectionTable(midlineMapping, inextensible, wave);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::midlineMappings::inextensible::inextensible(const undulationWave& wave)
:
    midlineMapping(wave),
    midline_(wave)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::midlineMappings::inextensible::deform
(
    const pointField& Xl, const scalar t, const scalar r,
    const scalar rDot, vectorField& d, vectorField& v
) const
{
    midline_.update(t, r, rDot);
    const scalar L = wave_.length();

    forAll(Xl, i)
    {
        const scalar xi = Xl[i].x();
        const scalar eta = Xl[i].y();

        // Arc length of the point's section; beyond the ends the point
        // follows the end tangent by the remaining distance e
        const scalar s = min(max(xi, scalar(0)), L);
        const scalar e = xi - s;

        const inextensibleMidline::section m = midline_.at(s);
        const scalar p = m.p;
        const scalar invSigma = 1/sqrt(1 + sqr(p));

        // The section's arc length is fixed: xi' moves, the slope follows
        const scalar xiPDot = -m.I*invSigma;
        const scalar pDot = m.pt + m.pXi*xiPDot;
        const scalar turnRate = pDot*pow3(invSigma);

        // Position: midline + e tangent (1, p)/sigma + eta normal (-p, 1)/sigma
        d[i] = vector
        (
            m.xi + (e - eta*p)*invSigma - xi,
            m.h + (e*p + eta)*invSigma - eta,
            0
        );
        v[i] = vector
        (
            xiPDot - turnRate*(e*p + eta),
            m.ht + p*xiPDot + turnRate*(e - eta*p),
            0
        );
    }
}


// ************************************************************************* //
