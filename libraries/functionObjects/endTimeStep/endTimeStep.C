/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "endTimeStep.H"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Relative tolerance of a remaining time equal to a whole number of steps
constexpr Foam::scalar stepTolerance = 1e-9;

}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::scalar Foam::endTimeStep::step
(
    const scalar remaining,
    const scalar deltaT
)
{
    if (!(remaining > 0) || !(deltaT > 0))
    {
        return deltaT;
    }
    const scalar steps = std::ceil(remaining/deltaT - stepTolerance);
    if (steps > 2)
    {
        return deltaT;
    }
    return remaining/(steps < 1 ? 1 : steps);
}


// ************************************************************************* //
