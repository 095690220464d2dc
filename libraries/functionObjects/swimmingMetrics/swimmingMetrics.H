/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Namespace
    Foam::swimmingMetrics

Description
    The swimming-performance formulas of swimFoam (doc/metrics.md), free of
    any mesh or field so that they are unit tested by hand-computed values:

        thrust       T = max(Fp, 0) + max(Fv, 0)
        drag         D = max(-Fp, 0) + max(-Fv, 0)          (F = T - D)
        fin          eta   = <P_out>/<P_in>
        Froude       eta_F = <T> U/(<T> U + <P_lat>)
        quasi-prop.  eta_QP = R U/<P_in>
        Strouhal     St = f A_pp/U
        Reynolds     Re = U L/nu
        swimming     Sw = omega A L/nu,   A = A_pp/2
        residual oscillation of U over a cycle (max - min)/2/mean

    A quantity whose denominator vanishes (an efficiency without input
    power, a Strouhal number at rest) is undefined and returned as a quiet
    NaN, which the output files show as "nan".

SourceFiles
    swimmingMetrics.C

\*---------------------------------------------------------------------------*/

#ifndef swimmingMetrics_H
#define swimmingMetrics_H

#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace swimmingMetrics
{

//- The undefined value (quiet NaN)
scalar undefined();

//- num/den, undefined if den is zero
scalar ratio(const scalar num, const scalar den);

//- Thrust of a force split into pressure and viscous parts [N]
scalar thrust(const scalar Fp, const scalar Fv);

//- Drag of a force split into pressure and viscous parts [N]
scalar drag(const scalar Fp, const scalar Fv);

//- Fin efficiency <P_out>/<P_in>
scalar finEfficiency(const scalar Pout, const scalar Pin);

//- Froude efficiency <T> U/(<T> U + <P_lat>)
scalar froudeEfficiency(const scalar T, const scalar U, const scalar Plat);

//- Quasi-propulsive efficiency R U/<P_in>
scalar quasiPropulsiveEfficiency
(
    const scalar R,
    const scalar U,
    const scalar Pin
);

//- Strouhal number f A_pp/U
scalar strouhal(const scalar f, const scalar App, const scalar U);

//- Reynolds number U L/nu
scalar reynolds(const scalar U, const scalar L, const scalar nu);

//- Swimming number 2 pi f (A_pp/2) L/nu
scalar swimmingNumber
(
    const scalar f,
    const scalar App,
    const scalar L,
    const scalar nu
);

//- Residual oscillation (max - min)/2/mean of a signal over a cycle
scalar residualOscillation
(
    const scalar min,
    const scalar max,
    const scalar mean
);

//- Has a cycle mean settled: |value - previous| < tol*scale
bool settled
(
    const scalar value,
    const scalar previous,
    const scalar scale,
    const scalar tol
);

//- Acceleration time from the cycle-mean speeds and the end times of their
//  cycles: the end of the first cycle from which on every cycle mean lies
//  within tol of the final one (undefined without cycles or at rest)
scalar accelerationTime
(
    const UList<scalar>& cycleEnds,
    const UList<scalar>& cycleSpeeds,
    const scalar tol
);

} // End namespace swimmingMetrics
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
